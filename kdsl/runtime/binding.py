"""Run-time stage, late binding: the pose expressions of command tables resolved on the world.

When a plan step is about to run, its action's parameters are bound to the step's objects and
each pose expression of its command table is resolved against the world as it is then (not
as it was when the plan was made — paper §3.4):

- ``pose(p)``: the pose of the thing bound to ``p``, in workstation coordinates (its frame
  chain composed). For a ``BoxyShape`` thing that is the middle of its bottom, axes as the
  thing's;
- ``above(P, h)``: ``P`` raised by ``h`` along the workstation's Z axis (``kdsl.crcl.program``);
- ``slot(kit, part)``: where ``part`` goes in ``kit``: the first ``PartRefAndPose`` of the kit's
  design (``DesignName``) with the part's ``SkuName`` whose place no other thing of that SKU
  occupies (its origin within the contact tolerance), composed with the frame of the kit's
  ``KitTray`` (the design's poses are in the tray's coordinates; a kit without a tray uses its
  own frame).

Every pose of one step is resolved once, before the step's commands run, and the same poses go
into the CRCL program and into the simulator. A pose that cannot be found raises
``BindingError`` (kdsl.crcl.program), which the interpreter reports as KD503.
"""

from __future__ import annotations

from typing import Mapping

import numpy as np

from kdsl.crcl.program import BindingError, Pose
from kdsl.crcl.template import Above, PoseOf, PoseTerm, SlotOf
from kdsl.runtime.geometry import to_crcl, translation
from kdsl.runtime.world import World, local_pose

DESIGN, PLACES, SKU, TRAY = "DesignName", "PartRefAndPose", "SkuName", "KitTray"


class WorldResolver:
    """Pose terms → poses on a world, each computed once (the step's snapshot)."""

    def __init__(self, world: World) -> None:
        self.world = world
        self._cache: dict[tuple, np.ndarray] = {}

    def __call__(self, term: PoseOf | SlotOf, bindings: Mapping[str, str]) -> Pose:
        return to_crcl(self.matrix(term, bindings))

    def matrix(self, term: PoseTerm, bindings: Mapping[str, str]) -> np.ndarray:
        if isinstance(term, Above):
            return translation(dz=float(term.height)) @ self.matrix(term.base, bindings)
        key = (term, tuple(sorted(bindings.items())))
        if key not in self._cache:
            self._cache[key] = self._pose(term, bindings) if isinstance(term, PoseOf) else self._slot(term, bindings)
        return self._cache[key]

    def _pose(self, term: PoseOf, bindings: Mapping[str, str]) -> np.ndarray:
        name = _bound(term.param, bindings)
        pose = self.world.pose(name)
        if pose is None:
            raise BindingError(f"pose({term.param}): {self._why_no_pose(name)}")
        return pose

    def _why_no_pose(self, name: str) -> str:
        if not self.world.exists(name):
            return f"{name} is not in the world"
        t = self.world.things[name]
        if not t.located:
            return f"{name} has no PrimaryLocation"
        return f"the location of {name} (or of a thing it is located relative to) has no pose"

    def _slot(self, term: SlotOf, bindings: Mapping[str, str]) -> np.ndarray:
        w = self.world
        kit, part = _bound(term.kit, bindings), _bound(term.part, bindings)
        where = f"slot({term.kit}, {term.part}) for {part} in {kit}"
        designs = w.links(kit, DESIGN)
        if not designs:
            raise BindingError(f"{where}: {kit} {'is not in the world' if designs is None else 'has no ' + DESIGN}")
        sku = (w.links(part, SKU) or [None])[0]
        if sku is None:
            raise BindingError(f"{where}: {part} has no {SKU}")
        tray = (w.links(kit, TRAY) or [kit])[0]
        frame = w.pose(tray)
        if frame is None:
            raise BindingError(f"{where}: {tray} has no pose")
        places = [p for p in (w.links(designs[0], PLACES) or []) if (w.links(p, SKU) or [None])[0] == sku]
        if not places:
            raise BindingError(f"{where}: design {designs[0]} has no place for {sku}")
        others = [n for n, t in w.things.items() if n != part and t.links.get(SKU) == [sku] and w.pose(n) is not None]
        for place in places:
            inst = w.instance(place)
            local = local_pose(inst) if inst is not None else None
            if local is None:
                continue
            pose = frame @ local
            taken = any(np.linalg.norm(w.pose(o)[:3, 3] - pose[:3, 3]) <= w.tolerance + 1e-9 for o in others)  # type: ignore[index]
            if not taken:
                return pose
        raise BindingError(f"{where}: every place of design {designs[0]} for {sku} is taken")


def _bound(param: str, bindings: Mapping[str, str]) -> str:
    if param not in bindings:
        raise BindingError(f"parameter {param} is not bound to an object")
    return bindings[param]


def target_of(term: PoseTerm, bindings: Mapping[str, str]) -> str | None:
    """The thing a motion goes to: ``pose(p)``'s object; None for a slot or a pose above."""
    return bindings.get(term.param) if isinstance(term, PoseOf) else None
