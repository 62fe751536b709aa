"""Run-time stage, the geometric world: a scenario's objects with frames, shapes and links.

``World.from_scenario`` reads a scenario's ``world`` instances with NIST's conventions (the
pose convention of docs/sql.md, the shape convention of ``geometry``):

- every named instance is a *thing*; its class-typed attributes (name references and
  contained instances alike) are *links* — ``kit.KitTray``, ``robot.EndEffector`` — which the
  paths of predicate definitions follow;
- a thing with a ``PrimaryLocation`` is located: its frame parent is the location's
  ``RefObjectName`` and its local pose the location's Point, XAxis and ZAxis; the thing
  located relative to itself (the workstation) is the root; a location without a pose (a
  ``RelativeLocation``) leaves the thing, and everything located relative to it, without one;
- its shape is its ``InternalShape``, or else the ``Shape`` of the thing a name reference of
  it names (its stock keeping unit, ``SkuName``).

The world is mutable — the simulator moves things and changes links — and ``copy()`` gives
an independent one. Poses are composed on demand along the frame chain, so moving a kit moves
its tray and the parts in it. ``poses=`` replaces the composed initial poses by given ones
(the world database's ``ComposedPose`` view: late binding, see ``kdsl.runtime.database``).
"""

from __future__ import annotations

import copy as _copy
from dataclasses import dataclass, field

import numpy as np

from kdsl import ir
from kdsl.lower.classes import ClassIndex
from kdsl.runtime.geometry import IDENTITY, Shape, box, inverse, pose_matrix

LOCATION = "PrimaryLocation"
REF = "RefObjectName"
POINT, X_AXIS, Z_AXIS = "Point", "XAxis", "ZAxis"
SHAPE_OWN, SHAPE_OF_SKU = "InternalShape", "Shape"


class Schema(ClassIndex):
    """The model's class index (kdsl.lower.classes), asked for attributes themselves."""

    def attrs(self, cls: str) -> list[ir.Attribute]:
        """Every attribute of ``cls``, the root class's first."""
        return [a for _, a in self.attributes(cls)]

    def attribute(self, cls: str, name: str) -> ir.Attribute | None:
        found = self.declaration(cls, name)
        return found[1] if found is not None else None


@dataclass
class Thing:
    """A world instance: its frame (parent and local pose), its shape and its links."""

    name: str
    cls: str
    parent: str | None = None  # frame parent; None for the root and for things not located
    local: np.ndarray | None = None  # pose relative to the parent; None: no pose
    located: bool = False
    shape: Shape | None = None
    links: dict[str, list[str]] = field(default_factory=dict)


def _slot(inst: ir.Instance, name: str) -> ir.Value | None:
    for s in inst.slots:
        if s.attribute == name:
            return s.value
    return None


def _values(v: ir.Value | None) -> list[ir.Value]:
    if v is None:
        return []
    return list(v.items) if isinstance(v, ir.ListValue) else [v]


def _number(inst: ir.Instance | None, name: str) -> float | None:
    v = _slot(inst, name) if inst is not None else None
    return float(v.value) if isinstance(v, ir.Number) else None


def _triple(inst: ir.Value | None, names: str) -> tuple[float, float, float] | None:
    if not isinstance(inst, ir.Instance):
        return None
    vals = [_number(inst, n) for n in names]
    return None if any(v is None for v in vals) else tuple(vals)  # type: ignore[return-value]


def instances_of(scenario: ir.Scenario) -> dict[str, ir.Instance]:
    """Every instance of the world, nested ones too, by name, in declaration order."""
    out: dict[str, ir.Instance] = {}
    stack = list(reversed(scenario.world))
    while stack:
        inst = stack.pop()
        out.setdefault(inst.name, inst)
        nested = [v for s in inst.slots for v in _values(s.value) if isinstance(v, ir.Instance)]
        stack.extend(reversed(nested))
    return out


def local_pose(location: ir.Instance) -> np.ndarray | None:
    point = _triple(_slot(location, POINT), "XYZ")
    x_axis = _triple(_slot(location, X_AXIS), "IJK")
    z_axis = _triple(_slot(location, Z_AXIS), "IJK")
    if point is None or x_axis is None or z_axis is None:
        return None
    return pose_matrix(point, x_axis, z_axis)


def shape_of(inst: ir.Instance) -> Shape | None:
    """A BoxyShape (Length, Width, Height) or CylindricalShape (Diameter, Height) instance."""
    has_top = _slot(inst, "HasTop")
    top = has_top.value if isinstance(has_top, ir.Bool) else True
    length, width, height = (_number(inst, n) for n in ("Length", "Width", "Height"))
    if length is not None and width is not None and height is not None:
        return Shape.boxy(length, width, height, top, inst.name)
    diameter = _number(inst, "Diameter")
    if diameter is not None and height is not None:
        return Shape.cylinder(diameter, height, top, inst.name)
    return None


class World:
    """The geometric world of one scenario: things, their frames, shapes and links."""

    def __init__(self, model: ir.Model, scenario: ir.Scenario, schema: Schema | None = None) -> None:
        self.model = model
        self.scenario = scenario
        self.schema = schema or Schema(model)
        tol = model.setting("contact_tolerance")
        self.tolerance = float(tol.value) if isinstance(tol, ir.Number) else 0.0
        self.things: dict[str, Thing] = {}
        self.instances: dict[str, ir.Instance] = {}
        self.declared = {o.name: o.type for o in scenario.objects}  # the planning objects
        self.root: str | None = None
        self.version = 0  # bumped by every change; evaluators cache per version

    # ------------------------------------------------------------------ building

    @classmethod
    def from_scenario(
        cls, model: ir.Model, scenario: ir.Scenario, poses: dict[str, np.ndarray] | None = None
    ) -> World:
        w = cls(model, scenario)
        w.instances = instances_of(scenario)
        for name, inst in w.instances.items():
            w.things[name] = w._thing(inst)
        if poses is not None:
            w._use_poses(poses)
        return w

    def _thing(self, inst: ir.Instance) -> Thing:
        t = Thing(inst.name, inst.cls)
        for s in inst.slots:
            a = self.schema.attribute(inst.cls, s.attribute)
            if a is None or not self.schema.is_class(a.type):
                continue
            names = [v.name for v in _values(s.value) if isinstance(v, (ir.Instance, ir.Ref))]
            t.links[s.attribute] = names
        location = _slot(inst, LOCATION)
        if isinstance(location, ir.Instance):
            ref = _slot(location, REF)
            t.located = True
            if isinstance(ref, ir.Ref) and ref.name == inst.name:
                t.parent, t.local = None, IDENTITY.copy()
                self.root = self.root or inst.name
            elif isinstance(ref, ir.Ref):
                t.parent, t.local = ref.name, local_pose(location)
        own = _slot(inst, SHAPE_OWN)
        if isinstance(own, ir.Instance):
            t.shape = shape_of(own)
        else:
            for s in inst.slots:
                if isinstance(s.value, ir.Ref) and s.value.name in self.instances:
                    sku_shape = _slot(self.instances[s.value.name], SHAPE_OF_SKU)
                    if isinstance(sku_shape, ir.Instance):
                        t.shape = shape_of(sku_shape)
                        break
        return t

    def _use_poses(self, poses: dict[str, np.ndarray]) -> None:
        """Initial poses from elsewhere (workstation coordinates): locals follow from them."""
        for t in self.things.values():
            if not t.located:
                continue
            if t.name not in poses:
                t.local = None
            elif t.parent is None:
                t.local = poses[t.name].copy()
            elif t.parent in poses:
                t.local = inverse(poses[t.parent]) @ poses[t.name]
            else:
                t.local = None

    def copy(self) -> World:
        """An independent world (the model, scenario and schema are shared; they are immutable)."""
        new = _copy.copy(self)
        new.things = {n: _copy.deepcopy(t) for n, t in self.things.items()}
        return new

    # ------------------------------------------------------------------ reading

    def cls_of(self, name: str) -> str | None:
        t = self.things.get(name)
        return t.cls if t is not None else self.declared.get(name)

    def exists(self, name: str) -> bool:
        return name in self.things

    def links(self, name: str, attribute: str) -> list[str] | None:
        """The names an attribute of a thing holds; None when the thing is not in the world."""
        t = self.things.get(name)
        if t is None:
            return None
        return list(t.links.get(attribute, ()))

    def instance(self, name: str) -> ir.Instance | None:
        return self.instances.get(name)

    def pose(self, name: str) -> np.ndarray | None:
        """The pose of a thing in workstation coordinates, composed along its frame chain."""
        m = IDENTITY
        seen: set[str] = set()
        current: str | None = name
        while current is not None:
            t = self.things.get(current)
            if t is None or t.local is None or current in seen:  # missing, no pose, or a cycle
                return None
            seen.add(current)
            m = t.local @ m
            current = t.parent
        return m

    def box(self, name: str) -> tuple[np.ndarray, np.ndarray] | None:
        t = self.things.get(name)
        if t is None or t.shape is None:
            return None
        pose = self.pose(name)
        return None if pose is None else box(pose, t.shape)

    def solids(self) -> list[str]:
        """Things with a pose and a shape: the boxes of spatial reasoning, in declaration order."""
        return [n for n, t in self.things.items() if t.shape is not None and self.pose(n) is not None]

    def children(self, name: str) -> list[str]:
        return [n for n, t in self.things.items() if t.parent == name]

    def subtree(self, name: str) -> set[str]:
        """A thing and everything located relative to it, directly or not."""
        out, stack = set(), [name]
        while stack:
            n = stack.pop()
            if n not in out:
                out.add(n)
                stack.extend(self.children(n))
        return out

    def frame_chain(self, name: str) -> list[str]:
        out, current = [], self.things[name].parent if name in self.things else None
        while current is not None and current not in out:
            out.append(current)
            current = self.things[current].parent if current in self.things else None
        return out

    # ------------------------------------------------------------------ changing

    def _changed(self) -> None:
        self.version += 1

    def add(self, thing: Thing) -> None:
        self.things[thing.name] = thing
        self._changed()

    def place(self, name: str, pose: np.ndarray) -> None:
        """Put a thing at a workstation pose, keeping its frame parent."""
        t = self.things[name]
        parent = self.pose(t.parent) if t.parent is not None else IDENTITY
        t.local = inverse(parent) @ pose if parent is not None else None
        self._changed()

    def reparent(self, name: str, parent: str | None) -> None:
        """Locate a thing relative to another (or to nothing), where it is now."""
        pose = self.pose(name)
        t = self.things[name]
        t.parent, t.located = parent, True
        if pose is None:
            t.local = None
        else:
            base = self.pose(parent) if parent is not None else IDENTITY
            t.local = inverse(base) @ pose if base is not None else None
        self._changed()

    def set_links(self, owner: str, attribute: str, names: list[str]) -> None:
        self.things[owner].links[attribute] = list(names)
        self._changed()

    def add_link(self, owner: str, attribute: str, name: str) -> None:
        values = self.things[owner].links.setdefault(attribute, [])
        if name not in values:
            values.append(name)
        self._changed()

    def unlink(self, names: set[str], keep_within: set[str]) -> None:
        """Remove ``names`` from the links of every thing outside ``keep_within``."""
        for owner, t in self.things.items():
            if owner in keep_within:
                continue
            for attr, values in t.links.items():
                if any(v in names for v in values) and self._contains(t.cls, attr):
                    t.links[attr] = [v for v in values if v not in names]
        self._changed()

    def _contains(self, cls: str, attribute: str) -> bool:
        """A contained attribute (not a name reference) of a class type."""
        a = self.schema.attribute(cls, attribute)
        return a is not None and not a.ref and self.schema.is_class(a.type)

    def container_attribute(self, owner: str, cls: str) -> str | None:
        """The first contained, class-typed attribute of ``owner`` that can hold a ``cls``,
        other than its location and shapes."""
        t = self.things.get(owner)
        if t is None or not t.cls:
            return None
        for a in self.schema.attrs(t.cls):
            if a.ref or not self.schema.is_class(a.type) or a.name in (LOCATION, "SecondaryLocation"):
                continue
            if self.schema.conforms(cls, a.type):
                return a.name
        return None
