"""CRCL stage: plain-English descriptions of command templates, for the generated documentation."""

from __future__ import annotations

from decimal import Decimal

from kdsl.crcl.template import Above, CommandTemplate, Field, NameOf, PoseOf, Scalar, SlotOf, Text, format_value
from kdsl.emit.base import format_number


def pose_text(v: Scalar, unit: str) -> str:
    if isinstance(v, PoseOf):
        return f"the pose of {v.param}"
    if isinstance(v, SlotOf):
        return f"the slot of {v.part} in {v.kit}"
    if isinstance(v, Above):
        return f"{format_number(v.height)} {unit} above {pose_text(v.base, unit)}"
    return format_value(v)


def _value_text(v: Scalar, unit: str) -> str:
    if isinstance(v, (PoseOf, SlotOf, Above)):
        return pose_text(v, unit)
    if isinstance(v, Text):
        return f"“{v.value}”"
    if isinstance(v, NameOf):
        return f"the name of {v.param}"
    return format_value(v)


def _values(t: CommandTemplate, element: str) -> list[Scalar]:
    return [f.value for f in t.fields if f.element == element]


def _one(t: CommandTemplate, element: str) -> Field | None:
    return next((f for f in t.fields if f.element == element), None)


def _fraction(v: Scalar) -> str:
    return f"{format_number(v * 100)} %" if isinstance(v, Decimal) else format_value(v)


def describe(t: CommandTemplate, unit: str = "m") -> str:
    """What the robot does at this step, in words: 'Move in a straight line to the pose of part.'"""
    c = t.command
    if c in ("MoveTo", "MoveThroughTo"):
        straight = _values(t, "MoveStraight") == [True]
        how = "in a straight line " if straight else ""
        element = "EndPosition" if c == "MoveTo" else "Waypoint"
        poses = [pose_text(v, unit) for v in _values(t, element)]
        if len(poses) > 1:
            return f"Move {how}through {', '.join(poses[:-1])} to {poses[-1]}."
        return f"Move {how}to {poses[0]}."
    if c == "SetEndEffector":
        (s,) = _values(t, "Setting")
        if s == 1:
            return "Set the end effector fully on (a vacuum cup sucks, a gripper opens)."
        if s == 0:
            return "Set the end effector off (a vacuum cup lets go, a gripper closes)."
        return f"Set the end effector to {_fraction(s)} of its range."
    if c == "Dwell":
        (s,) = _values(t, "DwellTime")
        return f"Wait {format_value(s)} s."
    if c == "Message":
        (m,) = _values(t, "Message")
        return f"Display the message {_value_text(m, unit)}."
    if c == "OpenToolChanger":
        return "Open the tool changer: release the mounted end effector."
    if c == "CloseToolChanger":
        return "Close the tool changer: lock the end effector to the robot."
    f = _one(t, c[3:] if c.startswith("Set") else "")
    if f is not None and f.variant:
        what = f.element.replace("Trans", "translational ").replace("Rot", "rotational ")
        what = what.replace("Speed", "speed").replace("Accel", "acceleration")
        if f.variant.endswith("RelativeType"):
            return f"Set the {what} to {_fraction(f.value)} of the maximum."
        per = {"TransSpeed": f" {unit}/s", "TransAccel": f" {unit}/s²"}.get(f.element, "")
        return f"Set the {what} to {format_value(f.value)}{per}."
    if not t.fields:
        return f"{c}."
    return f"{c} with " + ", ".join(f"{f.element} {_value_text(f.value, unit)}" for f in t.fields) + "."


def vocabulary_table() -> str:
    """The kdsl spelling of every CRCL middle command, as a Markdown table (docs/crcl.md)."""
    from kdsl.crcl.vocabulary import signatures

    lines = ["| CRCL command | kdsl arguments → CRCL element: value |", "| --- | --- |"]
    for s in signatures().values():
        parts = []
        for a in s.args:
            element = a.element + (f" ({a.variant} {a.leaf})" if a.variant else "")
            default = f" = {format_value(a.default)}" if a.default is not None else ""  # type: ignore[arg-type]
            repeat = " (repeatable)" if a.repeat else ""
            parts.append(f"`{a.name}{default}`{repeat} → {element}: {a.describe()}")
        if s.unwritable:
            parts.append("not writable in a table: needs " + ", ".join(e.name for e in s.unwritable))
        lines.append(f"| {s.name} | {'<br>'.join(parts) or '(none)'} |")
    return "\n".join(lines)
