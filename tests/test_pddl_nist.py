"""The kitting model's PDDL against NIST's own files (DESIGN.md, fidelity targets).

Both sides are read by the ``pddl`` package (an independent parser) and compared as sets:
the same types, predicates, functions and actions as ``PDDLplans/domain-fluents.pddl``, and
the same objects, init and goal as each ``PDDLplans/<kit>/problem-fluents-<kit>.pddl``.
NIST's files are read as they are: pddl 0.5.1 accepts their unused requirements, and the ';'
after KitTray in :types is a comment to it, so nothing needs pre-processing.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import KITS, NIST_2013
from tests.pddl_oracle import domain_facts, kitting_pddl, problem_facts, up_problem  # noqa: F401

NIST_PDDL = NIST_2013 / "PDDLplans"
NIST_DOMAIN = NIST_PDDL / "domain-fluents.pddl"


@pytest.fixture(scope="module")
def nist(reference: Path):
    return domain_facts(NIST_DOMAIN)


@pytest.fixture(scope="module")
def ours(kitting_pddl: Path):
    return domain_facts(kitting_pddl / "domain.pddl")


def test_domain_name_and_requirements(ours, nist) -> None:
    assert ours.name == nist.name == "kitting-domain"
    # NIST declares :derived-predicates and :action-costs without using them, and :fluents
    # where only numeric fluents are used; kdsl declares what the model uses.
    assert nist.requirements == {":strips", ":typing", ":derived-predicates", ":action-costs", ":fluents"}
    assert ours.requirements == {":strips", ":typing", ":numeric-fluents"}


def test_types_are_nists_with_supertypes_from_the_class_hierarchy(ours, nist) -> None:
    assert len(nist.types) == 11
    assert set(nist.types) <= set(ours.types)
    assert all(parent is None for parent in nist.types.values())  # NIST's types are flat

    def ancestors(t: str) -> set[str]:
        found = set()
        while (t := ours.types.get(t)) is not None:
            found.add(t)
        return found

    extra = set(ours.types) - set(nist.types)
    assert extra == set().union(*(ancestors(t) for t in nist.types)), "kdsl adds only supertypes of NIST's types"
    # No NIST type is a subtype of another, so every parameter ranges over the same objects.
    assert not any(ancestors(t) & set(nist.types) for t in nist.types)


def test_predicates(ours, nist) -> None:
    assert len(nist.predicates) == 33
    assert ours.predicates == nist.predicates


def test_functions(ours, nist) -> None:
    assert len(nist.functions) == 3
    assert ours.functions == nist.functions


def test_actions(ours, nist) -> None:
    assert len(nist.actions) == 10
    assert set(ours.actions) == set(nist.actions)
    for name, (params, pre, eff) in nist.actions.items():
        our_params, our_pre, our_eff = ours.actions[name]
        assert our_params == params, f"{name}: parameters"
        assert our_pre == pre, f"{name}: precondition differs by {sorted(our_pre ^ pre)}"
        assert our_eff == eff, f"{name}: effect differs by {sorted(our_eff ^ eff)}"
    # The numeric parts take part in the comparison (they are not lost by the reading).
    assert "(< (quantity-kit ?kit ?partstray) (capacity-kit ?kit ?partstray))" in ours.actions["put-part"][1]
    assert "(increase (quantity-kit ?kit ?partstray) 1)" in ours.actions["put-part"][2]
    assert "(decrease (quantity-partstray ?partstray) 1)" in ours.actions["take-part"][2]


@pytest.mark.parametrize("kit", KITS)
def test_problem_equals_nists(kit: str, kitting_pddl: Path, reference: Path) -> None:
    theirs = problem_facts(NIST_PDDL / kit / f"problem-fluents-{kit}.pddl")
    mine = problem_facts(kitting_pddl / f"problem-{kit}.pddl")
    assert mine.name == kit  # NIST calls every problem 'kitting-problem'
    assert mine.domain == theirs.domain == "kitting-domain"
    assert mine.objects == theirs.objects, f"objects differ by {sorted(mine.objects ^ theirs.objects)}"
    assert mine.init == theirs.init, f"init differs by {sorted(mine.init ^ theirs.init)}"
    assert mine.goal == theirs.goal, f"goal differs by {sorted(mine.goal ^ theirs.goal)}"
    assert any(f.startswith("(= (capacity-kit ") for f in mine.init)  # numeric fluents compared too


@pytest.mark.parametrize("kit", KITS)
def test_unified_planning_reads_every_generated_problem(kit: str, kitting_pddl: Path) -> None:
    problem = up_problem(kitting_pddl / "domain.pddl", kitting_pddl / f"problem-{kit}.pddl")
    assert len(problem.actions) == 10
    assert len(problem.goals) == 1 and len(problem.goals[0].args) == len(
        problem_facts(kitting_pddl / f"problem-{kit}.pddl").goal
    )


def test_unified_planning_rejects_nists_domain_for_its_unused_requirements(reference: Path, tmp_path: Path) -> None:
    problem = NIST_PDDL / "a2b2c1" / "problem-fluents-a2b2c1.pddl"
    with pytest.raises(Exception) as failure:
        up_problem(NIST_DOMAIN, problem)
    assert "line:2" in str(failure.value)  # the (:requirements ...) line
    # unified-planning's reader has no derived predicates, so it knows no ':derived-predicates'
    # key (pddl_reader.py lists the keys it accepts); NIST declares it but never uses one.
    # That key is the whole cause: without it the same file is read.
    text = NIST_DOMAIN.read_text(encoding="utf-8")
    assert "(:derived" not in text
    fixed = tmp_path / "domain-fluents.pddl"
    fixed.write_text(text.replace(":derived-predicates ", ""), encoding="utf-8")
    assert len(up_problem(fixed, problem).actions) == 10
