"""Syntax stage: lark parse tree → Model IR fragments, one method per grammar rule.

The transformer only translates: every node gets the span of its source, and nothing is
resolved or checked here (kdsl/check/ does that), except shapes the grammar cannot express
(a name given to an inline pose expression, a non-integer severity), which become KD010.

A rule's span runs from the start of its first token to the end of its last, taken from the
tokens and from the spans of what its child rules became (the grammar keeps the tokens a span
needs, see grammar/kdsl.lark). Parentheses belong to the formula or expression that holds
them, as with lark's ``propagate_positions``: the spans are the ones it gave, without the
cost of positions on every tree node (a fifth of the parse time).
"""

from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from typing import Any

from lark import Token, Transformer, Tree

from kdsl import ir
from kdsl.diagnostics import Diagnostics


@dataclass
class ImportStmt:
    path: str
    span: ir.Span


@dataclass
class _CallSyntax:
    """``Name [name](args)``: a pose expression in commands, an inline instance in a world."""

    head: str
    name: str | None
    args: tuple[ir.Arg, ...]
    span: ir.Span


@dataclass
class _TypedName:
    """``Class name`` as a slot value: the header of a nested instance written as a block."""

    cls: str
    name: str
    span: ir.Span


@dataclass
class _ListSyntax:
    """``[v, ...]``: items are converted once the context (command or world) is known."""

    items: tuple
    span: ir.Span


@dataclass
class _Section:
    kind: str
    items: tuple


@dataclass
class _Parens:
    """``(formula)`` or ``(expr)``: the inner node, and the span with the parentheses, which
    is where a formula or expression that begins or ends with this one begins or ends."""

    inner: Any
    span: ir.Span


def _inner(x: Any) -> Any:
    return x.inner if isinstance(x, _Parens) else x


MAX_EXPONENT = 308  # the range of an IEEE double


def unquote(s: str) -> str:
    body = s[1:-1]
    if "\\" not in body:
        return body
    out, i = [], 0
    escapes = {"n": "\n", "t": "\t", '"': '"', "\\": "\\"}
    while i < len(body):
        c = body[i]
        if c == "\\" and i + 1 < len(body):
            out.append(escapes.get(body[i + 1], body[i + 1]))
            i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def _is_tok(x: Any, kind: str | None = None) -> bool:
    return isinstance(x, Token) and (kind is None or x.type == kind)


class ToIR(Transformer):
    """Builds IR from one file's tree; problems of shape go to ``diags``."""

    def __init__(self, file: str, diags: Diagnostics) -> None:
        super().__init__(visit_tokens=False)  # no method is named after a terminal
        self.file = file
        self.diags = diags

    def _transform_tree(self, tree: Tree):
        """Transform the children, then the node: lark's walk without its generator per node."""
        children = [self._transform_tree(c) if isinstance(c, Tree) else c for c in tree.children]
        return self._call_userfunc(tree, children)

    def _call_userfunc(self, tree: Tree, new_children: list | None = None):
        """Call the rule's method with the transformed children, without lark's wrapper of
        every call (it turns exceptions into VisitError; kdsl lets its own through)."""
        children = new_children if new_children is not None else tree.children
        f = getattr(self, tree.data, None)
        if f is None:
            return self.__default__(tree.data, children, tree.meta)
        return f(children)

    # ------------------------------------------------------------ helpers
    def _span(self, first: Any, last: Any) -> ir.Span:
        """From the start of ``first`` to the end of ``last``: each a token or what a rule made."""
        a = first if isinstance(first, Token) else first.span
        b = last if isinstance(last, Token) else last.span
        return ir.Span(file=self.file, line=a.line, column=a.column, end_line=b.end_line, end_column=b.end_column)

    def _tspan(self, tok: Token) -> ir.Span:
        return ir.Span(
            file=self.file, line=tok.line, column=tok.column, end_line=tok.end_line, end_column=tok.end_column
        )

    def _decimal(self, text: str, tok: Token | None) -> Decimal:
        try:
            value = Decimal(text)
        except InvalidOperation:  # pragma: no cover - the grammar admits only valid numerals
            self.diags.error("KD010", f"invalid number {text!r}", self._tspan(tok) if tok else None)
            return Decimal(0)
        if value and abs(value.adjusted()) > MAX_EXPONENT:  # targets write numbers out in full
            self.diags.error(
                "KD010", f"number {text} is out of range", self._tspan(tok) if tok else None,
                hint=f"numbers are between 1e-{MAX_EXPONENT} and 1e{MAX_EXPONENT} in size, as doubles are",
            )
            return Decimal(0)
        return value

    def _int(self, tok: Token, what: str) -> int:
        value = self._decimal(str(tok), tok)
        if value.copy_abs() >= 10**9:  # int() of 1e999999999 would take minutes
            self.diags.error("KD010", f"{what} {tok} is too large", self._tspan(tok))
            return 0
        if value != value.to_integral_value():
            self.diags.error("KD010", f"{what} must be a whole number, not {tok}", self._tspan(tok))
        return int(value)

    @staticmethod
    def _docs(items: list) -> tuple[str | None, list]:
        """Split documentation strings from the other items of a block."""
        docs = [i for i in items if isinstance(i, _Doc)]
        rest = [i for i in items if not isinstance(i, _Doc)]
        doc = " ".join(d.text for d in docs) if docs else None
        return doc, rest

    # ------------------------------------------------------------ top level
    def start(self, items: list) -> list:
        return [i for i in items if i is not None]

    def import_stmt(self, c: list) -> ImportStmt:
        return ImportStmt(unquote(c[0]), self._tspan(c[0]))  # the quoted path: where a caret helps

    def doc(self, c: list) -> "_Doc":
        return _Doc(unquote(c[0]))

    def doc_line(self, c: list) -> "_Doc":
        return _Doc(unquote(c[0]))

    def name_list(self, c: list) -> list[Token]:
        return list(c)

    # ------------------------------------------------------------ ontology
    def ontology(self, c: list) -> ir.Ontology:
        name, *rest = c
        doc, lines = self._docs([x for x in rest if x is not None])
        units: list[ir.Unit] = []
        namespace = version = None
        for kind, value in lines:
            if kind == "units":
                units.extend(value)
            elif kind == "namespace":
                namespace = value
            elif kind == "version":
                version = value
        return ir.Ontology(
            name=str(name), doc=doc, units=tuple(units), namespace=namespace, version=version, span=self._tspan(name)
        )

    def units_line(self, c: list) -> tuple:
        return ("units", c)

    def unit(self, c: list) -> ir.Unit:
        return ir.Unit(quantity=str(c[0]), unit=str(c[1]), span=self._span(c[0], c[1]))

    def namespace_line(self, c: list) -> tuple:
        return ("namespace", unquote(c[0]))

    def version_line(self, c: list) -> tuple:
        return ("version", unquote(c[0]))

    # ------------------------------------------------------------ simple types
    def type_def(self, c: list) -> ir.SimpleType:
        name, base, *rest = c
        doc, bounds = self._docs(rest)
        return ir.SimpleType(name=str(name), base=str(base), bounds=tuple(bounds), doc=doc, span=self._tspan(name))

    def bound(self, c: list) -> ir.Bound:
        return ir.Bound(op=str(c[0]), value=c[1].value, span=self._span(c[0], c[1]))

    def enum_def(self, c: list) -> ir.SimpleType:
        name, values, *rest = c
        doc, _ = self._docs([r for r in rest if r is not None])
        return ir.SimpleType(
            name=str(name), base="NMTOKEN", values=tuple(str(v) for v in values), doc=doc, span=self._tspan(name)
        )

    # ------------------------------------------------------------ classes
    def class_def(self, c: list) -> ir.Class:
        name, parent, abstract, *rest = c
        doc, attrs = self._docs([r for r in rest if r is not None])
        return ir.Class(
            name=str(name),
            parent=str(parent) if parent is not None else None,
            abstract=abstract is not None,
            attributes=tuple(attrs),
            doc=doc,
            span=self._tspan(name),
        )

    def attribute(self, c: list) -> ir.Attribute:
        name, ref, type_, card, *rest = c
        doc, _ = self._docs([r for r in rest if r is not None])
        lo, hi = card if card is not None else (1, 1)
        return ir.Attribute(
            name=str(name), type=str(type_), ref=ref is not None, min=lo, max=hi, doc=doc, span=self._tspan(name)
        )

    def cardinality(self, c: list) -> tuple[int, int | None]:
        if len(c) == 1 and _is_tok(c[0], "OPTIONAL_MARK"):
            return (0, 1)
        return (self._int(c[0], "a cardinality"), c[1])

    def card_max(self, c: list) -> int | None:
        tok = c[0]
        return None if tok.type == "STAR" else self._int(tok, "a cardinality")

    # ------------------------------------------------------------ predicates, relations, functions
    def params(self, c: list) -> list[ir.Param]:
        return list(c)

    def param(self, c: list) -> ir.Param:
        return ir.Param(name=str(c[0]), type=str(c[1]), span=self._span(c[0], c[1]))

    def predicate_def(self, c: list) -> ir.Predicate:
        name, params, *rest = c
        doc, lines = self._docs([r for r in rest if r is not None])
        definition = lines[-1] if lines else None
        return ir.Predicate(
            name=str(name), params=tuple(params or ()), doc=doc, definition=definition, span=self._tspan(name)
        )

    def holds_line(self, c: list) -> ir.Formula:
        return c[0]

    def relation_def(self, c: list) -> ir.Relation:
        name, params, formula, *rest = c
        doc, _ = self._docs([r for r in rest if r is not None])
        return ir.Relation(
            name=str(name), params=tuple(str(p) for p in params), formula=formula, doc=doc, span=self._tspan(name)
        )

    def function_def(self, c: list) -> ir.Function:
        name, params, *rest = c
        doc, _ = self._docs([r for r in rest if r is not None])
        return ir.Function(name=str(name), params=tuple(params or ()), doc=doc, span=self._tspan(name))

    def or_(self, c: list) -> ir.Or:
        return ir.Or(args=tuple(_inner(x) for x in c), span=self._span(c[0], c[-1]))

    def and_(self, c: list) -> ir.And:
        return ir.And(args=tuple(_inner(x) for x in c), span=self._span(c[0], c[-1]))

    def not_(self, c: list) -> ir.Not:
        return ir.Not(arg=_inner(c[-1]), span=self._span(c[0], c[-1]))

    def formula_atom(self, c: list) -> _Parens:
        return _Parens(c[1], self._span(c[0], c[2]))  # ( formula )

    def atom(self, c: list) -> ir.Atom:
        name, *args, close = c
        return ir.Atom(name=str(name), args=tuple(a for a in args if a is not None), span=self._span(name, close))

    def path(self, c: list) -> ir.Path:
        return ir.Path(base=str(c[0]), steps=tuple(str(x) for x in c[1:]), span=self._span(c[0], c[-1]))

    # ------------------------------------------------------------ actions
    def action_def(self, c: list) -> ir.Action:
        name, params, *rest = c
        doc, parts = self._docs([r for r in rest if r is not None])
        fields: dict[str, list] = {"requires": [], "effects": [], "commands": [], "failures": []}
        for part in parts:
            if isinstance(part, ir.FailureMode):
                fields["failures"].append(part)
            else:
                fields[part.kind].extend(part.items)
        return ir.Action(
            name=str(name),
            params=tuple(params or ()),
            doc=doc,
            preconditions=tuple(fields["requires"]),
            effects=tuple(fields["effects"]),
            commands=tuple(fields["commands"]),
            failures=tuple(fields["failures"]),
            span=self._tspan(name),
        )

    def requires_block(self, c: list) -> _Section:
        return _Section("requires", tuple(c))

    def effects_block(self, c: list) -> _Section:
        return _Section("effects", tuple(c))

    def commands_block(self, c: list) -> _Section:
        return _Section("commands", tuple(c))

    def literal(self, c: list) -> ir.Literal:
        neg, name, args, close = c
        return ir.Literal(
            predicate=str(name),
            args=tuple(str(a) for a in (args or ())),
            negated=neg is not None,
            span=self._span(neg if neg is not None else name, close),
        )

    def comparison(self, c: list) -> ir.Comparison:
        return ir.Comparison(op=str(c[1]), left=_inner(c[0]), right=_inner(c[2]), span=self._span(c[0], c[2]))

    def numeric_effect(self, c: list) -> ir.NumericEffect:
        op, target, value = c
        return ir.NumericEffect(op=str(op), target=target, value=_inner(value), span=self._span(op, value))

    def binop(self, c: list) -> ir.BinOp:
        return ir.BinOp(op=str(c[1]), left=_inner(c[0]), right=_inner(c[2]), span=self._span(c[0], c[2]))

    def factor(self, c: list) -> _Parens:
        return _Parens(_inner(c[1]), self._span(c[0], c[2]))  # ( expr ), the outermost parentheses

    def neg(self, c: list) -> ir.Expr:
        arg = _inner(c[1])
        span = self._span(c[0], c[1])
        if isinstance(arg, ir.Number):
            return ir.Number(value=-arg.value, span=span)
        return ir.Neg(arg=arg, span=span)

    def number(self, c: list) -> ir.Number:
        return ir.Number(value=self._decimal(str(c[0]), c[0]), span=self._tspan(c[0]))

    def signed_number(self, c: list) -> ir.Number:
        minus, tok = c
        value = self._decimal(str(tok), tok)
        return ir.Number(value=-value if minus is not None else value, span=self._span(minus if minus is not None else tok, tok))

    def fterm(self, c: list) -> ir.FTerm:
        name, args, close = c
        return ir.FTerm(function=str(name), args=tuple(str(a) for a in (args or ())), span=self._span(name, close))

    def command_line(self, c: list) -> ir.RobotCommand:
        name, _open, args, _close, end = c  # every token kept: the span ends with the line
        return ir.RobotCommand(
            name=str(name), args=tuple(self._command_arg(a) for a in (args or ())), span=self._span(name, end)
        )

    def cmd_args(self, c: list) -> list:
        return list(c)

    def cmd_arg(self, c: list) -> tuple:
        name, value = c
        return (str(name) if name is not None else None, value, self._span(name if name is not None else value, value))

    def _command_arg(self, a: tuple) -> ir.Arg:
        name, value, span = a
        return ir.Arg(name=name, value=self._expr_value(value), span=span)

    def _expr_value(self, v: Any) -> ir.Value:
        """A value in a command: inline calls are pose expressions, not instances."""
        if isinstance(v, _CallSyntax):
            if v.name is not None:
                self.diags.error("KD010", f"'{v.head} {v.name}(...)' names an instance; a command takes an expression", v.span)
            return ir.Call(name=v.head, args=tuple(self._command_arg(a) for a in v.args), span=v.span)
        if isinstance(v, _TypedName):
            self.diags.error("KD010", f"'{v.cls} {v.name}' is not an expression", v.span)
            return ir.Ref(name=v.name, span=v.span)
        if isinstance(v, _ListSyntax):
            return ir.ListValue(items=tuple(self._expr_value(i) for i in v.items), span=v.span)
        return v

    # failure modes
    def failure_block(self, c: list) -> ir.FailureMode:
        keyword, desc, _occurrence, occurrence, _nl, _indent, *lines, end = c  # every token kept
        doc, lines = self._docs(lines)
        causes, effects, detectors, contingency = [], [], [], None
        for kind, value in lines:
            if kind == "cause":
                causes.append(value)
            elif kind == "effect":
                effects.append(value)
            elif kind == "detected":
                detectors.extend(value)
            elif kind == "contingency":
                contingency = value
            elif kind == "occurrence":
                occurrence = value
        return ir.FailureMode(
            description=unquote(desc),
            occurrence=occurrence,
            causes=tuple(causes),
            effects=tuple(effects),
            detected_by=tuple(detectors),
            contingency=contingency,
            doc=doc,
            span=self._span(keyword, end),
        )

    def cause_line(self, c: list) -> tuple:
        return ("cause", unquote(c[0]))

    def feffect_line(self, c: list) -> tuple:
        keyword, desc, _severity, severity, end = c  # every token kept: the span ends with the line
        return (
            "effect",
            ir.FailureEffect(description=unquote(desc), severity=self._int(severity, "a severity"), span=self._span(keyword, end)),
        )

    def detected_line(self, c: list) -> tuple:
        return ("detected", c)

    def detector(self, c: list) -> ir.Detector:
        neg, name = c
        return ir.Detector(predicate=str(name), negated=neg is not None, span=self._span(neg if neg is not None else name, name))

    def contingency_line(self, c: list) -> tuple:
        return ("contingency", str(c[0]))

    def occurrence_line(self, c: list) -> tuple:
        return ("occurrence", c[0])

    def percent(self, c: list) -> Decimal:
        return self._decimal(str(c[0]), c[0])

    # ------------------------------------------------------------ scenarios
    def scenario_def(self, c: list) -> ir.Scenario:
        name, *rest = c
        doc, parts = self._docs([r for r in rest if r is not None])
        fields: dict[str, list] = {"objects": [], "init": [], "goal": [], "world": []}
        for part in parts:
            fields[part.kind].extend(part.items)
        return ir.Scenario(
            name=str(name),
            doc=doc,
            objects=tuple(fields["objects"]),
            init=tuple(fields["init"]),
            goal=tuple(fields["goal"]),
            world=tuple(fields["world"]),
            span=self._tspan(name),
        )

    def objects_block(self, c: list) -> _Section:
        return _Section("objects", tuple(o for line in c for o in line))

    def object_line(self, c: list) -> list[ir.ObjectDecl]:
        names, type_ = c
        return [ir.ObjectDecl(name=str(n), type=str(type_), span=self._tspan(n)) for n in names]

    def init_block(self, c: list) -> _Section:
        return _Section("init", tuple(c))

    def goal_block(self, c: list) -> _Section:
        return _Section("goal", tuple(c))

    def world_block(self, c: list) -> _Section:
        return _Section("world", tuple(c))

    def instance_def(self, c: list) -> ir.Instance:
        name, cls, *slots = c
        return ir.Instance(
            name=str(name), cls=str(cls), slots=tuple(s for s in slots if s is not None), span=self._tspan(name)
        )

    def slot_line(self, c: list) -> ir.Slot:
        name, value, *block = c
        block = [b for b in block if b is not None]
        span = self._tspan(name)
        if block:
            value = self._block_instance(value, block, span)
        else:
            value = self._world_value(value)
        return ir.Slot(attribute=str(name), value=value, span=span)

    def _block_instance(self, head: Any, block: list[ir.Slot], span: ir.Span) -> ir.Value:
        if isinstance(head, _TypedName):
            return ir.Instance(name=head.name, cls=head.cls, slots=tuple(block), span=head.span)
        if isinstance(head, ir.Ref):
            return ir.Instance(name="", cls=head.name, slots=tuple(block), span=head.span)
        if isinstance(head, _CallSyntax):
            inline = self._world_value(head)
            assert isinstance(inline, ir.Instance)
            return inline.model_copy(update={"slots": inline.slots + tuple(block)})
        self.diags.error(
            "KD010", "an indented block after a value needs a class name: 'Attr: Class [name]'", span
        )
        return self._world_value(head)

    def _world_value(self, v: Any) -> ir.Value:
        """A value in a world instance or setting: inline calls are nested instances."""
        if isinstance(v, _CallSyntax):
            slots = []
            for name, value, span in v.args:
                if name is None:
                    self.diags.error(
                        "KD010", f"values of a nested {v.head} are written 'Attribute: value'", span
                    )
                    continue
                slots.append(ir.Slot(attribute=name, value=self._world_value(value), span=span))
            return ir.Instance(name=v.name or "", cls=v.head, slots=tuple(slots), span=v.span)
        if isinstance(v, _TypedName):
            return ir.Instance(name=v.name, cls=v.cls, span=v.span)
        if isinstance(v, _ListSyntax):
            return ir.ListValue(items=tuple(self._world_value(i) for i in v.items), span=v.span)
        return v

    # values
    def string(self, c: list) -> ir.String:
        return ir.String(value=unquote(c[0]), span=self._tspan(c[0]))

    def true(self, c: list) -> ir.Bool:
        return ir.Bool(value=True, span=self._tspan(c[0]))

    def false(self, c: list) -> ir.Bool:
        return ir.Bool(value=False, span=self._tspan(c[0]))

    def ref(self, c: list) -> ir.Ref:
        return ir.Ref(name=str(c[0]), span=self._tspan(c[0]))

    def typed_name(self, c: list) -> _TypedName:
        return _TypedName(str(c[0]), str(c[1]), self._span(c[0], c[1]))

    def call(self, c: list) -> _CallSyntax:
        head, name, args, close = c
        return _CallSyntax(str(head), str(name) if name is not None else None, tuple(args or ()), self._span(head, close))

    def list(self, c: list) -> "_ListSyntax":
        open_, *items, close = c
        return _ListSyntax(tuple(x for x in items if x is not None), self._span(open_, close))

    # ------------------------------------------------------------ use cases and settings
    def usecase_def(self, c: list) -> ir.UseCase:
        name, title, *rest = c
        doc, lines = self._docs([r for r in rest if r is not None])
        actors, scenarios, steps = [], [], []
        for kind, value in lines:
            {"actor": actors, "scenario": scenarios, "step": steps}[kind].extend(value)
        return ir.UseCase(
            name=str(name),
            title=title.text if title is not None else None,
            doc=doc,
            actors=tuple(actors),
            scenarios=tuple(scenarios),
            steps=tuple(steps),
            span=self._tspan(name),
        )

    def actor_line(self, c: list) -> tuple:
        return ("actor", [unquote(c[0])])

    def uses_line(self, c: list) -> tuple:
        return ("scenario", [str(n) for n in c[0]])

    def step_line(self, c: list) -> tuple:
        return ("step", [unquote(c[0])])

    def settings_def(self, c: list) -> _Section:
        return _Section("settings", tuple(c))

    def setting_line(self, c: list) -> ir.Setting:
        return ir.Setting(name=str(c[0]), value=self._world_value(c[1]), span=self._tspan(c[0]))


@dataclass(frozen=True)
class _Doc:
    text: str
