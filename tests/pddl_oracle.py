"""Independent readings of PDDL files for the tests: the ``pddl`` package and unified-planning.

Each file is turned into plain sets and tuples of strings, the same way for NIST's files and
for kdsl's, so a comparison says "same types, predicates, ... order aside" and nothing more.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import pddl
import pytest
from pddl.logic.base import And

from kdsl.diagnostics import Diagnostics, render_all
from kdsl.emit.pddl import PddlEmitter
from kdsl.frontend.loader import load_model
from tests.conftest import KITTING


def pddl_files(model_dir: Path) -> dict[str, str]:
    """The PDDL target's files for a model: front end, the target's check, emit.

    The other targets' checks and the semantic rules are left out, so these tests follow the
    PDDL emitter and the model; the full ``kdsl build`` is tested for determinism.
    """
    loaded = load_model(model_dir)
    assert loaded.model is not None and not loaded.diagnostics.has_errors, render_all(loaded.diagnostics.errors)
    diags = Diagnostics()
    emitter = PddlEmitter()
    emitter.check(loaded.model, diags)
    assert not diags.has_errors, render_all(diags.errors, loaded.sources)
    return emitter.emit(loaded.model)


@pytest.fixture(scope="module")
def kitting_pddl(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The kitting model's PDDL files, written to a temporary folder."""
    files = pddl_files(KITTING)
    out = tmp_path_factory.mktemp("kitting")
    for rel, text in files.items():
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        (out / rel).write_text(text, encoding="utf-8")
    return out / "pddl"


def _restoring_tracebacklimit(fn, *args):
    # pddl 0.5.1 sets sys.tracebacklimit = 0 while parsing and leaves it there after a parse
    # error, which would hide every later traceback of the test run.
    old = getattr(sys, "tracebacklimit", None)
    try:
        return fn(*args)
    finally:
        if old is None:
            if hasattr(sys, "tracebacklimit"):
                del sys.tracebacklimit
        else:
            sys.tracebacklimit = old


def parse_domain(path: Path):
    return _restoring_tracebacklimit(pddl.parse_domain, str(path))


def parse_problem(path: Path):
    return _restoring_tracebacklimit(pddl.parse_problem, str(path))


def _str(x) -> str:
    # pddl's names compare ignoring case, as PDDL does; kdsl must write NIST's names exactly,
    # so the facts hold plain, case-sensitive strings.
    return str.__str__(x)


def _type(term) -> str:
    tags = sorted(_str(t) for t in term.type_tags)
    assert len(tags) <= 1, f"{term} has several types {tags}"
    return tags[0] if tags else "object"


def _parts(formula) -> frozenset[str]:
    if formula is None:
        return frozenset()
    if isinstance(formula, And):
        return frozenset(str(op) for op in formula.operands)
    return frozenset({str(formula)})


@dataclass(frozen=True)
class DomainFacts:
    name: str
    requirements: frozenset[str]
    types: dict[str, str | None]  # type → supertype
    predicates: dict[str, tuple[str, ...]]  # name → parameter types, in order
    functions: dict[str, tuple[str, ...]]
    actions: dict[str, tuple[tuple[tuple[str, str], ...], frozenset[str], frozenset[str]]]


def domain_facts(path: Path) -> DomainFacts:
    d = parse_domain(path)
    return DomainFacts(
        name=_str(d.name),
        requirements=frozenset(str(r) for r in d.requirements),
        types={_str(k): (_str(v) if v is not None else None) for k, v in d.types.items()},
        predicates={_str(p.name): tuple(_type(t) for t in p.terms) for p in d.predicates},
        functions={_str(f.name): tuple(_type(t) for t in f.terms) for f in d.functions},
        actions={
            _str(a.name): (
                tuple((_str(v.name), _type(v)) for v in a.parameters),
                _parts(a.precondition),
                _parts(a.effect),
            )
            for a in d.actions
        },
    )


@dataclass(frozen=True)
class ProblemFacts:
    name: str
    domain: str
    objects: frozenset[tuple[str, str]]
    init: frozenset[str]
    goal: frozenset[str]


def problem_facts(path: Path) -> ProblemFacts:
    p = parse_problem(path)
    return ProblemFacts(
        name=_str(p.name),
        domain=_str(p.domain_name),
        objects=frozenset((_str(o.name), _type(o)) for o in p.objects),
        init=frozenset(str(f) for f in p.init),
        goal=_parts(p.goal),
    )


def up_problem(domain: Path, problem: Path):
    """unified-planning's reading of a domain and a problem (raises on what it rejects)."""
    from unified_planning.io import PDDLReader

    return PDDLReader().parse_problem(str(domain), str(problem))
