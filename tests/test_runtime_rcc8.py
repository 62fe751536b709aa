"""RCC8 between intervals and cardinal directions (kdsl/runtime/rcc8.py).

The oracle is Allen's interval algebra, computed here from plain comparisons of the four
ends, mapped onto RCC8 (before/after → DC, meets → EC, overlaps → PO, equals → EQ,
starts/finishes → TPP, during → NTPP, and the inverses); with a tolerance, a hand table of
the edges.
"""

from __future__ import annotations

import numpy as np
import pytest

from kdsl.prelude import RCC8
from kdsl.runtime import rcc8


def allen_rcc8(a: tuple[float, float], b: tuple[float, float]) -> str:
    (a1, a2), (b1, b2) = a, b
    if a2 < b1 or b2 < a1:
        return "DC"  # before, after
    if a2 == b1 or b2 == a1:
        return "EC"  # meets, met by
    if a1 == b1 and a2 == b2:
        return "EQ"
    if (a1 == b1 and a2 < b2) or (a2 == b2 and a1 > b1):
        return "TPP"  # starts, finishes
    if a1 > b1 and a2 < b2:
        return "NTPP"  # during
    if (a1 == b1 and a2 > b2) or (a2 == b2 and a1 < b1):
        return "TPPi"  # started by, finished by
    if a1 < b1 and a2 > b2:
        return "NTPPi"  # contains
    return "PO"  # overlaps, overlapped by


def rel(a, b, tol: float = 0.0) -> str:
    return rcc8.relation_name(rcc8.interval_relations(a[0], a[1], b[0], b[1], tol))


EVERY_RELATION = [
    ((0, 1), (2, 3), "DC"),
    ((2, 3), (0, 1), "DC"),
    ((0, 1), (1, 2), "EC"),
    ((1, 2), (0, 1), "EC"),
    ((0, 2), (1, 3), "PO"),
    ((1, 3), (0, 2), "PO"),
    ((0, 1), (0, 1), "EQ"),
    ((0, 1), (0, 2), "TPP"),
    ((1, 2), (0, 2), "TPP"),
    ((1, 2), (0, 3), "NTPP"),
    ((0, 2), (0, 1), "TPPi"),
    ((0, 2), (1, 2), "TPPi"),
    ((0, 3), (1, 2), "NTPPi"),
]


@pytest.mark.parametrize("a, b, expected", EVERY_RELATION)
def test_every_relation_without_tolerance(a, b, expected):
    assert rel(a, b) == expected == allen_rcc8(a, b)


def test_the_table_covers_all_eight():
    assert {e for _, _, e in EVERY_RELATION} == set(RCC8)


T = 0.005  # the kitting model's contact_tolerance

# (a, b, relation with the tolerance): the edges of contact and of shared ends
TOLERANCE_EDGES = [
    ((0.0, 1.0), (1.005, 2.0), "EC"),  # a gap of exactly the tolerance is contact
    ((0.0, 1.0), (1.0051, 2.0), "DC"),  # a little more is not
    ((0.0, 1.0), (0.995, 2.0), "EC"),  # an overlap of the tolerance is contact too
    ((0.0, 1.0), (0.9949, 2.0), "PO"),  # a deeper one is a partial overlap
    ((0.0, 1.0), (0.004, 1.004), "EQ"),  # both ends within the tolerance
    ((0.0, 1.0), (0.006, 1.004), "TPPi"),  # one end further in, the other shared: b inside a
    ((0.0, 1.0), (0.006, 1.006), "PO"),  # both ends further: an overlap, not equality
    ((0.0001, 0.1501), (0.0, 0.2), "TPP"),  # NIST's part 0.1 mm above the tray floor: on it
    ((0.01, 0.15), (0.0, 0.2), "NTPP"),  # 1 cm above: strictly inside
    ((0.0, 0.2), (0.0001, 0.1501), "TPPi"),
    ((0.49991, 0.50091), (0.0, 0.5), "EC"),  # a 1 mm holder on top of a 0.5 m base: touching, not inside
    ((0.5, 0.65), (0.0, 0.5), "EC"),  # a kit tray on the table top
]


@pytest.mark.parametrize("a, b, expected", TOLERANCE_EDGES)
def test_tolerance_edges(a, b, expected):
    assert rel(a, b, T) == expected


def test_zero_tolerance_keeps_nist_offsets_apart():
    assert rel((0.0001, 0.1501), (0.0, 0.2)) == "NTPP"
    assert rel((0.0, 1.0), (1.0001, 2.0)) == "DC"


def test_inverse_and_agreement_with_allen_on_random_intervals():
    rng = np.random.default_rng(7)
    ends = rng.integers(0, 6, size=(2000, 4)).astype(float)  # small integers: many shared ends
    ends[:, :2].sort(axis=1)
    ends[:, 2:].sort(axis=1)
    ends = ends[(ends[:, 0] < ends[:, 1]) & (ends[:, 2] < ends[:, 3])]
    codes = rcc8.interval_relations(ends[:, 0], ends[:, 1], ends[:, 2], ends[:, 3])
    back = rcc8.interval_relations(ends[:, 2], ends[:, 3], ends[:, 0], ends[:, 1])
    assert (rcc8.INVERSE[codes] == back).all()
    for row, code in zip(ends, codes):
        assert RCC8[code] == allen_rcc8((row[0], row[1]), (row[2], row[3])), row
    assert set(RCC8[c] for c in codes) == set(RCC8)


def test_inverse_holds_with_a_tolerance():
    rng = np.random.default_rng(11)
    lo = rng.uniform(0, 1, size=(3000, 2))
    length = rng.choice([0.001, 0.004, 0.01, 0.3], size=(3000, 2))
    a, b = (lo[:, 0], lo[:, 0] + length[:, 0]), (lo[:, 1], lo[:, 1] + length[:, 1])
    codes = rcc8.interval_relations(*a, *b, T)
    assert (rcc8.INVERSE[codes] == rcc8.interval_relations(*b, *a, T)).all()


def test_pairs_are_vectorised_per_axis():
    lo = np.array([[0, 0, 0], [0.2, 0.2, 1.0], [0, 0, 0]], dtype=float)
    hi = np.array([[1, 1, 1], [0.4, 0.4, 1.2], [1, 1, 1]], dtype=float)
    codes = rcc8.pair_relations(lo, hi, T)
    assert codes.shape == (3, 3, 3)
    for i in range(3):
        for j in range(3):
            for axis in range(3):
                assert codes[i, j, axis] == rcc8.interval_relations(lo[i, axis], hi[i, axis], lo[j, axis], hi[j, axis], T)
    assert rcc8.describe(codes[1, 0]) == "x NTPP, y NTPP, z EC"  # a small box resting on a big one
    assert rcc8.describe(codes[0, 2]) == "x EQ, y EQ, z EQ"


def test_cardinal_directions_compare_centres():
    lo = np.array([[0, 0, 0], [0, 0, 1]], dtype=float)
    hi = np.array([[1, 1, 1], [1, 2, 1.5]], dtype=float)
    g = rcc8.pair_greater(lo, hi)
    assert g[1, 0].tolist() == [False, True, True]  # box 1 is further along y and higher
    assert g[0, 1].tolist() == [False, False, False]
    assert not g[0, 0].any()
