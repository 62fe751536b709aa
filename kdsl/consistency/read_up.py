"""Consistency stage, PDDL reader, second part: unified-planning's ``PDDLReader`` on every problem.

unified-planning reads each problem with the domain, the way the planner will; the names it
finds are compared with the ``pddl`` package's (kdsl.consistency.read_pddl.combine).

Speed: unified-planning's ``Environment`` imports its engine factory (ConfigSpace, scipy:
about a second), which reading PDDL never uses; the reader here gets an environment without
it (the same objects ``Environment.__init__`` makes, less the factory) and falls back to the
ordinary one if that recipe ever stops working. The domain is parsed once per process and
reused for every problem.
"""

from __future__ import annotations

import re
from typing import Any

from kdsl.consistency.cache import cached
from kdsl.consistency.inventory import ACTION, Failure, Inventory
from kdsl.consistency.read_pddl import (
    DOMAIN_FILE,
    UP_ACTION,
    UP_FLUENT,
    UP_OBJECT,
    action_at,
    message_of,
    position_of,
    problems_of,
    uncommented,
)


def read_with_unified_planning(files: dict[str, str]) -> Inventory:
    """unified-planning's reading of each problem with the domain (the domain alone if there is none)."""
    inv = Inventory("pddl")
    domain = files.get(DOMAIN_FILE)
    if domain is None:
        return inv
    for rel in problems_of(files) or [None]:
        text = files[rel] if rel else None
        unit = [DOMAIN_FILE, uncommented(domain)] + ([rel, uncommented(text)] if rel and text is not None else [])
        inv.merge(cached("unified-planning:problem", _up_version(), unit, lambda: _unified_planning(domain, rel, text)))
    return inv


def _up_version() -> str:
    from importlib.metadata import version

    return version("unified-planning")


_READERS: dict[str, tuple[Any, str, Any]] = {}  # domain text → (reader, lowered, parsed), per process


def _reader_environment() -> Any:
    """An ``Environment`` without the engine factory, which reading never uses (see above)."""
    import unified_planning.model
    import unified_planning.model.type_manager
    import unified_planning.model.walkers
    from unified_planning.environment import Environment

    env = Environment.__new__(Environment)
    env._type_manager = unified_planning.model.type_manager.TypeManager()
    env._factory = None
    env._tc = unified_planning.model.walkers.TypeChecker(env)
    env._expression_manager = unified_planning.model.ExpressionManager(env)
    env._free_vars_oracle = unified_planning.model.FreeVarsOracle()
    env._simplifier = unified_planning.model.walkers.Simplifier(env)
    env._substituter = unified_planning.model.walkers.Substituter(env)
    env._free_vars_extractor = unified_planning.model.walkers.FreeVarsExtractor()
    env._names_extractor = unified_planning.model.walkers.NamesExtractor()
    env._credits_stream = None
    env._error_used_name = True
    return env


def _new_reader() -> Any:
    from unified_planning.io.pddl_reader import PDDLReader

    try:
        return PDDLReader(_reader_environment())
    except Exception:  # another unified-planning version: the ordinary, slower environment
        return PDDLReader()


class _DomainError(Exception):
    """unified-planning refused the domain itself (raised while reading a problem with it)."""

    def __init__(self, cause: Exception) -> None:
        super().__init__(str(cause))
        self.cause = cause


def _up_domain(domain: str) -> tuple[Any, str, Any]:
    """(reader, lowered text, parsed domain), once per process; the domain is also built alone,
    so that an error in it is told apart from an error in a problem."""
    from unified_planning.io import pddl_reader as up_reader

    if domain not in _READERS:
        reader = _new_reader()
        lowered = domain.replace("\t", " ").lower()
        _READERS.clear()  # one domain at a time: a check reads one model
        try:
            parsed = up_reader.parse_string(reader._pp_domain, lowered, parse_all=True)
            reader._parse_problem(parsed, lowered, None, None)
        except Exception as e:
            _READERS[domain] = (None, lowered, e)
        else:
            _READERS[domain] = (reader, lowered, parsed)
    reader, lowered, parsed = _READERS[domain]
    if reader is None:
        raise _DomainError(parsed)
    return reader, lowered, parsed


def parse_up(domain: str, problem: str | None) -> Any:
    """unified-planning's Problem for domain + problem, the domain parsed once per process."""
    from unified_planning.io import pddl_reader as up_reader

    if not (hasattr(up_reader, "parse_string") and hasattr(up_reader.PDDLReader, "_parse_problem")):
        try:  # another unified-planning version: its public reader, domain parsed each time
            _new_reader().parse_problem_string(domain, None)
        except Exception as e:
            raise _DomainError(e) from e
        return _new_reader().parse_problem_string(domain, problem)
    reader, lowered, parsed = _up_domain(domain)
    if problem is None:
        return reader._parse_problem(parsed, lowered, None, None)
    problem_lowered = problem.replace("\t", " ").lower()
    problem_res = up_reader.parse_string(reader._pp_problem, problem_lowered, parse_all=True)
    return reader._parse_problem(parsed, lowered, problem_res, problem_lowered)


def _unified_planning(domain: str, rel: str | None, problem: str | None) -> Inventory:
    inv = Inventory("pddl")
    try:
        up_problem = parse_up(domain, problem)
    except Exception as e:
        in_domain = isinstance(e, _DomainError)
        cause = e.cause if isinstance(e, _DomainError) else e
        line, column = position_of(cause)
        message = message_of(cause)
        m = re.search(r"line:?\s*(\d+)", message, re.IGNORECASE)
        if line is None and m:
            line = int(m.group(1))
        file = DOMAIN_FILE if in_domain or rel is None else rel
        action = action_at(domain, line) if file == DOMAIN_FILE else None
        inv.fail(Failure(file, message, "unified-planning", line, column, (ACTION, action) if action else None))
        return inv
    for a in up_problem.actions:
        inv.add(UP_ACTION, a.name)
    for f in up_problem.fluents:
        inv.add(UP_FLUENT, f.name)
    if rel is not None:
        for o in up_problem.all_objects:
            inv.add(UP_OBJECT, f"{rel}/{o.name}")
    return inv
