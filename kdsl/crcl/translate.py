"""CRCL stage: an action's robot commands (IR) → command templates, with located diagnostics.

The one place that decides whether a robot command is valid CRCL: the semantic rule
(kdsl/check/crcl.py) reports what this finds, the emitter (kdsl/emit/crcl.py) keeps what it
builds. Codes: KD401 unknown CRCL command; KD402 an argument of the wrong kind or range, an
unknown, repeated or missing argument; KD403 a pose of something that has no pose (not a
parameter of the action, or a parameter whose class has no PrimaryLocation). Every finding is
located at the offending name or value.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import Decimal

from kdsl import ir
from kdsl.crcl.schema import vocabulary
from kdsl.crcl.template import (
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
    format_value,
    placeholders,
    quote,
)
from kdsl.crcl.vocabulary import DERIVED, ArgSpec, Signature, signatures
from kdsl.diagnostics import Diagnostics, did_you_mean
from kdsl.emit.base import format_number
from kdsl.lower.classes import ClassIndex
from kdsl.syntax import printer
from kdsl.values import describe

# A class can have a pose if it or an ancestor has this attribute (SolidObject in the kitting
# model, after NIST's kitting schema, where every SolidObject has a PrimaryLocation).
POSE_ATTRIBUTE = "PrimaryLocation"
# slot(kit, part) reads the kit's design: its class (or an ancestor) has this attribute.
DESIGN_ATTRIBUTE = "DesignName"
POSE_FUNCTIONS = {"pose": "pose(p)", "above": "above(P, h)", "slot": "slot(kit, part)"}


@dataclass
class ActionContext:
    """What the checks of one action need: its parameters and the model's classes."""

    action: ir.Action
    classes: ClassIndex
    params: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for p in self.action.params:  # a parameter given twice (KD102) is its first, as in the rules
            self.params.setdefault(p.name, p.type)

    def has_attribute(self, class_name: str, attribute: str) -> bool | None:
        """Whether the class or an ancestor has the attribute; None if it is not a class of the model."""
        if not self.classes.is_class(class_name):
            return None
        return self.classes.declaration(class_name, attribute) is not None


# XML 1.0 Char (§2.2). A token value is a word: valid as xs:token and as NMTOKEN (XML §2.3),
# and written bare in the arguments text (kdsl/crcl/template.py reads it back as a token).
_XML_CHAR = re.compile("^[\t\n\r\u0020-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]*$")
TOKEN_WORD = re.compile(r"^[A-Za-z_][A-Za-z0-9_.:-]*$")
_XML_HINT = "control characters other than tab and line breaks cannot be written in CRCL XML"


def xml_text(text: str) -> bool:
    return bool(_XML_CHAR.match(text))


def fits_double(d: Decimal) -> bool:
    """Within xs:double's range (about 1e±308), so it can be written out in plain digits."""
    return d == 0 or -308 <= d.adjusted() <= 308


def name_span(cmd: ir.RobotCommand) -> ir.Span | None:
    s = cmd.span
    if s is None:
        return None
    return ir.Span(file=s.file, line=s.line, column=s.column, end_line=s.line, end_column=s.column + len(cmd.name))


class _Translator:
    def __init__(self, ctx: ActionContext, diags: Diagnostics) -> None:
        self.ctx = ctx
        self.diags = diags
        self.failed = False
        self.attempted: set[str] = set()  # arguments written but invalid: not also "missing"

    def error(self, code: str, message: str, span: ir.Span | None, hint: str | None = None) -> None:
        self.failed = True
        self.diags.error(code, message, span, hint)

    # ------------------------------------------------------------ commands

    def command(self, cmd: ir.RobotCommand, step: int) -> CommandTemplate | None:
        sigs = signatures()
        sig = sigs.get(cmd.name)
        if sig is None:
            self._unknown_command(cmd, sigs)
            return None
        if sig.unwritable:
            e = sig.unwritable[0]
            self.error(
                "KD402",
                f"CRCL command '{cmd.name}' needs {e.name} (a {e.type_name}), which a command table cannot express",
                name_span(cmd),
                hint="use another command, or ask for kdsl to support this element",
            )
            return None
        given = self._bind(cmd, sig)
        fields = self._fields(cmd, sig, given)
        if self.failed:
            return None
        return CommandTemplate(self.ctx.action.name, step, sig.name, tuple(fields), source=_source(cmd))

    def _unknown_command(self, cmd: ir.RobotCommand, sigs: dict[str, Signature]) -> None:
        known = vocabulary().command(cmd.name)
        if known is not None:
            self.error(
                "KD401",
                f"'{cmd.name}' is not a CRCL middle command: it opens or closes a whole program",
                name_span(cmd),
                hint="the interpreter writes InitCanon and EndCanon around the program",
            )
            return
        self.error(
            "KD401",
            f"unknown CRCL command '{cmd.name}'",
            name_span(cmd),
            hint=did_you_mean(cmd.name, sigs) or "the commands are the MiddleCommand types of CRCLCommands.xsd",
        )

    def _bind(self, cmd: ir.RobotCommand, sig: Signature) -> list[tuple[ArgSpec, Scalar, ir.Arg]]:
        """Match the written arguments to the signature and convert their values."""
        out: list[tuple[ArgSpec, Scalar, ir.Arg]] = []
        seen: dict[str, ir.Arg] = {}
        for i, arg in enumerate(cmd.args):
            span = arg.span or cmd.span
            if arg.name is None:
                spec = sig.positional() if i == 0 else None
                if spec is None:
                    self.attempted.update(a.name for a in sig.args)  # so no "missing" for it too
                    names = ", ".join(a.name for a in sig.args) or "none"
                    self.error(
                        "KD402",
                        f"name this argument of '{cmd.name}'",
                        span,
                        hint=f"write 'name: value'; the arguments of {cmd.name} are: {names}",
                    )
                    continue
            else:
                spec = sig.arg(arg.name)
                if spec is None:
                    names = [a.name for a in sig.args]
                    self.error(
                        "KD402",
                        f"'{cmd.name}' has no argument '{arg.name}'",
                        span,
                        hint=did_you_mean(arg.name, names)
                        or (f"the arguments of {cmd.name} are: {', '.join(names)}" if names else f"{cmd.name} takes no arguments"),
                    )
                    continue
            if spec.name in seen and not spec.repeat:
                self.error("KD402", f"argument '{spec.name}' of '{cmd.name}' is given twice", span)
                continue
            seen[spec.name] = arg
            self.attempted.add(spec.name)
            values = arg.value.items if spec.repeat and isinstance(arg.value, ir.ListValue) else (arg.value,)
            for v in values:
                converted = self.value(v, spec, cmd, v.span or span)
                if converted is not None:
                    out.append((spec, converted, arg))
        return out

    def _fields(self, cmd: ir.RobotCommand, sig: Signature, given: list[tuple[ArgSpec, Scalar, ir.Arg]]) -> list[Field]:
        fields: list[Field] = []
        counts: dict[str, int] = {}
        for element in sig.command.elements:
            mine = [(s, v, a) for s, v, a in given if s.element == element.name]
            specs = [s for s in sig.args if s.element == element.name]
            if element.name in DERIVED:
                how, source = DERIVED[element.name]
                if how == "count":
                    fields.append(Field(element.name, Decimal(counts.get(source, 0))))
                continue
            if not specs:
                continue
            if specs[0].variant:
                chosen = {s.name for s, _, _ in mine}
                if len(chosen) > 1:
                    second = next(a for s, _, a in mine if s.name != mine[0][0].name)
                    self.error(
                        "KD402",
                        f"give only one of {', '.join(s.name for s in specs)} to '{cmd.name}'",
                        second.span or cmd.span,
                    )
                    continue
                if not mine:
                    if element.required:
                        self._missing(cmd, [s.name for s in specs])
                    continue
                s, v, _ = mine[0]
                fields.append(Field(element.name, v, variant=s.variant, leaf=s.leaf))
                continue
            ordered = [x for x in mine if not x[0].last] + [x for x in mine if x[0].last]
            if any(s.last for s in specs) and not any(s.last for s, _, _ in mine):
                self._missing(cmd, [s.name for s in specs if s.last])
                continue
            if not ordered:
                default = specs[0].default
                if default is not None:
                    fields.append(Field(element.name, default))  # type: ignore[arg-type]
                elif element.required:
                    self._missing(cmd, [s.name for s in specs])
                continue
            if len(ordered) < element.min_occurs:
                self.error(
                    "KD402",
                    f"'{cmd.name}' needs at least {element.min_occurs} {element.name}s; it has {len(ordered)}",
                    name_span(cmd),
                    hint=" and ".join(
                        f"'{s.name}: P'" + (" (repeatable)" if s.repeat else "") for s in specs
                    ),
                )
                continue
            counts[element.name] = len(ordered)
            fields.extend(Field(element.name, v) for _, v, _ in ordered)
        return fields

    def _missing(self, cmd: ir.RobotCommand, names: list[str]) -> None:
        if self.attempted.intersection(names):
            return
        what = f"the argument {names[0]}" if len(names) == 1 else "one of the arguments " + ", ".join(names)
        self.error("KD402", f"'{cmd.name}' needs {what}", name_span(cmd))

    # ------------------------------------------------------------ values

    def value(self, v: ir.Value, spec: ArgSpec, cmd: ir.RobotCommand, span: ir.Span | None) -> Scalar | None:
        where = f"'{spec.name}' of '{cmd.name}'"
        kind = spec.kind
        if kind == "pose":
            return self.pose(v, where, span)
        if kind == "bool":
            if isinstance(v, ir.Bool):
                return v.value
        elif kind in ("number", "integer"):
            if isinstance(v, ir.Number):
                if not fits_double(v.value):
                    self.error("KD402", f"{where}: {v.value} is beyond the range of CRCL's numbers (xs:double)", span)
                    return None
                if kind == "integer" and v.value != v.value.to_integral_value():
                    self.error("KD402", f"{where} must be a whole number, not {format_value(v.value)}", span)
                    return None
                if not spec.bounds.contains(v.value):
                    self.error(
                        "KD402",
                        f"{where} must be {spec.bounds.text()}; {format_value(v.value)} is out of range",
                        span,
                        hint=_range_hint(spec, cmd),
                    )
                    return None
                return v.value
        elif kind == "string":
            if isinstance(v, ir.String):
                if not xml_text(v.value):
                    self.error("KD402", f"{where} holds a character XML cannot carry", span, hint=_XML_HINT)
                    return None
                bad = [p for p in placeholders(v.value) if p not in self.ctx.params]
                for p in bad:
                    self.error(
                        "KD402",
                        f"'{{{p}}}' in the text of '{cmd.name}' is not a parameter of action '{self.ctx.action.name}'",
                        span,
                        hint=did_you_mean(p, self.ctx.params) or _params_hint(self.ctx),
                    )
                return None if bad else Text(v.value)
        elif kind == "token":
            return self.token(v, spec, where, span)
        self.error("KD402", f"{where} expects {spec.describe()}, not {_kind_of(v)}", span, hint=_kind_hint(v, spec))
        return None

    def token(self, v: ir.Value, spec: ArgSpec, where: str, span: ir.Span | None) -> Scalar | None:
        if spec.values:
            word = v.name if isinstance(v, ir.Ref) else v.value if isinstance(v, ir.String) else None
            if word in spec.values:
                return Token(word)
            self.error(
                "KD402",
                f"{where} must be one of {', '.join(spec.values)}",
                span,
                hint=did_you_mean(word, spec.values) if isinstance(word, str) else None,
            )
            return None
        if isinstance(v, (ir.Ref, ir.String)):
            word = v.name if isinstance(v, ir.Ref) else v.value
            if not TOKEN_WORD.match(word) or word in ("true", "false"):
                self.error(
                    "KD402",
                    f"{where} must be a word: a letter or '_', then letters, digits, '.', '-', '_' or ':'",
                    span,
                )
                return None
            return Token(word)
        if isinstance(v, ir.Call) and v.name == "name" and len(v.args) == 1 and isinstance(v.args[0].value, ir.Ref):
            p = v.args[0].value
            if p.name not in self.ctx.params:
                self.error(
                    "KD402",
                    f"'{p.name}' is not a parameter of action '{self.ctx.action.name}'",
                    p.span or span,
                    hint=did_you_mean(p.name, self.ctx.params) or _params_hint(self.ctx),
                )
                return None
            return NameOf(p.name)
        self.error("KD402", f"{where} expects a name (a word, or name(p) for a parameter's object)", span)
        return None

    # ------------------------------------------------------------ pose expressions

    def pose(self, v: ir.Value, where: str, span: ir.Span | None) -> PoseTerm | None:
        if isinstance(v, ir.Ref):
            self.error(
                "KD402",
                f"{where} expects a pose expression, not the bare name '{v.name}'",
                span,
                hint=f"write pose({v.name}) for the pose of {v.name}",
            )
            return None
        if not isinstance(v, ir.Call):
            self.error("KD402", f"{where} expects a pose expression, not {_kind_of(v)}", span, hint=_POSE_HINT)
            return None
        args = v.args
        named = [a for a in args if a.name is not None]
        if v.name not in POSE_FUNCTIONS:
            self.error(
                "KD402",
                f"unknown pose function '{v.name}'",
                span,
                hint=did_you_mean(v.name, POSE_FUNCTIONS) or _POSE_HINT,
            )
            return None
        expected = 1 if v.name == "pose" else 2
        if len(args) != expected or named:
            self.error(
                "KD402",
                f"{POSE_FUNCTIONS[v.name]} takes {expected} positional argument{'s' if expected > 1 else ''}",
                span,
            )
            return None
        if v.name == "pose":
            p = self.posed_param(args[0].value, args[0].span or span, "pose()")
            return PoseOf(p) if p else None
        if v.name == "above":
            base = self.pose(args[0].value, "the first argument of above()", args[0].value.span or span)
            h = args[1].value
            if not isinstance(h, ir.Number) or h.value < 0 or not fits_double(h.value):
                self.error(
                    "KD402",
                    "the height of above(P, h) must be a number >= 0 (in the model's length unit)",
                    h.span or args[1].span or span,
                )
                return None
            return Above(base, h.value) if base else None
        kit = self.param(args[0].value, args[0].span or span, "slot()")
        part = self.posed_param(args[1].value, args[1].span or span, "slot()")
        if kit is None or part is None:
            return None
        kit_type = self.ctx.params[kit]
        if self.ctx.has_attribute(kit_type, DESIGN_ATTRIBUTE) is False:
            self.error(
                "KD403",
                f"slot({kit}, {part}): '{kit}' is a {kit_type}, which has no {DESIGN_ATTRIBUTE}, so it has no kit slots",
                args[0].span or span,
                hint=f"the first argument of slot() is a kit: a parameter whose class has a {DESIGN_ATTRIBUTE}",
            )
            return None
        return SlotOf(kit, part)

    def param(self, v: ir.Value, span: ir.Span | None, fn: str) -> str | None:
        if not isinstance(v, ir.Ref):
            self.error("KD402", f"{fn} takes a parameter name, not {_kind_of(v)}", span)
            return None
        if v.name not in self.ctx.params:
            self.error(
                "KD403",
                f"{fn[:-1]}{v.name}): '{v.name}' is not a parameter of action '{self.ctx.action.name}'",
                v.span or span,
                hint=did_you_mean(v.name, self.ctx.params) or _params_hint(self.ctx),
            )
            return None
        return v.name

    def posed_param(self, v: ir.Value, span: ir.Span | None, fn: str) -> str | None:
        name = self.param(v, span, fn)
        if name is None:
            return None
        type_name = self.ctx.params[name]
        if self.ctx.has_attribute(type_name, POSE_ATTRIBUTE) is False:
            self.error(
                "KD403",
                f"'{name}' is a {type_name}, which has no pose: neither it nor an ancestor has a {POSE_ATTRIBUTE}",
                v.span or span,
            )
            return None
        return name


_POSE_HINT = "a pose is pose(p), above(P, h) or slot(kit, part)"


def _kind_of(v: ir.Value) -> str:
    """``the number 0.5``: numbers in plain digits, as the command tables write them (the
    Decimal's own form when beyond xs:double, where plain digits would run to hundreds)."""
    return describe(v, number=lambda d: format_number(d) if fits_double(d) else str(d))


def _kind_hint(v: ir.Value, spec: ArgSpec) -> str | None:
    if spec.kind == "string" and isinstance(v, ir.Ref):
        return f'write "{v.name}" in quotes, or "{{{v.name}}}" for the name of a parameter\'s object'
    return None


def _range_hint(spec: ArgSpec, cmd: ir.RobotCommand) -> str | None:
    if cmd.name == "SetEndEffector":
        return "CRCL's Setting is a fraction: 1 is fully open (or on), 0 is closed (or off)"
    if spec.variant and spec.variant.endswith("RelativeType"):
        return "a fraction of the robot's maximum"
    return None


def _params_hint(ctx: ActionContext) -> str:
    names = ", ".join(ctx.params) or "none"
    return f"the parameters of {ctx.action.name} are: {names}"


def _source(cmd: ir.RobotCommand) -> str:
    """The command as kdsl text, canonically spaced, numbers and strings as the command
    tables write them (for documentation)."""
    return printer.command(cmd, numbers=format_number, strings=quote)


def translate_action(action: ir.Action, model: ir.Model, diags: Diagnostics) -> list[CommandTemplate]:
    """The command templates of ``action``, one per valid robot command; problems go to ``diags``."""
    # a class defined twice (KD102) resolves to its first definition, as in every other stage
    ctx = ActionContext(action, ClassIndex(model))
    out = []
    for step, cmd in enumerate(action.commands, start=1):
        t = _Translator(ctx, diags)
        template = t.command(cmd, step)
        if template is not None:
            out.append(template)
    return out


def translate_model(model: ir.Model, diags: Diagnostics) -> list[CommandTemplate]:
    """Every action's templates, in declaration order of actions and steps."""
    return [t for a in model.actions for t in translate_action(a, model, diags)]
