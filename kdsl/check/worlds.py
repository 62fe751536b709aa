"""Check stage: world instances of scenarios — classes, attributes and values.

An instance has a known (KD101), concrete (KD112) class (KD121 for a simple type); if it is
also a scenario object, its class fits the object's (KD105). Instance names, nested ones
included, are unique in a scenario (KD102). Each value belongs to a known attribute of the
class or its ancestors (KD113), given once unless the attribute is many-valued (KD102),
and fits the attribute's type (KD114): a number for number types, a string, true/false, an
enumeration value, a nested instance of a fitting class (KD105) or the name of a world
instance or scenario object of a fitting class (KD101, KD105). Values stay inside their
type's restriction (KD116). A missing required attribute is a warning (KD115): NIST's own
data leaves some out, and a partial world is still useful to the planner.
"""

from __future__ import annotations

import re
from datetime import datetime
from decimal import Decimal

from kdsl import ir
from kdsl.check.classes import IMPLICIT_BOUNDS, describe_bounds
from kdsl.check.context import Context, plural, where
from kdsl.check.scenarios import scenario_objects
from kdsl.diagnostics import did_you_mean
from kdsl.prelude import INTEGER_TYPES, NUMERIC_TYPES
from kdsl.values import describe

_NMTOKEN = re.compile(r"[\w.\-:\u00b7]+")
_NCNAME = re.compile(r"[^\W\d][\w.\-]*")


def check_worlds(ctx: Context) -> None:
    for sc in ctx.model.scenarios:
        if ctx.sym.scenarios.get(sc.name) is sc and sc.world:
            _World(ctx, sc).check()


def all_instances(world: tuple[ir.Instance, ...]) -> list[ir.Instance]:
    """Every instance of a world, nested ones included, in source order."""
    out: list[ir.Instance] = []
    stack: list[ir.Value] = list(reversed(world))
    while stack:
        v = stack.pop()
        if isinstance(v, ir.Instance):
            out.append(v)
            stack.extend(reversed([s.value for s in v.slots]))
        elif isinstance(v, ir.ListValue):
            stack.extend(reversed(v.items))
    return out


class _World:
    def __init__(self, ctx: Context, sc: ir.Scenario) -> None:
        self.ctx = ctx
        self.sym = ctx.sym
        self.sc = sc
        self.objects = scenario_objects(ctx, sc, report=False)
        self.instances: dict[str, ir.Instance] = {}

    def check(self) -> None:
        everything = all_instances(self.sc.world)
        for inst in everything:
            first = self.instances.get(inst.name)
            if first is not None:
                self.ctx.error(
                    "KD102",
                    f"world instance '{inst.name}' is defined twice in scenario '{self.sc.name}'",
                    inst.span,
                    hint=f"the first is{where(first.span)}"
                    + ("; an unnamed nested instance is called <parent>_<Attribute>" if "_" in inst.name else ""),
                )
                continue
            self.instances[inst.name] = inst
        for inst in everything:
            self._instance(inst)

    # ------------------------------------------------------------ one instance
    def _class_span(self, inst: ir.Instance) -> ir.Span | None:
        span = self.ctx.loc.name(inst.span, inst.cls)
        if span is inst.span:
            span = self.ctx.loc.name(inst.span, inst.cls, after=inst.span, line=True)
        return span

    def _instance(self, inst: ir.Instance) -> None:
        ctx, sym = self.ctx, self.sym
        kind = sym.type_kind(inst.cls)
        if kind is None:
            ctx.unknown("class", inst.cls, self._class_span(inst), sym.classes, hint="a world instance is 'name: Class'")
            return
        if kind != "class":
            ctx.error(
                "KD121",
                f"'{inst.cls}' is a {'built-in' if kind == 'builtin' else kind} type; a world instance needs a class",
                self._class_span(inst),
            )
            return
        cls = sym.classes[inst.cls]
        if cls.abstract:
            concrete = sym.index.concrete_below(inst.cls)
            ctx.error(
                "KD112",
                f"'{inst.name}' is an instance of the abstract class '{inst.cls}'",
                self._class_span(inst),
                hint=f"use one of its concrete subclasses: {', '.join(concrete)}" if concrete else "abstract classes have no instances",
            )
        declared = self.objects.get(inst.name)
        if declared is not None and not sym.conforms(inst.cls, declared):
            ctx.error(
                "KD105",
                f"'{inst.name}' is declared a {declared} under 'objects', but its world instance is a {inst.cls}",
                self._class_span(inst),
                hint=f"the world instance of an object must be a {declared} or one of its subclasses",
            )
        self._slots(inst)

    def _slots(self, inst: ir.Instance) -> None:
        ctx, sym = self.ctx, self.sym
        attrs = sym.attributes(inst.cls)
        given: dict[str, list[ir.Slot]] = {}
        for slot in inst.slots:
            attr = attrs.get(slot.attribute)
            if attr is None:
                ctx.error(
                    "KD113",
                    f"class '{inst.cls}' has no attribute '{slot.attribute}'",
                    slot.span,
                    hint=did_you_mean(slot.attribute, attrs)
                    or f"the attributes of {inst.cls} are: {', '.join(attrs) or 'none'}",
                )
                continue
            given.setdefault(slot.attribute, []).append(slot)
        for name, slots in given.items():
            attr = attrs[name][0]
            if not attr.many and len(slots) > 1:
                ctx.error(
                    "KD102",
                    f"'{inst.name}' gives '{name}' twice, but it has one value",
                    slots[1].span,
                    hint=f"the first is{where(slots[0].span)}",
                )
            values: list[ir.Value] = []
            for slot in slots:
                if isinstance(slot.value, ir.ListValue):
                    if not attr.many:
                        items = slot.value.items
                        if len(items) > 1 and items[0].span is not None and items[0].span == slot.value.span:
                            # repeated lines, merged into one list by the loader
                            ctx.error(
                                "KD102",
                                f"'{inst.name}' gives '{name}' {len(items)} times, but it has one value",
                                items[1].span,
                                hint=f"the first is{where(items[0].span)}",
                            )
                        else:
                            ctx.error(
                                "KD114",
                                f"'{name}' has one value, but is given a list",
                                slot.value.span or slot.span,
                                hint=f"{name} is [{attr.min}..{attr.max}]; give a single value",
                            )
                        continue
                    values.extend(slot.value.items)
                else:
                    values.append(slot.value)
            if attr.max is not None and attr.many and len(values) > attr.max:
                ctx.error(
                    "KD114",
                    f"'{name}' takes at most {plural(attr.max, 'value')}, and is given {len(values)}",
                    slots[0].span,
                )
            for v in values:
                self._value(attr, v, slots[0].span)
        for name, (attr, _owner) in attrs.items():
            count = sum(len(s.value.items) if isinstance(s.value, ir.ListValue) else 1 for s in given.get(name, []))
            if count < attr.min:
                what = f"no {name}" if count == 0 else f"{count} of the {attr.min} values of {name}"
                ctx.warning(
                    "KD115",
                    f"{inst.cls} '{inst.name}' has {what}, which is required",
                    inst.span,
                    hint=f"{name}: {'ref ' if attr.ref else ''}{attr.type} [{attr.min}..{attr.max if attr.max is not None else '*'}]"
                    f"{where(attr.span).replace(' at ', ', declared at ')}",
                )

    # ------------------------------------------------------------ one value
    def _value(self, attr: ir.Attribute, v: ir.Value, slot_span: ir.Span | None) -> None:
        span = v.span or slot_span
        kind = self.sym.type_kind(attr.type)
        if kind is None:
            return  # reported with the class
        if isinstance(v, ir.ListValue):
            self.ctx.error("KD114", f"'{attr.name}' is given a list inside a list", span)
            return
        if kind == "class":
            self._object_value(attr, v, span)
        elif kind == "enum":
            self._enum_value(attr, v, span)
        else:
            self._simple_value(attr, v, span)

    def _wrong_kind(self, attr: ir.Attribute, v: ir.Value, span: ir.Span | None, wants: str, hint: str | None = None) -> None:
        self.ctx.error("KD114", f"'{attr.name}' takes {wants}, not {describe(v)}", span, hint=hint)

    def _object_value(self, attr: ir.Attribute, v: ir.Value, span: ir.Span | None) -> None:
        sym = self.sym
        if isinstance(v, ir.Instance):
            if attr.ref:
                self._wrong_kind(attr, v, span, f"the name of a {attr.type}",
                                 hint=f"'{attr.name}' is a reference (ref {attr.type}): name the object instead of nesting it")
                return
            if sym.type_kind(v.cls) == "class" and not sym.conforms(v.cls, attr.type):
                self.ctx.error(
                    "KD105",
                    f"'{attr.name}' takes a {attr.type}, and a {v.cls} is not one",
                    self._class_span(v),
                    hint=_fitting(sym, attr.type),
                )
            return
        if isinstance(v, ir.Ref):
            target = self.instances.get(v.name)
            cls = target.cls if target is not None else self.objects.get(v.name)
            if target is None and v.name not in self.objects:
                self.ctx.error(
                    "KD101",
                    f"unknown object '{v.name}' in scenario '{self.sc.name}'",
                    span,
                    hint=did_you_mean(v.name, list(self.instances) + list(self.objects))
                    or "a name refers to a world instance or an object of the same scenario",
                )
                return
            if cls is not None and sym.type_kind(cls) == "class" and not sym.conforms(cls, attr.type):
                self.ctx.error(
                    "KD105",
                    f"'{attr.name}' takes a {attr.type}, but '{v.name}' is a {cls}",
                    span,
                    hint=_fitting(sym, attr.type),
                )
            return
        wants = f"the name of a {attr.type}" if attr.ref else f"a {attr.type} (a nested instance or the name of one)"
        self._wrong_kind(attr, v, span, wants)

    def _enum_value(self, attr: ir.Attribute, v: ir.Value, span: ir.Span | None) -> None:
        enum = self.sym.types[attr.type]
        if not isinstance(v, (ir.Ref, ir.String)):
            self._wrong_kind(attr, v, span, f"a value of {attr.type}", hint=f"one of: {', '.join(enum.values)}")
            return
        text = v.name if isinstance(v, ir.Ref) else v.value
        if text not in enum.values:
            self.ctx.error(
                "KD116",
                f"'{text}' is not a value of {attr.type}",
                span,
                hint=did_you_mean(text, enum.values) or f"the values are: {', '.join(enum.values)}",
            )

    def _simple_value(self, attr: ir.Attribute, v: ir.Value, span: ir.Span | None) -> None:
        base = self.sym.base_of(attr.type)
        if base is None:
            return
        if base in NUMERIC_TYPES:
            if not isinstance(v, ir.Number):
                self._wrong_kind(attr, v, span, f"a number ({attr.type})")
                return
            self._number_in_range(attr, base, v, span)
        elif base == "boolean":
            if not isinstance(v, ir.Bool):
                self._wrong_kind(attr, v, span, "true or false")
        elif base == "string":
            if not isinstance(v, ir.String):
                self._wrong_kind(attr, v, span, "a string", hint='strings are written in double quotes: "..."')
        elif base == "dateTime":
            if not isinstance(v, ir.String):
                self._wrong_kind(attr, v, span, 'a date and time in quotes, such as "2013-07-01T12:00:00"')
            elif not _is_datetime(v.value):
                self.ctx.error("KD116", f"'{v.value}' is not a date and time", span,
                               hint="write an ISO 8601 date and time, such as \"2013-07-01T12:00:00\"")
        elif base in ("NMTOKEN", "ID"):
            if isinstance(v, ir.Number) and base == "NMTOKEN":
                return
            if not isinstance(v, (ir.String, ir.Ref)):
                self._wrong_kind(attr, v, span, f"a token ({base})")
                return
            text = v.value if isinstance(v, ir.String) else v.name
            pattern = _NMTOKEN if base == "NMTOKEN" else _NCNAME
            if not pattern.fullmatch(text):
                self.ctx.error(
                    "KD116",
                    f"'{text}' is not a valid {base}",
                    span,
                    hint="a token has letters, digits, '.', '-', '_' and ':' only, no spaces"
                    + (" and starts with a letter or '_'" if base == "ID" else ""),
                )

    def _number_in_range(self, attr: ir.Attribute, base: str, v: ir.Number, span: ir.Span | None) -> None:
        if base in INTEGER_TYPES and v.value != v.value.to_integral_value():
            self.ctx.error("KD116", f"'{attr.name}' takes a whole number ({attr.type}), not {v.value}", span)
            return
        t = self.sym.types.get(attr.type)
        bounds = IMPLICIT_BOUNDS.get(base, ()) + (t.bounds if t is not None else ())
        for b in bounds:
            if not _satisfies(v.value, b):
                self.ctx.error(
                    "KD116",
                    f"{v.value} is outside {attr.type}: the value must be {b.op} {b.value}",
                    span,
                    hint=f"{attr.type} is {base} {describe_bounds(bounds)}" if t is not None else None,
                )
                return


def _satisfies(value: Decimal, b: ir.Bound) -> bool:
    return {">": value > b.value, ">=": value >= b.value, "<": value < b.value, "<=": value <= b.value}[b.op]


def _is_datetime(text: str) -> bool:
    try:
        datetime.fromisoformat(text.replace("Z", "+00:00"))
    except ValueError:
        return False
    return "T" in text  # xs:dateTime has a date and a time


def _fitting(sym, cls: str) -> str | None:
    """'a PhysicalLocation is one of: PoseLocationIn, ...' — the concrete classes that fit."""
    fits = sym.index.concrete_below(cls)
    if fits == [cls] or not fits:
        return None
    shown = ", ".join(fits[:6]) + (", ..." if len(fits) > 6 else "")
    return f"a {cls} is one of: {shown}"
