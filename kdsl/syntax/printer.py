"""Syntax stage, backwards: IR → text in the DSL's notation, which the grammar reads back to equal IR.

The leaf printers (``formula``, ``condition``, ``effect``, ``command``, ``value``, ...) write
the strings the YAML spelling uses; ``write_dsl`` writes a whole ``.kdsl`` file. Parentheses
follow the IR: the parser keeps a written ``( ... )`` of a formula as a nested ``Or``, so a
nested ``Or`` (or ``And``) is printed in parentheses and nothing else is; numeric expressions
get the parentheses their precedence needs.
"""

from __future__ import annotations

from decimal import Decimal
from typing import Callable, Iterable

from kdsl import ir

# ------------------------------------------------------------------ leaves

Numbers = Callable[[Decimal], str]  # how a number is written
Strings = Callable[[str], str]  # how a string is written (quoted)


def number(value: Decimal) -> str:
    """A Decimal as the grammar's NUMBER (with a leading '-'): its own digits, so 0.70 stays 0.70."""
    text = str(value)
    if "E" in text and -12 <= value.adjusted() <= 15:  # 1e3 reads back equal from 1000
        text = format(value, "f")
    return text


def string(text: str) -> str:
    out = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "\\t")
    return f'"{out}"'


def percent(value: Decimal) -> str:
    return f"{number(value)}%"


def path(p: ir.Path) -> str:
    return ".".join((p.base, *p.steps))


def formula(f: ir.Formula) -> str:
    if isinstance(f, ir.Atom):
        return f"{f.name}({', '.join(path(a) for a in f.args)})"
    if isinstance(f, ir.Not):
        return "not " + _wrap(f.arg, (ir.Or, ir.And))
    if isinstance(f, ir.And):
        return " and ".join(_wrap(a, (ir.Or, ir.And)) for a in f.args)
    if isinstance(f, ir.Or):
        return " or ".join(_wrap(a, (ir.Or,)) for a in f.args)
    raise TypeError(f"not a formula: {type(f).__name__}")


def _wrap(f: ir.Formula, grouped: tuple[type, ...]) -> str:
    return f"({formula(f)})" if isinstance(f, grouped) else formula(f)


_PRECEDENCE = {"+": 1, "-": 1, "*": 2, "/": 2}


def expr(e: ir.Expr) -> str:
    if isinstance(e, ir.Number):
        return number(e.value)
    if isinstance(e, ir.FTerm):
        return f"{e.function}({', '.join(e.args)})"
    if isinstance(e, ir.Neg):
        inner = expr(e.arg)
        return f"-({inner})" if isinstance(e.arg, ir.BinOp) or inner.startswith("-") else f"-{inner}"
    if isinstance(e, ir.BinOp):
        prec = _PRECEDENCE[e.op]
        left, right = expr(e.left), expr(e.right)
        if isinstance(e.left, ir.BinOp) and _PRECEDENCE[e.left.op] < prec:
            left = f"({left})"
        if isinstance(e.right, ir.BinOp) and _PRECEDENCE[e.right.op] <= prec:
            right = f"({right})"
        return f"{left} {e.op} {right}"
    raise TypeError(f"not an expression: {type(e).__name__}")


def literal(lit: ir.Literal) -> str:
    text = f"{lit.predicate}({', '.join(lit.args)})"
    return "not " + text if lit.negated else text


def condition(c: ir.Condition) -> str:
    if isinstance(c, ir.Literal):
        return literal(c)
    return f"{expr(c.left)} {c.op} {expr(c.right)}"


def effect(e: ir.Effect) -> str:
    if isinstance(e, ir.Literal):
        return literal(e)
    word = "to" if e.op == "assign" else "by"
    return f"{e.op} {expr(e.target)} {word} {expr(e.value)}"


def value(v: ir.Value, *, numbers: Numbers = number, strings: Strings = string) -> str:
    """A value in DSL notation: commands, settings and (inline) world values.

    ``numbers`` and ``strings`` spell the leaves: by default as the grammar reads them back
    (a number's own digits); the CRCL tables' source column normalises them instead.
    """
    if isinstance(v, ir.Number):
        return numbers(v.value)
    if isinstance(v, ir.String):
        return strings(v.value)
    if isinstance(v, ir.Bool):
        return "true" if v.value else "false"
    if isinstance(v, ir.Ref):
        return v.name
    if isinstance(v, ir.Call):
        return f"{v.name}({args(v.args, numbers=numbers, strings=strings)})"
    if isinstance(v, ir.ListValue):
        return "[" + ", ".join(value(i, numbers=numbers, strings=strings) for i in v.items) + "]"
    if isinstance(v, ir.Instance):
        head = f"{v.cls} {v.name}" if v.name else v.cls
        if not v.slots and v.name:
            return head
        slots = ", ".join(f"{s.attribute}: {value(s.value, numbers=numbers, strings=strings)}" for s in v.slots)
        return f"{head}({slots})"
    raise TypeError(f"not a value: {type(v).__name__}")


def args(items: Iterable[ir.Arg], *, numbers: Numbers = number, strings: Strings = string) -> str:
    def one(a: ir.Arg) -> str:
        text = value(a.value, numbers=numbers, strings=strings)
        return f"{a.name}: {text}" if a.name else text

    return ", ".join(one(a) for a in items)


def command(c: ir.RobotCommand, *, numbers: Numbers = number, strings: Strings = string) -> str:
    return f"{c.name}({args(c.args, numbers=numbers, strings=strings)})"


def detector(d: ir.Detector) -> str:
    return f"not {d.predicate}" if d.negated else d.predicate


def cardinality(a: ir.Attribute) -> str:
    if (a.min, a.max) == (1, 1):
        return ""
    return f"[{a.min}..{'*' if a.max is None else a.max}]"


def attribute_type(a: ir.Attribute) -> str:
    """``ref SolidObject [0..*]``: what follows ``name:`` in an attribute line."""
    text = ("ref " if a.ref else "") + a.type
    card = cardinality(a)
    return f"{text} {card}" if card else text


def restriction(t: ir.SimpleType) -> str:
    """``decimal > 0 <= 1``: what follows ``=`` in a type line."""
    return " ".join([t.base] + [f"{b.op} {number(b.value)}" for b in t.bounds])


def params(ps: Iterable[ir.Param]) -> str:
    return ", ".join(f"{p.name}: {p.type}" for p in ps)


def object_groups(objects: Iterable[ir.ObjectDecl]) -> list[tuple[list[ir.ObjectDecl], str]]:
    """Consecutive objects of one type, as one ``a, b: Type`` line."""
    groups: list[tuple[list[ir.ObjectDecl], str]] = []
    for o in objects:
        if groups and groups[-1][1] == o.type:
            groups[-1][0].append(o)
        else:
            groups.append(([o], o.type))
    return groups


# ------------------------------------------------------------------ whole files


def _doc(doc: str | None) -> str:
    return f" {string(doc)}" if doc is not None else ""


class _At:
    """Where an import was written (imports are not IR nodes), for its comments."""

    def __init__(self, span: ir.Span | None) -> None:
        self.span = span


class _Lines:
    def __init__(self, comments=None) -> None:
        self.lines: list[str] = []
        self.comments = comments

    def add(self, depth: int, text: str, node=None) -> None:
        pad = "    " * depth
        if node is not None and self.comments is not None:
            for c in self.comments.before(node):
                self.lines.append(pad + c)
            trailing = self.comments.trailing(node)
            if trailing:
                text = f"{text}  {trailing}"
        self.lines.append(pad + text)

    def blank(self) -> None:
        if self.lines and self.lines[-1] != "":
            self.lines.append("")


def write_dsl(items: Iterable, imports: Iterable[tuple[str, ir.Span | None]] = (), comments=None) -> str:
    """A whole ``.kdsl`` file: top-level items (and imports) in source-line order."""
    out = _Lines(comments)
    if comments is not None:
        out.lines.extend(comments.header())
        out.blank()
    entries = [(getattr(i, "span", None), 1, i) for i in items] + [(s, 0, ("import", p)) for p, s in imports]
    entries.sort(key=lambda e: (e[0].line if e[0] else 0, e[1]))
    previous = None
    settings_open = False
    for span, _, item in entries:
        kind = "import" if isinstance(item, tuple) else type(item).__name__
        if kind != previous or kind not in ("import", "Setting", "SimpleType"):
            out.blank()
        if kind != "Setting":
            settings_open = False
        if isinstance(item, tuple):
            out.add(0, f"import {string(item[1])}", _At(span))
        elif isinstance(item, ir.Setting):
            if not settings_open:
                out.add(0, "settings")
                settings_open = True
            out.add(1, f"{item.name}: {value(item.value)}", item)
        else:
            _ITEM_WRITERS[type(item)](out, item)
        previous = kind
    return "\n".join(out.lines).strip("\n") + "\n"


def _ontology(out: _Lines, o: ir.Ontology) -> None:
    out.add(0, f"ontology {o.name}{_doc(o.doc)}", o)
    if o.units:
        out.add(1, "units " + ", ".join(f"{u.quantity} {u.unit}" for u in o.units))
    if o.namespace is not None:
        out.add(1, f"namespace {string(o.namespace)}")
    if o.version is not None:
        out.add(1, f"version {string(o.version)}")


def _type(out: _Lines, t: ir.SimpleType) -> None:
    if t.is_enum:
        out.add(0, f"enum {t.name} {{ {', '.join(t.values)} }}{_doc(t.doc)}", t)
    else:
        out.add(0, f"type {t.name} = {restriction(t)}{_doc(t.doc)}", t)


def _class(out: _Lines, c: ir.Class) -> None:
    head = f"class {c.name}" + (f" is {c.parent}" if c.parent else "") + (" abstract" if c.abstract else "")
    out.add(0, head, c)
    if c.doc is not None:
        out.add(1, string(c.doc))
    for a in c.attributes:
        out.add(1, f"{a.name}: {attribute_type(a)}{_doc(a.doc)}", a)


def _predicate(out: _Lines, p: ir.Predicate) -> None:
    out.add(0, f"predicate {p.name}({params(p.params)})", p)
    if p.doc is not None:
        out.add(1, string(p.doc))
    if p.definition is not None:
        first, *rest = folded("    holds when ", formula(p.definition), "            ")
        out.add(1, first.lstrip(), p.definition)
        out.lines.extend(rest)


def folded(head: str, text: str, indent: str, width: int = 100) -> list[str]:
    """``head + text`` over several lines, broken before an 'and' / 'or' inside parentheses.

    Inside parentheses a line break is free in the DSL; the lowest depth that fits is used.
    """
    if len(head) + len(text) <= width:
        return [head + text]
    candidates: dict[int, int] = {}
    depth = 0
    for i, ch in enumerate(text):
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif ch == " " and depth >= 1 and text.startswith(("and ", "or "), i + 1):
            candidates[i] = depth
    lines, start, limit = [], 0, width - len(head)
    while len(text) - start > limit:
        fits = [i for i in candidates if start + limit // 3 < i <= start + limit]
        if not fits:
            break
        low = min(candidates[i] for i in fits)
        cut = max(i for i in fits if candidates[i] == low)
        lines.append(text[start:cut])
        start, limit = cut + 1, width - len(indent)
    lines.append(text[start:])
    return [head + lines[0]] + [indent + line for line in lines[1:]]


def _relation(out: _Lines, r: ir.Relation) -> None:
    first, *rest = folded(f"relation {r.name}({', '.join(r.params)}) = ", formula(r.formula), "        ")
    out.add(0, first, r)
    out.lines.extend(rest)
    if r.doc is not None:
        out.add(1, string(r.doc))


def _function(out: _Lines, f: ir.Function) -> None:
    out.add(0, f"function {f.name}({params(f.params)})", f)
    if f.doc is not None:
        out.add(1, string(f.doc))


def _action(out: _Lines, a: ir.Action) -> None:
    out.add(0, f"action {a.name}({params(a.params)})", a)
    if a.doc is not None:
        out.add(1, string(a.doc))
    for title, rows, show in (
        ("requires", a.preconditions, condition),
        ("effects", a.effects, effect),
        ("robot commands", a.commands, command),
    ):
        if rows:
            out.add(1, title)
            for row in rows:
                out.add(2, show(row), row)
    for m in a.failures:
        occurrence = f" occurrence {percent(m.occurrence)}" if m.occurrence is not None else ""
        out.add(1, f"failure {string(m.description)}{occurrence}", m)
        if m.doc is not None:
            out.add(2, string(m.doc))
        for cause in m.causes:
            out.add(2, f"cause {string(cause)}")
        for e in m.effects:
            out.add(2, f"effect {string(e.description)} severity {e.severity}")
        if m.detected_by:
            out.add(2, "detected by " + ", ".join(detector(d) for d in m.detected_by))
        if m.contingency is not None:
            out.add(2, f"contingency {m.contingency}")


def _scenario(out: _Lines, s: ir.Scenario) -> None:
    out.add(0, f"scenario {s.name}", s)
    if s.doc is not None:
        out.add(1, string(s.doc))
    if s.objects:
        out.add(1, "objects")
        for group, type_ in object_groups(s.objects):
            out.add(2, f"{', '.join(o.name for o in group)}: {type_}", group[0])
    for title, rows in (("init", s.init), ("goal", s.goal)):
        if rows:
            out.add(1, title)
            for row in rows:
                out.add(2, condition(row), row)
    if s.world:
        out.add(1, "world")
        for inst in s.world:
            out.add(2, f"{inst.name}: {inst.cls}", inst)
            _slots(out, inst.slots, 3)


def _slots(out: _Lines, slots: Iterable[ir.Slot], depth: int) -> None:
    for slot in slots:
        v = slot.value
        if isinstance(v, ir.ListValue) and len(v.items) > 1 and all(isinstance(i, ir.Instance) for i in v.items):
            # a list of instances reads best as one line (or block) per value; loading merges them back
            _slots(out, [ir.Slot(attribute=slot.attribute, value=i, span=slot.span) for i in v.items], depth)
        elif isinstance(v, ir.Instance) and v.slots and not _inline(v):
            out.add(depth, f"{slot.attribute}: {v.cls}" + (f" {v.name}" if v.name else ""), slot)
            _slots(out, v.slots, depth + 1)
        else:
            out.add(depth, f"{slot.attribute}: {value(v)}", slot)


def _inline(inst: ir.Instance) -> bool:
    """A small instance of plain values reads best on one line: ``Point p(X: 1, Y: 0, Z: 0)``."""
    plain = all(isinstance(s.value, (ir.Number, ir.Bool, ir.Ref, ir.String)) for s in inst.slots)
    return plain and len(inst.slots) <= 4 and len(value(inst)) <= 72


def _usecase(out: _Lines, u: ir.UseCase) -> None:
    out.add(0, f"usecase {u.name}" + (f" {string(u.title)}" if u.title is not None else ""), u)
    if u.doc is not None:  # a body line, so never taken for the title
        out.add(1, string(u.doc))
    for actor in u.actors:
        out.add(1, f"actor {string(actor)}")
    if u.scenarios:
        out.add(1, "scenario " + ", ".join(u.scenarios))
    for step in u.steps:
        out.add(1, f"step {string(step)}")


_ITEM_WRITERS = {
    ir.Ontology: _ontology,
    ir.SimpleType: _type,
    ir.Class: _class,
    ir.Predicate: _predicate,
    ir.Relation: _relation,
    ir.Function: _function,
    ir.Action: _action,
    ir.Scenario: _scenario,
    ir.UseCase: _usecase,
}


def model_items(model: ir.Model) -> list:
    """The top-level items of a whole model, in the order a single file would declare them."""
    items: list = [model.ontology] if model.ontology is not None else []
    sections = ("types", "classes", "relations", "predicates", "functions", "actions", "scenarios", "usecases")
    for section in sections + ("settings",):
        items.extend(getattr(model, section))
    return items


def model_to_dsl(model: ir.Model) -> str:
    """One ``.kdsl`` text holding the whole model (spans ignored)."""
    items = model_items(model)
    fake = [it.model_copy(update={"span": ir.Span(file="", line=i + 1, column=1)}) for i, it in enumerate(items)]
    return write_dsl(fake)
