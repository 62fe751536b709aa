"""YAML front end, node layer: compose a YAML file into nodes and read them with exact spans.

PyYAML's composer gives every node a start and an end mark (line, column, character index);
nothing here uses PyYAML's implicit typing (YAML 1.1 reads ``no`` as false and ``1e3`` as a
string): scalars are read from their text, and the caller decides what kind of value it
expects. Problems are KD011 (the file is not YAML) or KD012 (YAML, but not the shape kdsl
expects), each at the node it concerns, and reading goes on to report the others.
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from typing import Iterable

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from kdsl import ir
from kdsl.diagnostics import Diagnostics, did_you_mean
from kdsl.syntax.parser import Locate, name_pattern
from kdsl.syntax.transformer import MAX_EXPONENT

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when available: fast, same marks

_NULLS = {"", "~"}  # a missing value; 'null' is a name where a value or a name is expected
_EMPTIES = _NULLS | {"null", "Null", "NULL"}  # where a list or mapping is expected
_KIND_WORDS = {MappingNode: "a mapping", SequenceNode: "a list", ScalarNode: "a single value"}


def kind_word(node: Node) -> str:
    if isinstance(node, ScalarNode) and is_null(node):
        return "nothing"
    return _KIND_WORDS.get(type(node), "a node")


def is_null(node: Node) -> bool:
    return isinstance(node, ScalarNode) and not node.style and node.value in _NULLS


def is_empty(node: Node) -> bool:
    """Nothing, where a list or a mapping is expected: ``key:``, ``key: ~`` or ``key: null``."""
    return isinstance(node, ScalarNode) and not node.style and node.value in _EMPTIES


def is_quoted(node: Node) -> bool:
    return isinstance(node, ScalarNode) and node.style in ("'", '"')


@dataclass
class Field:
    """One ``key: value`` entry of a mapping."""

    key: ScalarNode
    value: Node

    @property
    def name(self) -> str:
        return self.key.value


class YamlDoc:
    """One YAML file: its nodes, spans into its text, and its diagnostics."""

    def __init__(self, file: str, text: str, diags: Diagnostics) -> None:
        self.file = file
        self.text = text
        self.diags = diags
        self._starts = [0] + [i + 1 for i, ch in enumerate(text) if ch == "\n"]

    # ------------------------------------------------------------ composing
    def compose(self) -> Node | None:
        """The root node, or None for an empty file or a YAML syntax error (KD011)."""
        try:
            root = yaml.compose(self.text, Loader=_Loader)
            return root if not self._aliases() else None
        except yaml.MarkedYAMLError as e:
            mark = e.problem_mark or e.context_mark
            problem = e.problem or e.context or "invalid YAML"
            span = self._mark_span(mark) if mark is not None else None
            char = self.text[mark.index] if mark is not None and mark.index < len(self.text) else ""
            hint = _yaml_hint(problem, e.context, char)
            self.diags.error("KD011", _yaml_message(problem, e.context), span, hint=hint)
        except yaml.reader.ReaderError as e:
            line, col = self._index_position(e.position)
            span = ir.Span(file=self.file, line=line, column=col, end_line=line, end_column=col + 1)
            ch = chr(e.character) if isinstance(e.character, int) else str(e.character)
            message = f"character {ch!r} (U+{ord(ch[:1] or ' '):04X}) is not allowed in YAML"
            self.diags.error("KD011", message, span, hint="remove it, or write it as an escape in a double-quoted string")
        except yaml.YAMLError as e:  # pragma: no cover - every YAML error PyYAML raises is one of the above
            self.diags.error("KD011", str(e).splitlines()[0], ir.Span(file=self.file, line=1, column=1))
        except RecursionError:
            self.diags.error("KD009", "the YAML is nested too deeply", ir.Span(file=self.file, line=1, column=1))
        return None

    def _aliases(self) -> bool:
        """Refuse anchors and aliases (``&a`` ... ``*a``): each use of an alias is a KD012."""
        if "*" not in self.text:
            return False
        found = False
        for event in yaml.parse(self.text, Loader=_Loader):
            if isinstance(event, yaml.AliasEvent):
                found = True
                span = self._marks_span(event.start_mark, event.end_mark)
                hint = "kdsl models do not use YAML anchors and aliases; write the value out"
                self.diags.error("KD012", f"alias '*{event.anchor}' repeats another node", span, hint=hint)
        return found

    def _mark_span(self, mark) -> ir.Span:
        """The position of a YAML error; past the end of the text, the end of its last line."""
        lines = self.text.split("\n")
        line, col = self.position(mark)
        while line > 1 and (line > len(lines) or not lines[line - 1].strip()):
            line -= 1
            col = len(lines[line - 1].rstrip()) + 1 if line <= len(lines) else 1
        return ir.Span(file=self.file, line=line, column=col, end_line=line, end_column=col + 1)

    def _index_position(self, index: int) -> tuple[int, int]:
        before = self.text[:index]
        line = before.count("\n") + 1
        return line, index - (before.rfind("\n") + 1) + 1

    # ------------------------------------------------------------ spans
    def position(self, mark) -> tuple[int, int]:
        """Line and column (from 1) of a mark, counting lines at '\n' only, as the diagnostics do.

        PyYAML also breaks lines at U+0085, U+2028 and U+2029; the mark's character index is
        exact, so the position is computed from it.
        """
        index = min(mark.index, len(self.text))
        row = bisect.bisect_right(self._starts, index) - 1
        return row + 1, index - self._starts[row] + 1

    def _marks_span(self, s, e) -> ir.Span:
        (line, col), (end_line, end_col) = self.position(s), self.position(e)
        return ir.Span(file=self.file, line=line, column=col, end_line=end_line, end_column=end_col)

    def span(self, node: Node) -> ir.Span:
        return self._marks_span(node.start_mark, node.end_mark)

    def entry_span(self, f: Field) -> ir.Span:
        """From the start of the key to the end of the value (a parameter, a unit)."""
        return self._marks_span(f.key.start_mark, f.value.end_mark)

    def locate(self, node: ScalarNode, prefix: int = 0) -> Locate:
        """Map an offset in ``prefix`` characters + the scalar's value to a (line, column) of the file.

        A plain or quoted scalar on one line is its value shifted; otherwise (folded lines,
        escapes, block scalars) each character of the value is matched, in order, to the
        source character it came from.
        """
        start = node.start_mark
        value = node.value
        raw = self.text[start.index : node.end_mark.index]
        line0, col0 = self.position(start)
        if "\n" not in raw and "\r" not in raw:
            shift = None
            if not node.style and raw == value:
                shift = 0
            elif node.style in ("'", '"') and raw[1:-1] == value:
                shift = 1
            if shift is not None:
                end = len(value)
                return lambda off: (line0, col0 + shift + min(max(off - prefix, 0), end))
        positions = self._align(value, raw, line0, col0)

        def general(off: int) -> tuple[int, int]:
            i = min(max(off - prefix, 0), len(positions) - 1)
            return positions[i]

        return general

    @staticmethod
    def _align(value: str, raw: str, line0: int, col0: int) -> list[tuple[int, int]]:
        where: list[tuple[int, int]] = []
        line, col = line0, col0
        for ch in raw:
            where.append((line, col))
            if ch == "\n":
                line, col = line + 1, 1
            else:
                col += 1
        where.append((line, col))
        out: list[tuple[int, int]] = []
        j = 0
        last = (line0, col0)
        for ch in value:
            if ch.isspace():
                out.append(where[min(j, len(where) - 1)])
                continue
            k = raw.find(ch, j)
            if k < 0:
                out.append(where[min(j, len(where) - 1)])
            else:
                out.append(where[k])
                last = where[k + 1] if where[k + 1][0] == where[k][0] else (where[k][0], where[k][1] + 1)
                j = k + 1
        out.append(last)  # just after the text (where 'ends too early' points)
        return out

    # ------------------------------------------------------------ errors
    def error(self, node: Node | None, message: str, hint: str | None = None, code: str = "KD012") -> None:
        self.diags.error(code, message, self.span(node) if node is not None else None, hint=hint)

    def wrong_kind(self, node: Node, expected: str, what: str, hint: str | None = None) -> None:
        self.error(node, f"{what} must be {expected}, not {kind_word(node)}", hint)

    # ------------------------------------------------------------ reading nodes
    def mapping(self, node: Node, what: str, hint: str | None = None) -> list[Field] | None:
        """The entries of a mapping (nothing counts as an empty one), or None after a KD012."""
        if is_empty(node):
            return []
        if not isinstance(node, MappingNode):
            self.wrong_kind(node, "a mapping (key: value lines)", what, hint)
            return None
        out = []
        for key, value in node.value:
            if not isinstance(key, ScalarNode):
                self.error(key, f"a key in {what} must be a single value, not {kind_word(key)}")
                continue
            out.append(Field(key, value))
        return out

    def sequence(self, node: Node, what: str, hint: str | None = None) -> list[Node] | None:
        """The items of a list (nothing counts as an empty one), or None after a KD012."""
        if is_empty(node):
            return []
        if not isinstance(node, SequenceNode):
            self.wrong_kind(node, "a list", what, hint or "write one '- item' per line, or [a, b]")
            return None
        return list(node.value)

    def items(self, node: Node, what: str) -> list[Node] | None:
        """A list, or a single value standing for a list of one."""
        if isinstance(node, ScalarNode) and not is_empty(node):
            return [node]
        return self.sequence(node, what)

    def fields(
        self,
        node: Node,
        what: str,
        allowed: Iterable[str],
        required: Iterable[str] = (),
        hint: str | None = None,
        owner: Node | None = None,
    ) -> dict[str, Field] | None:
        """A mapping with a fixed set of keys: unknown, repeated and missing keys are KD012.

        A missing key is reported at ``owner`` (the key naming the mapping) when given.
        """
        entries = self.mapping(node, what, hint)
        if entries is None:
            return None
        allowed = list(allowed)
        out: dict[str, Field] = {}
        for f in entries:
            if f.name not in allowed:
                hint = did_you_mean(f.name, allowed) or f"the keys are: {', '.join(allowed)}"
                self.error(f.key, f"unknown key '{f.name}' in {what}", hint)
            elif f.name in out:
                self.error(f.key, f"'{f.name}' appears twice in {what}", "keep one of them")
            else:
                out[f.name] = f
        for key in required:
            if key not in out:
                self.error(owner if owner is not None else node, f"{what} needs '{key}'", _REQUIRED_HINTS.get(key))
        return out

    def text_of(self, node: Node, what: str) -> str | None:
        """A scalar's text, exactly as written (no YAML typing)."""
        if not isinstance(node, ScalarNode) or is_null(node):
            self.wrong_kind(node, "a text", what)
            return None
        return node.value

    def name_of(self, node: Node, what: str) -> str | None:
        """A scalar that is a kdsl name (letters, digits, '_' and inner '-')."""
        if not isinstance(node, ScalarNode) or is_null(node):
            self.wrong_kind(node, "a name", what)
            return None
        if not name_pattern().fullmatch(node.value):
            hint = "names are letters, digits and '_', joined by single '-'"
            self.error(node, f"'{node.value}' is not a valid name for {what}", hint)
            return None
        return node.value

    def bool_of(self, node: Node, what: str) -> bool | None:
        if isinstance(node, ScalarNode) and not node.style and node.value in ("true", "false"):
            return node.value == "true"
        self.error(node, f"{what} must be true or false", "write true or false (not yes/no, on/off or True)")
        return None

    def int_of(self, node: Node, what: str) -> int | None:
        number = self.decimal_of(node, what)
        if number is None:
            return None
        if number.copy_abs() >= 10**9:  # as the DSL: int() of 1e999999999 would take minutes
            self.error(node, f"{what} {node.value} is too large", code="KD010")
            return None
        if number != number.to_integral_value():
            self.error(node, f"{what} must be a whole number, not {node.value}", code="KD010")
            return None
        return int(number)

    def percent_of(self, node: Node, what: str) -> Decimal | None:
        """``60%`` (or ``60``): a percentage."""
        return self.decimal_of(node, what, suffix="%")

    def decimal_of(self, node: Node, what: str, suffix: str = "") -> Decimal | None:
        """A number from its text, as the DSL reads it (``0.70`` stays ``Decimal('0.70')``)."""
        text = node.value.strip() if isinstance(node, ScalarNode) else None
        if text is not None and suffix and text.endswith(suffix):
            text = text[: -len(suffix)].rstrip()
        if text is None or is_quoted(node) or not _NUMBER.fullmatch(text):
            self.error(node, f"{what} must be a number", f"for example 60{suffix}" if suffix else None)
            return None
        try:
            value = Decimal(text)
        except InvalidOperation:  # pragma: no cover - the pattern admits only valid numerals
            self.error(node, f"{what} must be a number")
            return None
        if value and abs(value.adjusted()) > MAX_EXPONENT:  # as the DSL: targets write numbers out in full
            hint = f"numbers are between 1e-{MAX_EXPONENT} and 1e{MAX_EXPONENT} in size, as doubles are"
            self.error(node, f"number {text} is out of range", hint, code="KD010")
            return None
        return value


_NUMBER = re.compile(r"-?[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?")

_REQUIRED_HINTS = {
    "class": "a world instance names its class: 'class: PoseLocation'",
    "formula": "a relation is defined by a formula: 'formula: x-EC(a, b) or y-EC(a, b)'",
    "failure": "a failure mode starts with its description: '- failure: Part falls off'",
    "severity": "each failure effect has a severity from 1 to 10",
    "name": "the ontology header names the ontology: 'name: Kitting'",
    "type": "an attribute has a type: 'type: ref SolidObject [0..1]'",
}


def _yaml_message(problem: str, context: str | None) -> str:
    message = problem.strip()
    if context and context.strip() not in message:
        message = f"{message} ({context.strip()})"
    return message


def _yaml_hint(problem: str, context: str | None, char: str) -> str | None:
    p = problem.lower()
    c = (context or "").lower()
    if char == "\t" or "tab" in p:
        return "indent YAML with spaces, not tabs"
    if "mapping values are not allowed" in p:
        return "a text that contains ': ' must be quoted, for example 'MoveTo(to: pose(kit))'"
    if "could not find expected ':'" in p:
        return "every line of a mapping is 'key: value'"
    if "cannot start any token" in p:
        return "a text starting with '@', '`', '%' or '!' must be quoted"
    if "expected a single document" in c or "found another document" in p:
        return "a model file holds one YAML document; remove the second '---'"
    if "flow sequence" in c:
        return "a list opened with '[' needs its closing ']'"
    if "flow mapping" in c:
        return "a mapping opened with '{' needs its closing '}'"
    return None
