"""Consistency stage, PDDL reader: ``pddl/*.pddl`` read back by the ``pddl`` package (and unified-planning).

The ``pddl`` package (a lark grammar of PDDL 3.1) gives the inventory: the domain's types,
predicates, functions and actions with their arities, each problem's name and objects. It
keeps the case of names, as kdsl writes them. unified-planning's ``PDDLReader`` reads every
problem with the domain, the way the planner will; it lower-cases everything, so its names
are compared with the first reader's without case. A file either reader refuses is a failure
with the reader's own message and the line it gives. unified-planning's part is
kdsl/consistency/read_up.py; the two parts run side by side and are combined here.
"""

from __future__ import annotations

import re
import sys
from functools import lru_cache
from typing import Any, Callable

from kdsl.consistency.cache import cached
from kdsl.consistency.inventory import ACTION, FUNCTION, OBJECT, PREDICATE, SCENARIO, TYPE, Failure, Inventory

DOMAIN_FILE = "pddl/domain.pddl"
PROBLEM_PREFIX = "pddl/problem-"
DOMAIN = "domain"  # inventory kind: the domain's name
UP_ACTION, UP_FLUENT, UP_OBJECT = "up-action", "up-fluent", "up-object"

_ACTION_HEAD = re.compile(r"\(:action\s+(\S+)", re.IGNORECASE)


def read_pddl(files: dict[str, str]) -> Inventory:
    """The PDDL target's inventory from its files (``files``: relative path → text)."""
    from kdsl.consistency.read_up import read_with_unified_planning

    return combine(read_with_pddl(files), read_with_unified_planning(files))


_COMMENT = re.compile(r";[^\n]*")


def uncommented(text: str) -> str:
    """The text a reading depends on: comments emptied, every line and column kept.

    Both readers skip ``;`` comments, and their messages and positions never come from one, so
    a reading of the text is a reading of this; it is the cache key, so that a model edit that
    changes only documentation (PDDL comments) does not make the PDDL files be read again.
    """
    return _COMMENT.sub(";", text)


def problems_of(files: dict[str, str]) -> list[str]:
    return sorted(p for p in files if p.startswith(PROBLEM_PREFIX) and p.endswith(".pddl"))


def read_with_pddl(files: dict[str, str]) -> Inventory:
    """The ``pddl`` package's reading: the inventory proper."""
    inv = Inventory("pddl")
    domain = files.get(DOMAIN_FILE)
    if domain is not None:
        inv.merge(cached("pddl-package:domain", _pddl_version(), [DOMAIN_FILE, uncommented(domain)], lambda: _domain(domain)))
    for rel in problems_of(files):
        text = files[rel]
        inv.merge(cached("pddl-package:problem", _pddl_version(), [rel, uncommented(text)], lambda: _problem(rel, text)))
    return inv


def combine(package: Inventory, up: Inventory) -> Inventory:
    """Both readings in one inventory; unified-planning must see what the pddl package saw.

    When the pddl package refuses the domain, that is the finding: unified-planning's view of
    the same file is left out.
    """
    inv = Inventory("pddl")
    inv.merge(package)
    if package.failed(DOMAIN_FILE):
        for f in up.failures:
            if f.file != DOMAIN_FILE:
                inv.fail(f)
        return inv
    inv.merge(up)
    _compare_readers(inv)
    return inv


# ------------------------------------------------------------------ the pddl package


def _pddl_version() -> str:
    from importlib.metadata import version

    return version("pddl")


@lru_cache(maxsize=2)
def _lark(start: str) -> Any:
    """The pddl package's own grammar as an LALR parser, built once per process."""
    from lark import Lark
    from pddl.parser import GRAMMAR_FILE, PARSERS_DIRECTORY

    from kdsl.resources import lark_cache

    return Lark(
        GRAMMAR_FILE.read_text(), parser="lalr", import_paths=[PARSERS_DIRECTORY], start=start, cache=lark_cache(f"pddl-{start}")
    )


def parse(start: str, text: str) -> Any:
    """The pddl package's Domain or Problem of ``text``.

    ``DomainParser()(text)`` would build the grammar anew at each call (0.05 s, eight times a
    check), and one parser object cannot be reused, since its transformer keeps the objects and
    constants of the last text. So: the package's grammar, built once, and a fresh transformer
    of the package's for each text — the same result (a test compares them).
    """
    try:
        from pddl.parser.domain import DomainTransformer
        from pddl.parser.problem import ProblemTransformer

        parser = _lark(start)
    except (ImportError, AttributeError, OSError):  # another pddl version: its public parsers
        from pddl.parser.domain import DomainParser
        from pddl.parser.problem import ProblemParser

        return (DomainParser if start == "domain" else ProblemParser)()(text)
    transformer = DomainTransformer() if start == "domain" else ProblemTransformer()
    return transformer.transform(parser.parse(text))


def _keeping_tracebacklimit(fn: Callable[[], Any]) -> Any:
    """pddl 0.5.1 sets ``sys.tracebacklimit = 0`` while parsing and leaves it set."""
    had = hasattr(sys, "tracebacklimit")
    old = getattr(sys, "tracebacklimit", None)
    try:
        return fn()
    finally:
        if had:
            sys.tracebacklimit = old  # type: ignore[assignment]
        elif hasattr(sys, "tracebacklimit"):
            del sys.tracebacklimit


def message_of(e: Exception) -> str:
    """The reader's message on one line (lark's list of expected tokens kept, its token history not)."""
    lines = []
    for line in str(e).splitlines():
        line = line.strip()
        if line.startswith("Previous tokens"):
            break
        if line:
            lines.append(line.lstrip("* "))
    text = " ".join(lines).replace(": ", ": ", 1) or type(e).__name__
    return text if len(text) <= 240 else text[:237] + "..."


def position_of(e: Exception) -> tuple[int | None, int | None]:
    line, column = getattr(e, "line", None), getattr(e, "column", None)
    return (line if isinstance(line, int) and line > 0 else None, column if isinstance(column, int) and column > 0 else None)


def action_at(text: str, line: int | None) -> str | None:
    """The action whose text holds ``line`` (the last ``(:action n`` before it)."""
    if line is None:
        return None
    found = None
    text = uncommented(text)  # same lines, no action heads in comments
    for m in _ACTION_HEAD.finditer(text):
        if text.count("\n", 0, m.start()) + 1 > line:
            break
        found = m.group(1)
    return found


def _tags(term: Any) -> str | None:
    tags = sorted(str.__str__(t) for t in getattr(term, "type_tags", ()))
    return tags[0] if tags else None


def _domain(text: str) -> Inventory:
    inv = Inventory("pddl")
    try:
        d = _keeping_tracebacklimit(lambda: parse("domain", text))
    except Exception as e:  # lark and pddl raise many kinds; each means "does not reload"
        line, column = position_of(e)
        action = action_at(text, line)
        inv.fail(Failure(DOMAIN_FILE, message_of(e), "pddl", line, column, (ACTION, action) if action else None))
        return inv
    inv.add(DOMAIN, str.__str__(d.name), None, DOMAIN_FILE)
    for name, parent in d.types.items():
        inv.add(TYPE, str.__str__(name), str.__str__(parent) if parent is not None else None, DOMAIN_FILE)
    for p in d.predicates:
        inv.add(PREDICATE, str.__str__(p.name), p.arity, DOMAIN_FILE)
    for f in d.functions:
        inv.add(FUNCTION, str.__str__(f.name), f.arity, DOMAIN_FILE)
    for a in d.actions:
        inv.add(ACTION, str.__str__(a.name), len(a.parameters), DOMAIN_FILE)
    return inv


def _problem(rel: str, text: str) -> Inventory:
    inv = Inventory("pddl")
    try:
        p = _keeping_tracebacklimit(lambda: parse("problem", text))
    except Exception as e:
        line, column = position_of(e)
        inv.fail(Failure(rel, message_of(e), "pddl", line, column))
        return inv
    name = str.__str__(p.name)
    inv.add(SCENARIO, name, {"file": rel, "domain": str.__str__(p.domain_name)}, rel)
    for o in p.objects:
        inv.add(OBJECT, f"{name}/{str.__str__(o.name)}", _tags(o), rel)
    return inv


def _compare_readers(inv: Inventory) -> None:
    """unified-planning must see the actions, fluents and objects the pddl package saw."""
    if not inv.of(ACTION) and not inv.of(UP_ACTION):
        return
    if not inv.of(UP_ACTION) and not inv.of(UP_FLUENT):
        return  # unified-planning failed on every file: reported already
    checks = [
        ("actions", {n.lower() for n in inv.of(ACTION)}, set(inv.of(UP_ACTION)), DOMAIN_FILE),
        ("predicates and functions", {n.lower() for n in (*inv.of(PREDICATE), *inv.of(FUNCTION))}, set(inv.of(UP_FLUENT)), DOMAIN_FILE),
    ]
    for what, ours, theirs, file in checks:
        if ours != theirs:
            inv.fail(Failure(file, f"unified-planning reads other {what} than the pddl package: {_difference(ours, theirs)}", "unified-planning"))
    by_file: dict[str, set[str]] = {}
    for key in inv.of(UP_OBJECT):
        rel, _, obj = key.rpartition("/")
        by_file.setdefault(rel, set()).add(obj)
    for scenario, detail in inv.of(SCENARIO).items():
        rel = detail["file"]
        if rel not in by_file or inv.failed(rel):
            continue
        ours = {k.split("/", 1)[1].lower() for k in inv.of(OBJECT) if k.split("/", 1)[0] == scenario}
        if ours != by_file[rel]:
            inv.fail(Failure(rel, f"unified-planning reads other objects than the pddl package: {_difference(ours, by_file[rel])}", "unified-planning"))


def _difference(ours: set[str], theirs: set[str]) -> str:
    parts = []
    if ours - theirs:
        parts.append("missing " + ", ".join(sorted(ours - theirs)[:5]))
    if theirs - ours:
        parts.append("extra " + ", ".join(sorted(theirs - ours)[:5]))
    return "; ".join(parts)
