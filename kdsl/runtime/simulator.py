"""Run-time stage, the world simulator: an action's CRCL commands carried out on the world.

The simulator stands in for the robot and its sensors (paper, Fig. 6): it executes the
command table of each plan step, with the step's poses, and changes the geometric world as a
robot would. It reads NIST's class model for what a robot holds (``Conventions``):

- a motion (``MoveTo``, ``MoveThroughTo``) puts the robot's tool frame at the pose; what the
  tool holds moves with it (frames compose, so a held kit carries its tray and parts);
- ``SetEndEffector`` grasps or releases, by the mounted effector's kind: a vacuum effector
  (class ``VacuumEffector``) holds when the setting is above 0, a gripper when it is below 1.
  A grasp takes the thing the tool was last sent to (``pose(p)``); a release leaves the held
  thing where it is, located relative to its *support*: the smallest box whose footprint
  holds the thing's and whose extent along z holds its bottom (a part in a kit tray, a tray on
  a table), else the workstation. The support's container attribute that fits the thing (the
  table's ``SolidObject``, the kit's ``Part``, searched up the support's frame chain) gets it;
- ``CloseToolChanger`` mounts the end effector whose origin is at the tool point (within the
  contact tolerance): the robot's ``EndEffector`` names it and its holder lets it go;
  ``OpenToolChanger`` leaves the mounted effector in the thing the tool was sent to;
- other commands (messages, dwells, speeds) change nothing.

A thing the plan names but the world lacks — NIST's kit, which exists only from create-kit on —
comes into the world with the first step that names it, *assembled* from that step's objects:
each required contained attribute of its class takes the step's object of fitting class
(``Kit.KitTray`` ← the kit tray), each required reference the world's only thing of its class
(or the one that shares a reference with those objects: the design for the tray's SKU); it
takes the frame of its first part, which is then located at its origin (NIST: "the locating
point of the KitTray in the kit should be (0,0,0)").

Faults, for testing the monitor, are physical and say nothing of the FMEA: ``drop`` (the held
thing falls, straight down, at the start of the step: onto the highest top below it, into an
open container whose footprint holds it, or to the floor, z = 0), ``stick`` (the step's release
does not let go) and ``miss`` (the step's grasp takes nothing).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from decimal import Decimal
from typing import Mapping

import numpy as np

from kdsl import ir
from kdsl.crcl.template import Above, CommandTemplate, PoseOf, SlotOf
from kdsl.runtime import rcc8
from kdsl.runtime.binding import WorldResolver, target_of
from kdsl.runtime.geometry import IDENTITY, translation
from kdsl.runtime.world import Thing, World

FAULTS = ("drop", "stick", "miss")
INSIDE = (rcc8.EQ, rcc8.TPP, rcc8.NTPP)  # a's extent within b's along an axis
APART = (rcc8.DC, rcc8.EC)


@dataclass(frozen=True)
class Conventions:
    """NIST's names for what robots hold (kitting.xsd), as data."""

    robot_class: str = "Robot"
    mounted: str = "EndEffector"  # Robot: the end effector attached to it
    held: str = "HeldObject"  # EndEffector: the thing it holds
    effector_class: str = "EndEffector"
    suction_classes: tuple[str, ...] = ("VacuumEffector",)  # hold while the setting is above 0


@dataclass
class Tool:
    frame: str  # the name of the tool's frame in the world ("robot_1/tool")
    robot: str
    at: str | None = None  # the thing the tool was last sent to
    held: str | None = None


@dataclass
class StepRun:
    """What the simulator did during one step: events in words, and whether the fault acted."""

    events: list[str] = field(default_factory=list)
    fault_acted: bool = False


class Simulator:
    def __init__(self, world: World, conventions: Conventions | None = None) -> None:
        self.world = world
        self.conv = conventions or Conventions()
        self.tools: dict[str, Tool] = {}

    def copy(self, world: World) -> Simulator:
        new = Simulator(world, self.conv)
        new.tools = {r: Tool(t.frame, t.robot, t.at, t.held) for r, t in self.tools.items()}
        return new

    # ------------------------------------------------------------------ one step

    def run(
        self,
        action: ir.Action,
        bindings: Mapping[str, str],
        templates: list[CommandTemplate],
        resolver: WorldResolver,
        fault: str | None = None,
    ) -> StepRun:
        out = StepRun()
        tool = self._tool(action, bindings)
        if fault == "drop":
            if tool is not None and tool.held is not None:
                out.events.append(self._drop(tool))
                out.fault_acted = True
            else:
                out.events.append("drop: the robot holds nothing")
        for t in templates:
            self._command(t, bindings, resolver, tool, fault, out)
        return out

    def _command(self, t: CommandTemplate, bindings, resolver: WorldResolver, tool: Tool | None, fault, out: StepRun) -> None:  # type: ignore[no-untyped-def]
        if tool is None:
            return
        targets = [f.value for f in t.fields if isinstance(f.value, (PoseOf, Above, SlotOf))]
        if targets:
            term = targets[-1]
            self.world.place(tool.frame, resolver.matrix(term, bindings))
            tool.at = target_of(term, bindings)
        elif t.command == "SetEndEffector":
            setting = next((f.value for f in t.fields if f.element == "Setting"), None)
            if isinstance(setting, Decimal):
                self._set_effector(tool, setting, fault, out)
        elif t.command == "CloseToolChanger":
            out.events.append(self._mount(tool))
        elif t.command == "OpenToolChanger":
            event = self._unmount(tool)
            if event:
                out.events.append(event)

    # ------------------------------------------------------------------ the tool

    def _tool(self, action: ir.Action, bindings: Mapping[str, str]) -> Tool | None:
        robots = [bindings[p.name] for p in action.params if p.name in bindings and self._is(bindings[p.name], self.conv.robot_class)]
        if not robots:
            return None
        robot = robots[0]
        if robot not in self.tools:
            frame = f"{robot}/tool"
            home = self.world.pose(robot)
            self.world.add(Thing(frame, "", None, home.copy() if home is not None else IDENTITY.copy(), located=True))
            self.tools[robot] = Tool(frame, robot)
        return self.tools[robot]

    def _is(self, name: str, cls: str) -> bool:
        c = self.world.cls_of(name)
        return c is not None and self.world.schema.conforms(c, cls)

    def _mounted(self, tool: Tool) -> str | None:
        values = self.world.links(tool.robot, self.conv.mounted)
        return values[0] if values else None

    def _holds_at(self, effector: str | None, setting: Decimal) -> bool:
        cls = self.world.cls_of(effector) if effector else None
        if cls is not None and any(self.world.schema.conforms(cls, s) for s in self.conv.suction_classes):
            return setting > 0
        return setting < 1

    def _set_effector(self, tool: Tool, setting: Decimal, fault: str | None, out: StepRun) -> None:
        effector = self._mounted(tool)
        if effector is None:
            out.events.append(f"SetEndEffector {setting}: {tool.robot} has no end effector")
            return
        if self._holds_at(effector, setting):
            if tool.held is None:
                if fault == "miss":
                    out.events.append(f"miss: {effector} took nothing at {tool.at}")
                    out.fault_acted = True
                    return
                out.events.append(self._grasp(tool, effector))
        elif tool.held is not None:
            if fault == "stick":
                out.events.append(f"stick: {tool.held} stays in {effector}")
                out.fault_acted = True
                return
            out.events.append(self._release(tool, effector))

    def _grasp(self, tool: Tool, effector: str) -> str:
        w, obj = self.world, tool.at
        if obj is None or obj not in w.things or w.pose(obj) is None:
            return f"{effector} took nothing (the tool is not at a thing)"
        inside = w.subtree(obj)
        w.unlink(inside, keep_within=inside)
        w.reparent(obj, effector)
        tool.held = obj
        if self.conv.held in {a.name for a in w.schema.attrs(w.things[effector].cls)}:
            w.set_links(effector, self.conv.held, [obj])
        return f"{effector} took {obj}"

    def _release(self, tool: Tool, effector: str) -> str:
        obj = tool.held
        assert obj is not None
        tool.held = None
        if self.conv.held in self.world.things[effector].links:
            self.world.set_links(effector, self.conv.held, [])
        support = self.settle(obj)
        return f"{effector} let go of {obj}, now on or in {support or 'the workstation'}"

    def _drop(self, tool: Tool) -> str:
        obj = tool.held
        assert obj is not None
        effector = self._mounted(tool)
        tool.held = None
        if effector is not None and self.conv.held in self.world.things[effector].links:
            self.world.set_links(effector, self.conv.held, [])
        self.world.reparent(obj, None)
        self.fall(obj)
        support = self.settle(obj)
        return f"drop: {obj} fell onto or into {support or 'the floor'}"

    def _mount(self, tool: Tool) -> str:
        w = self.world
        if self._mounted(tool) is not None:
            return f"CloseToolChanger: {tool.robot} has an end effector already"
        point = w.pose(tool.frame)[:3, 3]  # type: ignore[index]
        best, best_d = None, w.tolerance + 1e-9
        for name in w.things:
            if not self._is(name, self.conv.effector_class) or (pose := w.pose(name)) is None:
                continue
            d = float(np.linalg.norm(pose[:3, 3] - point))
            if d <= best_d:
                best, best_d = name, d
        if best is None:
            return "CloseToolChanger: no end effector at the tool"
        inside = w.subtree(best)
        w.unlink(inside, keep_within=inside)
        w.reparent(best, tool.frame)
        if tool.robot in w.things:
            w.set_links(tool.robot, self.conv.mounted, [best])
        return f"{tool.robot} mounted {best}"

    def _unmount(self, tool: Tool) -> str | None:
        w = self.world
        effector = self._mounted(tool)
        if effector is None:
            return None
        w.set_links(tool.robot, self.conv.mounted, [])
        place = tool.at if tool.at is not None and tool.at in w.things else None
        w.reparent(effector, place)
        if place is not None:
            self._contain(place, effector)
        return f"{tool.robot} left {effector} in {place or 'the workstation'}"

    # ------------------------------------------------------------------ support and gravity

    def extent(self, name: str) -> tuple[np.ndarray, np.ndarray] | None:
        """A thing's box, or the box around the boxes of the things located relative to it."""
        own = self.world.box(name)
        if own is not None:
            return own
        boxes = [b for n in self.world.subtree(name) if (b := self.world.box(n)) is not None]
        if not boxes:
            return None
        return np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)

    def _others(self, name: str) -> list[tuple[str, np.ndarray, np.ndarray]]:
        w = self.world
        excluded = w.subtree(name)
        for tool in self.tools.values():
            excluded |= w.subtree(tool.frame)
        return [(n, *w.box(n)) for n in w.solids() if n not in excluded]  # type: ignore[misc]

    def support(self, name: str) -> str | None:
        """The smallest box that holds the thing's footprint and its bottom (else None)."""
        ext = self.extent(name)
        if ext is None:
            return None
        lo, hi = ext
        tol = self.world.tolerance + rcc8.EPSILON
        best, best_volume = None, None
        for n, blo, bhi in self._others(name):
            codes = rcc8.interval_relations(lo, hi, blo, bhi, self.world.tolerance)
            if codes[0] not in INSIDE or codes[1] not in INSIDE:
                continue
            if not (blo[2] - tol <= lo[2] <= bhi[2] + tol):
                continue
            volume = float(np.prod(bhi - blo))
            if best_volume is None or volume < best_volume:
                best, best_volume = n, volume
        return best

    def settle(self, name: str) -> str | None:
        """Locate a thing relative to its support, and put it in the support's container."""
        support = self.support(name)
        self.world.reparent(name, support)
        if support is not None:
            self._contain(support, name)
        return support

    def _contain(self, place: str, name: str) -> None:
        cls = self.world.cls_of(name)
        if cls is None:
            return
        for owner in [place, *self.world.frame_chain(place)]:
            attr = self.world.container_attribute(owner, cls)
            if attr is not None:
                self.world.add_link(owner, attr, name)
                return

    def fall(self, name: str) -> None:
        """Move a thing straight down until it rests on something, or on the floor (z = 0)."""
        ext = self.extent(name)
        pose = self.world.pose(name)
        if ext is None or pose is None:
            return
        lo, hi = ext
        tol = self.world.tolerance + rcc8.EPSILON
        land = 0.0
        for n, blo, bhi in self._others(name):
            codes = rcc8.interval_relations(lo, hi, blo, bhi, self.world.tolerance)
            if codes[0] in APART or codes[1] in APART:
                continue
            shape = self.world.things[n].shape
            open_top = shape is not None and not shape.has_top
            if open_top and codes[0] in INSIDE and codes[1] in INSIDE and lo[2] >= blo[2] - tol:
                land = max(land, float(blo[2]))
            elif lo[2] >= bhi[2] - tol:
                land = max(land, float(bhi[2]))
        self.world.place(name, translation(dz=land - float(lo[2])) @ pose)

    # ------------------------------------------------------------------ things that come into being

    def bring_in(self, action: ir.Action, bindings: Mapping[str, str]) -> list[str]:
        """Assemble the step's objects the world does not have yet; return their names."""
        made = []
        for p in action.params:
            name = bindings.get(p.name)
            if name is None or self.world.exists(name) or name not in self.world.declared:
                continue
            self._assemble(name, self.world.declared[name], [bindings[q.name] for q in action.params if q.name in bindings])
            made.append(name)
        return made

    def _assemble(self, name: str, cls: str, objects: list[str]) -> None:
        w = self.world
        t = Thing(name, cls)
        parts: list[str] = []
        for a in w.schema.attrs(cls):
            if not w.schema.is_class(a.type) or a.min < 1 or a.many:
                continue
            if not a.ref:
                fit = next((o for o in objects if o != name and w.exists(o) and self._is(o, a.type)), None)
                if fit is not None:
                    t.links[a.name] = [fit]
                    parts.append(fit)
        for a in w.schema.attrs(cls):
            if a.ref and w.schema.is_class(a.type) and a.min >= 1 and not a.many:
                choice = self._referent(a.type, parts)
                if choice is not None:
                    t.links[a.name] = [choice]
        w.add(t)
        first = next((p for p in parts if w.things[p].located), None)
        if first is not None:
            p = w.things[first]
            t.parent, t.local, t.located = p.parent, p.local, True
            p.parent, p.local = name, IDENTITY.copy()

    def _referent(self, cls: str, parts: list[str]) -> str | None:
        w = self.world
        candidates = [n for n, t in w.things.items() if t.cls and w.schema.conforms(t.cls, cls)]
        if len(candidates) > 1:
            shared = {v for p in parts for vs in w.things[p].links.values() for v in vs}
            sharing = [c for c in candidates if any(v in shared for vs in w.things[c].links.values() for v in vs)]
            candidates = sharing or candidates
        return candidates[0] if candidates else None
