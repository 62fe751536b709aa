"""Lowering for PDDL: a namer that gives every model name a legal, unique PDDL name.

PDDL names start with a letter and hold letters, digits, ``-`` and ``_``; they are
case-insensitive (PDDL 1.2 §2, kept by 3.1), and some words are keywords. The namer keeps
every legal name as written — the kitting model's names all are, so kdsl's PDDL reads like
NIST's — and changes only the others, deterministically, keeping a reverse map so a plan's
names can be read back as model names (the idea of unified-planning's ``PDDLWriter`` namer).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from kdsl.ir import Span

_LEGAL = re.compile(r"[A-Za-z][A-Za-z0-9_-]*\Z")

# Words of PDDL 3.1 that readers take as syntax where a name may stand (requirement keys start
# with ':' and cannot clash). 'at', 'start' and the like are left out: domains commonly use them
# as predicate names, and readers accept that.
RESERVED = frozenset(
    """define and or not imply exists forall when either object number increase decrease
    assign scale-up scale-down preference total-time""".split()
)

# The namespaces of a PDDL domain and its problems. Predicates and functions share one, since
# ``(name args)`` is read as either; variables are named per action, predicate or function, and
# objects per problem, each by a namer of its own.
TYPE, SYMBOL, ACTION, VARIABLE, OBJECT, DOMAIN, PROBLEM = (
    "type", "symbol", "action", "variable", "object", "domain", "problem"
)


@dataclass(frozen=True)
class Renaming:
    """A model name the namer had to change, and why ("illegal", "reserved" or "collision")."""

    namespace: str
    name: str
    pddl: str
    reason: str
    span: Span | None = field(default=None, compare=False)


@dataclass
class Namer:
    """Model name → PDDL name, per namespace; unique ignoring case; with the reverse map."""

    _forward: dict[tuple[str, str], str] = field(default_factory=dict)
    _taken: dict[str, set[str]] = field(default_factory=dict)
    reverse: dict[tuple[str, str], str] = field(default_factory=dict)
    renamings: list[Renaming] = field(default_factory=list)

    def name(self, namespace: str, name: str, span: Span | None = None) -> str:
        """The PDDL name of ``name``; the first call decides it (``span``: where it is defined)."""
        key = (namespace, name)
        if key in self._forward:
            return self._forward[key]
        taken = self._taken.setdefault(namespace, set())
        base, reason = legal_base(name)
        if reason is None and base.lower() in taken:
            reason = "collision"
        candidate, n = base, 1
        while candidate.lower() in taken or candidate.lower() in RESERVED:
            candidate, n = f"{base}_{n}", n + 1
        taken.add(candidate.lower())
        self._forward[key] = candidate
        self.reverse[(namespace, candidate)] = name
        if reason is not None:
            self.renamings.append(Renaming(namespace, name, candidate, reason, span))
        return candidate


def legal_base(name: str) -> tuple[str, str | None]:
    """``name`` made legal, and the reason it had to change (``None`` when it did not)."""
    if _LEGAL.match(name):
        if name.lower() in RESERVED:
            return name, "reserved"
        return name, None
    cleaned = re.sub(r"[^A-Za-z0-9_-]", "_", name)
    if not re.match(r"[A-Za-z]", cleaned):
        cleaned = "x" + cleaned
    return cleaned, "illegal"
