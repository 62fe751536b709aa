"""Run-time stage, spatial reasoning: relations and predicate definitions evaluated on a world.

The 30 built-in relations (``x-DC`` … ``z-NTPPi``, ``greater-x`` … ``smaller-z``) come from the
boxes of the world's things (``rcc8``, vectorised over every pair at once); the model's
relations are formulas over them, and a predicate's ``holds when`` definition is a formula over
relations whose arguments are paths: ``kit.KitTray`` is the thing the kit's ``KitTray``
attribute names in the world.

Truth is three-valued (Kleene): a relation of a thing that has no box (no shape, no pose), or
a path through a thing the world does not have, is *unknown* (``None``); ``and``, ``or`` and
``not`` propagate it, so an unknown never passes for false. A path to a many-valued attribute
(``worktable.SolidObject``) is read existentially: the atom holds if it holds for one of the
values, and is false when there are none. A predicate without a definition is unknown.

``groundings`` lists what the system monitor observes: every predicate that has a definition,
applied to every tuple of scenario objects whose classes fit its parameters — so a
one-parameter predicate such as ``worktable-empty`` is tested against every work table.
"""

from __future__ import annotations

import itertools
from typing import Iterable

import numpy as np

from kdsl import ir
from kdsl.prelude import AXES, BUILTIN_RELATIONS
from kdsl.runtime import rcc8
from kdsl.runtime.world import World

Truth = bool | None  # None: unknown
Fact = tuple[str, tuple[str, ...]]  # predicate, arguments

_BUILTIN = frozenset(BUILTIN_RELATIONS)


def kleene_and(values: Iterable[Truth]) -> Truth:
    unknown = False
    for v in values:
        if v is False:
            return False
        unknown |= v is None
    return None if unknown else True


def kleene_or(values: Iterable[Truth]) -> Truth:
    unknown = False
    for v in values:
        if v is True:
            return True
        unknown |= v is None
    return None if unknown else False


class Snapshot:
    """The boxes of one world state and the RCC8 relations and directions of every pair."""

    def __init__(self, world: World) -> None:
        self.names = world.solids()
        self.index = {n: i for i, n in enumerate(self.names)}
        boxes = [world.box(n) for n in self.names]
        self.lo = np.array([b[0] for b in boxes]).reshape(-1, 3)  # type: ignore[index]
        self.hi = np.array([b[1] for b in boxes]).reshape(-1, 3)  # type: ignore[index]
        self.codes = rcc8.pair_relations(self.lo, self.hi, world.tolerance)
        self.greater = rcc8.pair_greater(self.lo, self.hi)

    def pair(self, a: str, b: str) -> tuple[np.ndarray, np.ndarray] | None:
        """(RCC8 codes, a's centre greater than b's) along x, y, z; None without two boxes."""
        i, j = self.index.get(a), self.index.get(b)
        if i is None or j is None:
            return None
        return self.codes[i, j], self.greater[i, j]

    def builtin(self, name: str, a: str, b: str) -> Truth:
        pair = self.pair(a, b)
        if pair is None:
            return None
        codes, greater = pair
        head, tail = name.split("-", 1)
        if head in ("greater", "smaller"):
            axis = AXES.index(tail)
            if head == "greater":
                return bool(greater[axis])
            return bool(self.greater[self.index[b], self.index[a]][axis])
        return bool(codes[AXES.index(head)] == rcc8.CODE[tail])


class Evaluator:
    """Relations and predicate definitions of a model on one state of a world."""

    def __init__(self, model: ir.Model, world: World) -> None:
        self.world = world
        self.snapshot = Snapshot(world)
        self.relations = {r.name: r for r in reversed(model.relations)}
        self.predicates = {p.name: p for p in reversed(model.predicates)}
        self._memo: dict[tuple[str, str, str], Truth] = {}

    # ------------------------------------------------------------------ paths

    def path(self, path: ir.Path, env: dict[str, list[str]]) -> list[str] | None:
        """The things a path names: a list (possibly empty), or None through a missing thing."""
        current = env.get(path.base)
        if current is None:
            return None
        for step in path.steps:
            nxt: list[str] = []
            for name in current:
                values = self.world.links(name, step)
                if values is None:
                    return None
                nxt.extend(values)
            current = nxt
        return current

    # ------------------------------------------------------------------ formulas

    def formula(self, f: ir.Formula, env: dict[str, list[str]]) -> Truth:
        if isinstance(f, ir.Not):
            v = self.formula(f.arg, env)
            return None if v is None else not v
        if isinstance(f, ir.And):
            return kleene_and(self.formula(g, env) for g in f.args)
        if isinstance(f, ir.Or):
            return kleene_or(self.formula(g, env) for g in f.args)
        return self.atom(f, env)

    def atom(self, atom: ir.Atom, env: dict[str, list[str]]) -> Truth:
        args = [self.path(p, env) for p in atom.args]
        if any(a is None for a in args):
            return None
        combos = itertools.product(*args)  # type: ignore[arg-type]
        return kleene_or(self.apply(atom.name, combo) for combo in combos)

    def apply(self, name: str, args: tuple[str, ...]) -> Truth:
        """A relation or predicate applied to things."""
        if name in _BUILTIN:
            return self.snapshot.builtin(name, *args)
        if name in self.relations:
            key = (name, *args)
            if key not in self._memo:
                r = self.relations[name]
                self._memo[key] = self.formula(r.formula, {p: [a] for p, a in zip(r.params, args)})  # type: ignore[index]
            return self._memo[key]  # type: ignore[index]
        return self.predicate(name, args)

    def predicate(self, name: str, args: tuple[str, ...]) -> Truth:
        """A predicate's definition on the world; unknown without a definition."""
        p = self.predicates.get(name)
        if p is None or p.definition is None:
            return None
        return self.formula(p.definition, {q.name: [a] for q, a in zip(p.params, args)})

    # ------------------------------------------------------------------ explanations

    def explain(self, name: str, args: tuple[str, ...]) -> str:
        """The relations behind a predicate's value, for messages: each atom of its definition
        with the things its paths name and their per-axis RCC8 relations."""
        p = self.predicates.get(name)
        if p is None or p.definition is None:
            return f"{name} has no spatial definition"
        env = {q.name: [a] for q, a in zip(p.params, args)}
        parts = []
        for atom in _atoms(p.definition):
            resolved = [self.path(a, env) for a in atom.args]
            if any(r is None for r in resolved):
                missing = next(".".join((a.base, *a.steps)) for a, r in zip(atom.args, resolved) if r is None)
                parts.append(f"{atom.name}: {missing} is not in the world")
                continue
            combos = list(itertools.product(*resolved))  # type: ignore[arg-type]
            if not combos:
                empty = next(a for a, r in zip(atom.args, resolved) if not r)
                parts.append(f"{atom.name}: {'.'.join((empty.base, *empty.steps))} names nothing, so it is false")
            for combo in combos:
                value = self.apply(atom.name, combo)
                shown = f"{atom.name}({', '.join(combo)}) = {_truth(value)}"
                pair = self.snapshot.pair(*combo) if len(combo) == 2 else None
                if pair is not None:
                    higher = [ax for ax, g in zip(AXES, pair[1]) if g]
                    shown += f" [{rcc8.describe(pair[0])}; centre greater in {', '.join(higher) or 'no axis'}]"
                elif len(combo) == 2:
                    shown += f" [{self._no_box(combo)}]"
                parts.append(shown)
        return "; ".join(parts)

    def _no_box(self, names: tuple[str, ...]) -> str:
        why = []
        for n in names:
            if n in self.snapshot.index:
                continue
            t = self.world.things.get(n)
            if t is None:
                why.append(f"{n} is not in the world")
            elif t.shape is None:
                why.append(f"{n} has no shape")
            else:
                why.append(f"{n} has no pose")
        return "; ".join(why)


def _atoms(f: ir.Formula) -> list[ir.Atom]:
    if isinstance(f, ir.Atom):
        return [f]
    if isinstance(f, ir.Not):
        return _atoms(f.arg)
    return [a for g in f.args for a in _atoms(g)]


def _truth(v: Truth) -> str:
    return "unknown" if v is None else ("true" if v else "false")


def defined_predicates(model: ir.Model) -> list[ir.Predicate]:
    seen: set[str] = set()
    out = []
    for p in model.predicates:
        if p.name not in seen and p.definition is not None:
            out.append(p)
        seen.add(p.name)
    return out


def groundings(model: ir.Model, world: World) -> list[Fact]:
    """Every defined predicate applied to every tuple of scenario objects of fitting classes."""
    objects = list(world.declared.items())
    out: list[Fact] = []
    for p in defined_predicates(model):
        choices = [[n for n, c in objects if world.schema.conforms(c, q.type)] for q in p.params]
        out.extend((p.name, combo) for combo in itertools.product(*choices))
    return out


def observe(model: ir.Model, world: World, facts: list[Fact] | None = None) -> dict[Fact, Truth]:
    """The value of each grounding on the world (all of them when ``facts`` is None)."""
    ev = Evaluator(model, world)
    return {f: ev.predicate(*f) for f in (facts if facts is not None else groundings(model, world))}
