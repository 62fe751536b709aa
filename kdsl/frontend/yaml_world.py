"""YAML front end, world part: scenario objects, world instances, slot and setting values.

A world instance is a mapping with ``class`` (and, when nested, an optional ``name``); its
other keys are its attributes. A value is read from its text and its quoting: a quoted
scalar is a text, a plain one a number, ``true``/``false`` or a name (through the DSL's
``value`` rule, so numbers are exactly the DSL's decimals), a list a list, a mapping a nested
instance. A list of instances is how an attribute gets several of them.
"""

from __future__ import annotations

import re

from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from kdsl import ir
from kdsl.frontend.yaml_nodes import Field, YamlDoc, is_null, is_quoted
from kdsl.syntax.parser import MAX_DEPTH, name_pattern, parse_fragment
from kdsl.syntax.transformer import ToIR

INSTANCE_KEYS = ("class", "name", "slots")  # taken in a world instance; its other keys are attributes


_NUMBER = re.compile(r"-?[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?")  # the grammar's signed_number
_HINTS = {
    "objects": "write objects as 'name: Type' lines",
    "object name": "names are letters, digits and '_', joined by single '-'; separate several with ','",
    "name": "an attribute called 'name' goes under 'slots:'",
    "slots": "'slots' holds 'Attribute: value' lines",
    "twice": "give the attribute several values as a list: 'Attr: [a, b]' or one '- item' per line",
    "class": "a world instance names its class: 'class: PoseLocation'",
    "value": "a text is written in quotes (\"...\"); a nested instance is a mapping with 'class:'",
}


class WorldReader:
    """Reads the world side of a scenario, and setting values, with the file's transformer."""

    def __init__(self, doc: YamlDoc, transformer: ToIR) -> None:
        self.doc = doc
        self.ir = transformer

    def objects(self, node: Node, what: str) -> tuple[ir.ObjectDecl, ...]:
        """``robot_1: Robot`` and ``part_a_1, part_a_2: Part`` lines, in order."""
        out = []
        for f in self.doc.mapping(node, f"the objects of {what}", hint=_HINTS["objects"]) or ():
            type_ = self.doc.name_of(f.value, f"the type of {f.name}")
            if type_ is None or not isinstance(f.key.value, str):
                continue
            locate = self.doc.locate(f.key)
            offset = 0
            for part in f.key.value.split(","):
                lead = len(part) - len(part.lstrip())
                name = part.strip()
                start = offset + lead
                offset += len(part) + 1
                if not name_pattern().fullmatch(name):
                    self.doc.error(f.key, f"'{name}' is not a valid object name", _HINTS["object name"])
                    continue
                (line, col), (end_line, end_col) = locate(start), locate(start + len(name) - 1)
                span = ir.Span(file=self.doc.file, line=line, column=col, end_line=end_line, end_column=end_col + 1)
                out.append(ir.ObjectDecl(name=name, type=type_, span=span))
        return tuple(out)

    def instance(self, node: Node, name: str, key: Node, depth: int = 0) -> ir.Instance | None:
        """A top-level world instance: ``name: Class`` or ``name: {class: Class, Attr: value, ...}``."""
        span = self.doc.span(key)
        if isinstance(node, ScalarNode) and not is_null(node):
            cls = self.doc.name_of(node, f"the class of {name}")
            return ir.Instance(name=name, cls=cls, span=span) if cls is not None else None
        if not isinstance(node, MappingNode):
            self.doc.wrong_kind(node, "a class name or a mapping with 'class:'", f"world instance '{name}'")
            return None
        built = self.nested(node, depth, top=name, owner=key)
        return built.model_copy(update={"name": name, "span": span}) if built is not None else None

    def nested(
        self, node: MappingNode, depth: int, top: str | None = None, owner: Node | None = None
    ) -> ir.Instance | None:
        """The instance a mapping spells; ``top`` is the name of a top-level one, ``owner`` its key."""
        what = f"world instance '{top}'" if top else "a nested instance"
        if depth > MAX_DEPTH:
            self.doc.error(node, f"instances are nested deeper than {MAX_DEPTH} levels", code="KD009")
            return None
        entries = self.doc.mapping(node, what)
        if entries is None:
            return None
        cls_node = name_node = None
        slots: list[ir.Slot] = []
        given: set[str] = set()
        for f in entries:
            if f.name == "class":
                cls_node = f.value
            elif f.name == "name":
                if top:
                    message = f"the name of {what} is its key; 'name' is only for nested instances"
                    self.doc.error(f.key, message, _HINTS["name"])
                name_node = f.value
            elif f.name == "slots":
                for sf in self.doc.mapping(f.value, f"the slots of {what}", hint=_HINTS["slots"]) or ():
                    slots.extend(self.slot(sf, depth))
            elif f.name in given:
                self.doc.error(f.key, f"'{f.name}' appears twice in {what}", _HINTS["twice"])
            else:
                given.add(f.name)
                slots.extend(self.slot(f, depth))
        if cls_node is None:
            self.doc.error(owner or node, f"{what} needs 'class'", _HINTS["class"])
            return None
        cls = self.doc.name_of(cls_node, f"the class of {what}")
        name = self.doc.name_of(name_node, f"the name of {what}") if name_node is not None and not top else ""
        if cls is None or name is None:
            return None
        return ir.Instance(name=name, cls=cls, slots=tuple(slots), span=self.doc.span(cls_node))

    def slot(self, f: Field, depth: int) -> list[ir.Slot]:
        attr = self.doc.name_of(f.key, "an attribute")
        value = self.value(f.value, depth + 1, f"the value of {f.name}")
        if attr is None or value is None:
            return []
        return [ir.Slot(attribute=attr, value=value, span=self.doc.span(f.key))]

    def value(self, node: Node, depth: int, what: str) -> ir.Value | None:
        """A world or setting value: a quoted text, a number, true/false, a name, a list, an instance."""
        if isinstance(node, MappingNode):
            return self.nested(node, depth)
        if isinstance(node, SequenceNode):
            if depth > MAX_DEPTH:
                self.doc.error(node, f"lists are nested deeper than {MAX_DEPTH} levels", code="KD009")
                return None
            items = [self.value(i, depth + 1, what) for i in self.doc.sequence(node, what) or ()]
            return ir.ListValue(items=tuple(i for i in items if i is not None), span=self.doc.span(node))
        if is_quoted(node):
            return ir.String(value=node.value, span=self.doc.span(node))
        if is_null(node):
            self.doc.error(node, f"{what} is missing", "write a value after the ':'")
            return None
        if not isinstance(node, ScalarNode) or node.style:  # a block scalar (| or >) is a text
            return ir.String(value=node.value, span=self.doc.span(node)) if isinstance(node, ScalarNode) else None
        text = node.value
        if text in ("true", "false"):
            return ir.Bool(value=text == "true", span=self.doc.span(node))
        if _NUMBER.fullmatch(text):  # the common cases without the parser: what the grammar reads them as
            number = self.doc.decimal_of(node, what)
            return ir.Number(value=number, span=self.doc.span(node)) if number is not None else None
        if name_pattern().fullmatch(text):
            return ir.Ref(name=text, span=self.doc.span(node))
        tree, error = parse_fragment(text, "value", self.doc.file, locate=self.doc.locate(node))
        value = self.ir.transform(tree) if error is None else None
        if not isinstance(value, (ir.Number, ir.Bool, ir.Ref)):
            self.doc.error(node, f"{what} '{node.value}' is not a number, true/false or a name", _HINTS["value"])
            return None
        return value
