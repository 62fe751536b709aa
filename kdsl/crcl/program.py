"""CRCL stage: command templates + concrete poses → CRCL XML commands and programs.

``instantiate`` binds one action's templates: each parameter to a world object, each
``pose(p)`` and ``slot(kit, part)`` to a concrete pose given by a resolver (at run time the
interpreter reads them from the world database — late binding, paper §3.4), ``above(P, h)``
to ``P`` raised by ``h`` along the workstation's Z axis, ``{p}`` in a message to the object's
name, ``name(p)`` to the object's name. ``program`` wraps commands between ``InitCanon`` and
``EndCanon`` as a ``CRCLProgram`` document of CRCLProgramInstance.xsd.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from decimal import Decimal
from typing import Callable, Iterable, Mapping

from kdsl.crcl.template import (
    PLACEHOLDER,
    Above,
    CommandTemplate,
    Field,
    NameOf,
    PoseOf,
    PoseTerm,
    Scalar,
    SlotOf,
    Text,
    Token,
)
from kdsl.emit.base import format_number

XSI = "http://www.w3.org/2001/XMLSchema-instance"
XSI_TYPE = f"{{{XSI}}}type"

Triple = tuple[Decimal, Decimal, Decimal]


@dataclass(frozen=True)
class Pose:
    """A CRCL PoseType: a point and the X and Z axes of a coordinate system there."""

    point: Triple
    x_axis: Triple = (Decimal(1), Decimal(0), Decimal(0))
    z_axis: Triple = (Decimal(0), Decimal(0), Decimal(1))

    def raised(self, height: Decimal) -> Pose:
        x, y, z = self.point
        return replace(self, point=(x, y, z + height))


class BindingError(ValueError):
    """A template cannot be instantiated: an unbound parameter or an unknown pose."""


# resolver(term, bindings) → the concrete pose of a PoseOf or SlotOf term, objects bound
PoseResolver = Callable[[PoseOf | SlotOf, Mapping[str, str]], Pose]


def static_poses(poses: Mapping[str, Pose], slots: Mapping[tuple[str, str], Pose] | None = None) -> PoseResolver:
    """A resolver from fixed tables: object name → pose, (kit, part) → slot pose."""

    def resolve(term: PoseOf | SlotOf, bindings: Mapping[str, str]) -> Pose:
        if isinstance(term, PoseOf):
            obj = _bound(term.param, bindings)
            if obj not in poses:
                raise BindingError(f"no pose for object {obj}")
            return poses[obj]
        key = (_bound(term.kit, bindings), _bound(term.part, bindings))
        if slots is None or key not in slots:
            raise BindingError(f"no slot pose for part {key[1]} in kit {key[0]}")
        return slots[key]

    return resolve


def _bound(param: str, bindings: Mapping[str, str]) -> str:
    if param not in bindings:
        raise BindingError(f"parameter {param} is not bound to an object")
    return bindings[param]


def resolve_pose(term: PoseTerm, bindings: Mapping[str, str], resolver: PoseResolver) -> Pose:
    if isinstance(term, Above):
        return resolve_pose(term.base, bindings, resolver).raised(term.height)
    return resolver(term, bindings)


# ------------------------------------------------------------------ XML


def _sub(parent: ET.Element, tag: str, text: str | None = None) -> ET.Element:
    e = ET.SubElement(parent, tag)
    if text is not None:
        e.text = text
    return e


def _triple(parent: ET.Element, tag: str, names: tuple[str, str, str], values: Triple) -> None:
    e = _sub(parent, tag)
    for n, v in zip(names, values):
        _sub(e, n, format_number(v))


def _pose_into(e: ET.Element, pose: Pose) -> None:
    _triple(e, "Point", ("X", "Y", "Z"), pose.point)
    _triple(e, "XAxis", ("I", "J", "K"), pose.x_axis)
    _triple(e, "ZAxis", ("I", "J", "K"), pose.z_axis)


def _text(value: Scalar, bindings: Mapping[str, str]) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Decimal):
        return format_number(value)
    if isinstance(value, Text):
        return PLACEHOLDER.sub(lambda m: _bound(m.group(1), bindings), value.value)
    if isinstance(value, Token):
        return value.value
    if isinstance(value, NameOf):
        return _bound(value.param, bindings)
    raise TypeError(f"not a simple value: {value!r}")


def _field_into(parent: ET.Element, f: Field, bindings: Mapping[str, str], resolver: PoseResolver) -> None:
    e = _sub(parent, f.element)
    if f.variant:
        e.set(XSI_TYPE, f.variant)
        _sub(e, f.leaf or "", _text(f.value, bindings))
    elif isinstance(f.value, (PoseOf, Above, SlotOf)):
        _pose_into(e, resolve_pose(f.value, bindings, resolver))
    else:
        e.text = _text(f.value, bindings)


def command_element(
    t: CommandTemplate, command_id: int, bindings: Mapping[str, str], resolver: PoseResolver, tag: str = "MiddleCommand"
) -> ET.Element:
    """One template as a CRCL command element (``<MiddleCommand xsi:type="MoveToType">``)."""
    e = ET.Element(tag)
    e.set(XSI_TYPE, t.type_name)
    _sub(e, "CommandID", str(command_id))
    for f in t.fields:
        _field_into(e, f, bindings, resolver)
    return e


def instantiate(
    templates: Iterable[CommandTemplate],
    bindings: Mapping[str, str],
    resolver: PoseResolver,
    first_id: int = 1,
) -> list[ET.Element]:
    """An action's templates with its parameters bound: CRCL MiddleCommand elements."""
    return [command_element(t, first_id + i, bindings, resolver) for i, t in enumerate(templates)]


def program(commands: Iterable[ET.Element], name: str | None = None) -> str:
    """A CRCLProgram document: InitCanon, the commands (renumbered in order), EndCanon."""
    ET.register_namespace("xsi", XSI)
    root = ET.Element("CRCLProgram")
    root.set(f"{{{XSI}}}noNamespaceSchemaLocation", "CRCLProgramInstance.xsd")
    n = 1
    init = _sub(root, "InitCanon")
    if name:
        _sub(init, "Name", name)
    _sub(init, "CommandID", str(n))
    for c in commands:
        n += 1
        c = _copy(c)
        c.find("CommandID").text = str(n)  # type: ignore[union-attr]
        root.append(c)
    end = _sub(root, "EndCanon")
    _sub(end, "CommandID", str(n + 1))
    ET.indent(root, space="  ")
    text = ET.tostring(root, encoding="unicode", short_empty_elements=True)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + text + "\n"


def _copy(e: ET.Element) -> ET.Element:
    return ET.fromstring(ET.tostring(e))
