"""Lowering for SQL, poses: where NIST's pose convention lives in the relational model.

An object's ``PrimaryLocation`` is a location whose ``RefObjectName`` names the reference
object; a location with ``Point`` (``X``, ``Y``, ``Z``), ``XAxis`` and ``ZAxis`` (``I``, ``J``,
``K``) is a pose — the element names of NIST's kitting.xsd. The SQL target's pose views are
written from these slots; a model without the convention has no pose views.
"""

from __future__ import annotations

from dataclasses import dataclass

from kdsl.lower.relational import Relational, Slot


@dataclass(frozen=True)
class PoseNames:
    """The classes and columns of NIST's pose convention (kitting.xsd element names)."""

    solid: Slot  # SolidObject.PrimaryLocation
    ref: Slot  # PhysicalLocation.RefObjectName
    point: Slot  # PoseLocation.Point
    x_axis: Slot
    z_axis: Slot
    xyz: tuple[Slot, Slot, Slot]  # Point.X, .Y, .Z
    x_ijk: tuple[Slot, Slot, Slot]  # Vector.I, .J, .K
    z_ijk: tuple[Slot, Slot, Slot]


def pose_names(rel: Relational) -> PoseNames | None:
    """Find NIST's pose convention in the model, or None when the model does not follow it.

    An object's ``PrimaryLocation`` (a class-typed attribute) is a location whose
    ``RefObjectName`` names the reference object; a location with ``Point``, ``XAxis`` and
    ``ZAxis`` is a pose (Point: X, Y, Z; axes: I, J, K).
    """

    def declared(name: str, *, below: str | None = None) -> Slot | None:
        for c in rel.class_order:
            if below is not None and below not in rel.ancestors(c) and c not in rel.ancestors(below):
                continue
            for a in rel.classes[c].attributes:
                if a.name == name and not a.many:
                    return rel.slot(c, a)
        return None

    solid = declared("PrimaryLocation")
    if solid is None or solid.target is None:
        return None
    location = solid.target
    ref = declared("RefObjectName", below=location)
    point, x_axis, z_axis = (declared(n, below=location) for n in ("Point", "XAxis", "ZAxis"))
    if ref is None or ref.target is None or point is None or x_axis is None or z_axis is None:
        return None
    if point.target is None or x_axis.target is None or z_axis.target is None:
        return None
    if not (point.owner == x_axis.owner == z_axis.owner):
        return None
    xyz = tuple(rel.find_slot(point.target, n) for n in ("X", "Y", "Z"))
    x_ijk = tuple(rel.find_slot(x_axis.target, n) for n in ("I", "J", "K"))
    z_ijk = tuple(rel.find_slot(z_axis.target, n) for n in ("I", "J", "K"))
    for group in (xyz, x_ijk, z_ijk):
        if any(s is None or s.many or s.target is not None for s in group):
            return None
        if len({s.table for s in group}) != 1:  # type: ignore[union-attr]
            return None
    return PoseNames(solid, ref, point, x_axis, z_axis, xyz, x_ijk, z_ijk)  # type: ignore[arg-type]
