"""Run-time stage, spatial reasoning: RCC8 between intervals and cardinal directions (paper §4.2.2).

Two axis-aligned boxes are compared axis by axis: along each axis their extents are two
intervals, and the intervals are in exactly one of the eight RCC8 relations

    DC  a and b are apart               EC  a and b touch (externally connected)
    PO  a and b overlap in part         EQ  a and b are the same interval
    TPP a is inside b, sharing an end   NTPP  a is strictly inside b
    TPPi / NTPPi  the inverses: b is inside a

The model's ``contact_tolerance`` ``t`` makes two ends closer than ``t`` coincide: two
intervals whose gap, or overlap, is at most ``t`` touch (EC); two ends within ``t`` of each
other are shared (EQ, TPP, TPPi). The comparisons are inclusive, with a slack of ``EPSILON``
for floating point, so a gap of exactly ``t`` is contact. Ties are broken in the order DC,
EQ, EC, then containment, then PO, so that an interval no longer than ``t`` that sits at
another's end touches it rather than being inside it. The relation of (b, a) is always the
inverse of the relation of (a, b).

Cardinal directions compare the centres of the boxes: ``greater-z(a, b)`` when a's centre is
higher than b's by more than ``EPSILON`` (no tolerance: "above" is not "in contact").

Everything is vectorised with numpy: ``pair_relations`` gives the relation along each axis of
every ordered pair of N boxes at once, an N×N×3 array of codes (indices into ``RCC8``).
"""

from __future__ import annotations

import numpy as np

from kdsl.prelude import AXES, RCC8

DC, EC, PO, EQ, TPP, NTPP, TPPI, NTPPI = range(8)
CODE = {name: i for i, name in enumerate(RCC8)}
INVERSE = np.array([DC, EC, PO, EQ, TPPI, NTPPI, TPP, NTPP], dtype=np.int8)  # code → code of (b, a)
EPSILON = 1e-9  # metres of floating-point slack in every comparison


def interval_relations(a_lo, a_hi, b_lo, b_hi, tolerance: float = 0.0) -> np.ndarray:
    """RCC8 code of interval a = [a_lo, a_hi] to b = [b_lo, b_hi], elementwise (broadcasting)."""
    a_lo, a_hi, b_lo, b_hi = (np.asarray(v, dtype=float) for v in (a_lo, a_hi, b_lo, b_hi))
    t = float(tolerance) + EPSILON
    same_lo = np.abs(a_lo - b_lo) <= t
    same_hi = np.abs(a_hi - b_hi) <= t
    touch = (np.abs(a_hi - b_lo) <= t) | (np.abs(b_hi - a_lo) <= t)
    apart = (a_hi < b_lo - t) | (b_hi < a_lo - t)
    a_in_b = (a_lo >= b_lo - t) & (a_hi <= b_hi + t)
    b_in_a = (b_lo >= a_lo - t) & (b_hi <= a_hi + t)
    shared = same_lo | same_hi
    return np.select(
        [apart, same_lo & same_hi, touch, a_in_b & shared, a_in_b, b_in_a & shared, b_in_a],
        [DC, EQ, EC, TPP, NTPP, TPPI, NTPPI],
        default=PO,
    ).astype(np.int8)


def pair_relations(lo: np.ndarray, hi: np.ndarray, tolerance: float = 0.0) -> np.ndarray:
    """For N boxes (``lo``, ``hi``: N×3 corners), the N×N×3 RCC8 codes: [i, j, axis] is the
    relation of box i to box j along that axis."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    return interval_relations(lo[:, None, :], hi[:, None, :], lo[None, :, :], hi[None, :, :], tolerance)


def pair_greater(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """N×N×3 booleans: [i, j, axis] when box i's centre is greater than box j's along the axis."""
    centre = (np.asarray(lo, dtype=float) + np.asarray(hi, dtype=float)) / 2
    return centre[:, None, :] > centre[None, :, :] + EPSILON


def relation_name(code: int) -> str:
    return RCC8[int(code)]


def describe(codes) -> str:
    """``x NTPP, y NTPP, z EQ``: the per-axis relations of one pair, for messages."""
    return ", ".join(f"{axis} {RCC8[int(c)]}" for axis, c in zip(AXES, codes))
