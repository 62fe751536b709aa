"""Emitter stage, XML part: what a model must satisfy for its XSD and world documents to be valid.

Run by the ``xsd`` target's ``check`` before anything is written: the ``xml_root`` setting,
type names that would collide, and every world instance against the schema's rules (known
concrete class, known attributes, required ones present, cardinality, values of the right
kind inside the type's restriction, names unique ``xs:ID``s, references that resolve in the
same document), each at its source span.
"""

from __future__ import annotations

import re
from decimal import Decimal

from kdsl import ir
from kdsl.diagnostics import Diagnostics, did_you_mean
from kdsl.emit.xml_text import NCNAME, NMTOKEN, has_forbidden_chars, scalar_text
from kdsl.emit.xml_world import place_world, values_of
from kdsl.lower.xml_model import BUILTINS, NAME_ELEMENT, ROOT_SETTING, XmlModel, type_name

_INTEGER_MIN = {"positiveInteger": 1, "nonNegativeInteger": 0, "unsignedLong": 0, "unsignedInt": 0,
                "unsignedShort": 0, "unsignedByte": 0}  # fmt: skip
_INTEGER_MAX = {"negativeInteger": -1, "nonPositiveInteger": 0}
_INTEGERS = set(_INTEGER_MIN) | set(_INTEGER_MAX) | {"integer", "int", "long", "short", "byte"}
_DATETIME = re.compile(r"^-?\d{4,}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d+)?(Z|[+-]\d\d:\d\d)?$")
_DATE = re.compile(r"^-?\d{4,}-\d\d-\d\d(Z|[+-]\d\d:\d\d)?$")


def check_xml(model: ir.Model, diags: Diagnostics) -> None:
    xm = XmlModel(model)
    _check_setting(xm, diags)
    _check_type_names(xm, diags)
    for scenario in model.scenarios:
        if scenario.world:
            _check_world(xm, scenario, diags)


def _check_setting(xm: XmlModel, diags: Diagnostics) -> None:
    s = xm.root_setting
    if s is None:
        return
    if not isinstance(s.value, ir.Ref):
        diags.error("KD120", f"setting {ROOT_SETTING} names a class; it is not a name here", s.span,
                    hint=f"write '{ROOT_SETTING}: ClassName'")
    elif s.value.name not in xm.classes:
        diags.error("KD120", f"setting {ROOT_SETTING} names '{s.value.name}', which is not a class", s.value.span or s.span,
                    hint=did_you_mean(s.value.name, xm.classes))
    elif xm.classes[s.value.name].abstract:
        diags.error("KD120", f"setting {ROOT_SETTING} names the abstract class '{s.value.name}'", s.value.span or s.span,
                    hint="the root element of a world document is an instance; name a concrete class")


def _check_type_names(xm: XmlModel, diags: Diagnostics) -> None:
    """Two model names must not give one XSD type name (class ``A`` and enum ``A``, or ``AType``)."""
    owners: dict[str, ir.Node] = {}
    for node in list(xm.classes.values()) + list(xm.types.values()):
        tname = type_name(node.name)  # type: ignore[attr-defined]
        first = owners.setdefault(tname, node)
        if first is not node:
            diags.error("KD304", f"'{node.name}' and '{first.name}' both become the XML Schema type {tname}",  # type: ignore[attr-defined]
                        node.span, hint="rename one of them")
    known = list(xm.classes) + list(xm.types) + sorted(BUILTINS)
    for t in xm.types.values():
        if xm.builtin_of(t.name) is None:
            diags.error("KD101", f"type {t.name} rests on '{t.base}', which is no XML Schema built-in type", t.span,
                        hint=did_you_mean(t.base, known))
    for c in xm.classes.values():
        for a in c.attributes:
            if xm.kind(a) == "unknown" or (a.ref and a.type not in xm.classes):
                diags.error("KD101", f"{c.name}.{a.name} has the unknown type '{a.type}'", a.span, hint=did_you_mean(a.type, known))
            if a.name == NAME_ELEMENT:
                diags.error("KD304", f"attribute {c.name}.{NAME_ELEMENT} collides with the Name element every XML object has",
                            a.span, hint="the name of an instance is written before its class; rename the attribute")


def _check_world(xm: XmlModel, scenario: ir.Scenario, diags: Diagnostics) -> None:
    placement = place_world(xm, scenario.world)
    explicit = xm.root_setting is not None or len(xm.roots) == 1
    if placement.root is None:
        roots = " or ".join(xm.roots) or "a root class"
        if not placement.roots_found:
            problem = f"the world of scenario {scenario.name} has no {roots} instance to be the root of its XML document"
        else:
            names = ", ".join(i.name for i in placement.roots_found)
            problem = f"the world of scenario {scenario.name} has {len(placement.roots_found)} root instances ({names}); an XML document has one"
        if explicit:
            diags.error("KD201", problem, scenario.span, hint=f"the XML world document is one {roots} element holding everything else")
        else:
            diags.warning("KD201", problem + "; no XML world document is written", scenario.span,
                          hint=f"name the root class with the setting '{ROOT_SETTING}: ClassName'")
        return
    root_class = xm.root_for(placement.root.cls)
    for inst in placement.unplaced:
        diags.error("KD201", f"{inst.name} ({inst.cls}) cannot go into the XML world document: no attribute of {root_class} holds a {inst.cls}",
                    inst.span, hint=f"nest it in an instance whose class has an attribute for it")
    names: dict[str, ir.Instance] = {}
    refs: list[tuple[ir.Ref, ir.Attribute]] = []
    _check_instance(xm, placement.root, root_class or placement.root.cls, names, refs, diags)
    for ref, attr in refs:
        target = names.get(ref.name)
        if target is None:
            diags.error("KD201", f"{ref.name} is not an instance of the world of {scenario.name}; the XML reference {attr.name} would dangle",
                        ref.span, hint=did_you_mean(ref.name, names))
        elif attr.type in xm.classes and not xm.is_subclass(target.cls, attr.type):
            diags.error("KD114", f"{attr.name} refers to a {attr.type}, but {ref.name} is a {target.cls}", ref.span)


def _check_instance(xm: XmlModel, inst: ir.Instance, declared: str, names: dict[str, ir.Instance],
                    refs: list, diags: Diagnostics) -> None:
    if inst.name in names:
        diags.error("KD304", f"two instances are named {inst.name}; names are the XML documents' IDs and must be unique",
                    inst.span, hint=f"the first is at {names[inst.name].span}" if names[inst.name].span else None)
    else:
        names[inst.name] = inst
    if not NCNAME.match(inst.name):
        diags.error("KD201", f"'{inst.name}' cannot be an XML ID: it is not an XML name", inst.span)
    if inst.cls not in xm.classes:
        diags.error("KD101", f"unknown class '{inst.cls}'", inst.span, hint=did_you_mean(inst.cls, xm.classes))
        return
    cls = xm.classes[inst.cls]
    if cls.abstract:
        diags.error("KD112", f"{inst.name} is an instance of the abstract class {inst.cls}", inst.span)
    if not xm.is_subclass(inst.cls, declared):
        diags.error("KD114", f"{inst.name} is a {inst.cls}, but a {declared} is expected here", inst.span)
    fields = {f.name: f for f in xm.fields(inst.cls)}
    for slot in inst.slots:
        if slot.attribute not in fields:
            diags.error("KD113", f"{inst.cls} has no attribute {slot.attribute}", slot.span,
                        hint=did_you_mean(slot.attribute, fields))
    for f in fields.values():
        a = f.attribute
        values = values_of(inst, a.name)
        if len(values) < a.min:
            diags.error("KD115", f"{inst.name} ({inst.cls}) has no value for the required attribute {a.name}", inst.span)
        if a.max is not None and len(values) > a.max:
            diags.error("KD114", f"{inst.name}.{a.name} holds at most {a.max} value{'s' if a.max != 1 else ''}, not {len(values)}",
                        values[a.max].span or inst.span)
        for v in values:
            _check_value(xm, inst, a, v, names, refs, diags)


def _check_value(xm: XmlModel, inst: ir.Instance, a: ir.Attribute, v: ir.Value, names: dict, refs: list,
                 diags: Diagnostics) -> None:
    kind = xm.kind(a)
    span = v.span or inst.span
    where = f"{inst.name}.{a.name}"
    if kind == "class":
        if isinstance(v, ir.Instance):
            _check_instance(xm, v, a.type, names, refs, diags)
        else:
            diags.error("KD114", f"{where} holds a {a.type}, written as 'Class name' with its values; not {_shown(v)}", span)
        return
    if isinstance(v, (ir.Instance, ir.ListValue, ir.Call)):
        diags.error("KD114", f"{where} holds a single {a.type} value, not {_shown(v)}", span)
        return
    text = scalar_text(v)
    assert text is not None
    if kind == "ref":
        if isinstance(v, ir.Ref):
            refs.append((v, a))
        else:
            diags.error("KD114", f"{where} refers to a {a.type} by its name, not {_shown(v)}", span)
    elif kind == "enum":
        values = _enum_values(xm, a.type)
        if not isinstance(v, (ir.Ref, ir.String)) or text not in values:
            diags.error("KD116", f"{where} is one of {', '.join(values)}; not {_shown(v)}", span, hint=did_you_mean(text, values))
    elif kind == "number":
        if not isinstance(v, ir.Number):
            diags.error("KD114", f"{where} is a number ({a.type}), not {_shown(v)}", span)
        else:
            _check_number(xm, a.type, v.value, where, span, diags)
    elif kind == "bool":
        if not isinstance(v, ir.Bool):
            diags.error("KD114", f"{where} is true or false, not {_shown(v)}", span)
    elif kind == "text":
        _check_text(xm.builtin_of(a.type) or "string", text, where, span, diags)


def _enum_values(xm: XmlModel, name: str) -> tuple[str, ...]:
    return next((t.values for t in xm.type_chain(name) if t.is_enum), ())


def _check_number(xm: XmlModel, type_: str, value: Decimal, where: str, span, diags: Diagnostics) -> None:
    bounds = [b for t in xm.type_chain(type_) for b in t.bounds]
    name = xm.rests_on(type_)
    if name in _INTEGERS:
        if value != value.to_integral_value():
            diags.error("KD116", f"{where} is a whole number ({type_}), not {value}", span)
        if name in _INTEGER_MIN:
            bounds.append(ir.Bound(op=">=", value=Decimal(_INTEGER_MIN[name])))
        if name in _INTEGER_MAX:
            bounds.append(ir.Bound(op="<=", value=Decimal(_INTEGER_MAX[name])))
    for b in bounds:
        ok = {">": value > b.value, ">=": value >= b.value, "<": value < b.value, "<=": value <= b.value}[b.op]
        if not ok:
            diags.error("KD116", f"{where} = {value} is outside {type_} (must be {b.op} {b.value})", span)


def _check_text(builtin: str, text: str, where: str, span, diags: Diagnostics) -> None:
    if has_forbidden_chars(text):
        diags.error("KD201", f"{where} holds a control character XML cannot carry", span)
    elif builtin == "NMTOKEN" and not NMTOKEN.match(text):
        diags.error("KD116", f"{where} is an NMTOKEN (letters, digits, '.', '-', '_', ':'), not {text!r}", span)
    elif builtin in ("NCName", "ID", "IDREF") and not NCNAME.match(text):
        diags.error("KD116", f"{where} is an XML name, not {text!r}", span)
    elif builtin == "dateTime" and not _DATETIME.match(text):
        diags.error("KD116", f"{where} is a date and time such as 2013-07-24T12:00:00, not {text!r}", span)
    elif builtin == "date" and not _DATE.match(text):
        diags.error("KD116", f"{where} is a date such as 2013-07-24, not {text!r}", span)


def _shown(v: ir.Value) -> str:
    if isinstance(v, ir.Instance):
        return f"an instance of {v.cls}"
    if isinstance(v, ir.ListValue):
        return "a list"
    if isinstance(v, ir.Call):
        return f"{v.name}(...)"
    if isinstance(v, ir.String):
        return f'"{v.value}"'
    return scalar_text(v) or "this value"
