"""YAML writer, layout part: a small tree of mappings, lists and scalars → deterministic YAML text.

Written by hand rather than with ``yaml.dump`` so the output reads like a hand-written model:
short mappings and lists on one line (``{robot: Robot, part: Part}``), long texts folded at
spaces, comments carried over, and every scalar quoted exactly when YAML needs it. Scalars
say what they are (``kind``): names and numbers are always plain, texts are plain when YAML
reads them back as the same text, ``string`` values (IR String) are always double-quoted,
because in a world instance a quoted scalar is a text and a plain one a name or a number.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Union

import yaml

WIDTH = 100


@dataclass
class Scalar:
    text: str
    kind: str = "text"  # text | dsl | string | name | ref | plain


@dataclass
class Entry:
    key: str
    value: "YNode"
    node: object = None  # the IR node whose source comments go with this entry


@dataclass
class Mapping:
    entries: list[Entry] = field(default_factory=list)
    flow: bool = True  # may be written on one line
    spaced: bool = False  # a section: multi-line entries are set apart by blank lines

    def add(self, key: str, value: "YNode | None", node: object = None) -> None:
        if value is not None:
            self.entries.append(Entry(key, value, node))


@dataclass
class Seq:
    items: list["YNode"] = field(default_factory=list)
    flow: bool = True
    nodes: list[object] | None = None  # IR nodes of the items, for comments


YNode = Union[Scalar, Mapping, Seq]

_RESOLVER = yaml.resolver.Resolver()
_STR = "tag:yaml.org,2002:str"
_INDICATORS = set("-?:,[]{}#&*!|>'\"%@`")
_FLOW_CHARS = set(",[]{}")


def plain_ok(text: str, flow: bool) -> bool:
    """Whether ``text`` can be written as a plain YAML scalar and read back unchanged."""
    if not text or text != text.strip() or not text.isprintable():
        return False
    if text[0] in _INDICATORS and not (text[0] == "-" and len(text) > 1 and text[1] != " "):
        return False
    if ": " in text or " #" in text or text.endswith(":") or text.startswith(("---", "...")):
        return False
    return not (flow and (_FLOW_CHARS & set(text) or ":" in text or "#" in text))


def _reads_as_text(text: str) -> bool:
    """PyYAML (YAML 1.1) reads a plain ``text`` as a string, not as a number, bool or null."""
    return _RESOLVER.resolve(yaml.ScalarNode, text, (True, False)) == _STR


def single_quoted(text: str) -> str:
    return "'" + text.replace("'", "''") + "'"


def double_quoted(text: str) -> str:
    out = []
    for ch in text:
        code = ord(ch)
        if ch == "\\":
            out.append("\\\\")
        elif ch == '"':
            out.append('\\"')
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif code < 0x20 or 0x7F <= code <= 0x9F:
            out.append(f"\\x{code:02x}")
        elif ch in "\u2028\u2029\ufeff" or not ch.isprintable() and ch != " ":
            out.append(f"\\u{code:04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def scalar_text(s: Scalar, flow: bool) -> str:
    """One scalar on one line, quoted as its kind and context need."""
    if s.kind in ("ref", "plain"):
        return s.text
    if s.kind == "string":
        return double_quoted(s.text)
    if plain_ok(s.text, flow) and _reads_as_text(s.text):
        return s.text
    if s.text.isprintable() and "\t" not in s.text:
        return single_quoted(s.text)
    return double_quoted(s.text)


_BREAK = re.compile(r"(?<! ) (?! )")  # a single space: folding it back gives the same text


def wrapped(s: Scalar, first: int, indent: int) -> list[str] | None:
    """A long text folded over several lines at single spaces (YAML reads each break as a space).

    Plain and quoted scalars fold alike; formulas break before 'and' / 'or' of the lowest
    parenthesis depth that fits, so the lines follow the formula's structure.
    """
    if s.kind not in ("text", "dsl"):
        return None
    if s.kind == "dsl" and " and " not in s.text and " or " not in s.text:
        return None  # a condition, effect or command reads best on one line, however long
    shown = scalar_text(s, False)
    if first + len(shown) <= WIDTH or shown.startswith('"'):
        return None
    lines = _fold(shown, WIDTH - first, WIDTH - indent, s.kind == "dsl")
    if len(lines) == 1 or any(line.startswith("#") for line in lines[1:]):
        return None
    return [lines[0]] + [" " * indent + line for line in lines[1:]]


def _fold(text: str, first: int, rest: int, formula: bool) -> list[str]:
    breaks = [m.start() for m in _BREAK.finditer(text)]
    preferred: dict[int, int] = {}
    if formula:
        depth = 0
        at = set(breaks)
        for i, ch in enumerate(text):
            if ch == "(":
                depth += 1
            elif ch == ")":
                depth -= 1
            elif i in at and text.startswith(("and ", "or "), i + 1):
                preferred[i] = depth
    lines, start, limit = [], 0, first
    while len(text) - start > limit:
        fits = [i for i in breaks if start < i <= start + limit]
        if not fits:
            later = [i for i in breaks if i > start]
            if not later:
                break
            fits = later[:1]
        ranked = [i for i in fits if i in preferred]
        if ranked and max(ranked) - start > limit // 3:
            low = min(preferred[i] for i in ranked if i - start > limit // 3)
            cut = max(i for i in ranked if preferred[i] == low and i - start > limit // 3)
        else:
            cut = max(fits)
        lines.append(text[start:cut])
        start, limit = cut + 1, rest
    lines.append(text[start:])
    return lines


def _has_comments(n: YNode, comments) -> bool:
    if comments is None:
        return False
    if isinstance(n, Mapping):
        return any(_peek(comments, e.node) or _has_comments(e.value, comments) for e in n.entries)
    if isinstance(n, Seq):
        return any(_peek(comments, x) for x in n.nodes or ()) or any(_has_comments(i, comments) for i in n.items)
    return False


def _peek(comments, node) -> bool:
    return node is not None and comments.has(node)


def flow_text(n: YNode) -> str:
    if isinstance(n, Scalar):
        return scalar_text(n, True)
    if isinstance(n, Mapping):
        return "{" + ", ".join(f"{_key(e.key)}: {flow_text(e.value)}" for e in n.entries) + "}"
    return "[" + ", ".join(flow_text(i) for i in n.items) + "]"


def _flowable(n: YNode) -> bool:
    if isinstance(n, Scalar):
        return True
    if not n.flow:
        return False
    inner = [e.value for e in n.entries] if isinstance(n, Mapping) else n.items
    return all(_flowable(i) for i in inner)


def _key(key: str) -> str:
    return key if plain_ok(key, False) and _reads_as_text(key) else single_quoted(key)


class Writer:
    """Lays a tree out as YAML lines; ``comments`` (kdsl.frontend.comments) are carried over."""

    def __init__(self, comments=None) -> None:
        self.lines: list[str] = []
        self.comments = comments

    def _before(self, node, pad: str) -> None:
        if self.comments is not None and node is not None:
            for c in self.comments.before(node):
                self.lines.append(pad + c)

    def _trailing(self, node) -> str:
        if self.comments is None or node is None:
            return ""
        c = self.comments.trailing(node)
        return f"  {c}" if c else ""

    def document(self, top: Mapping, header: list[str] = ()) -> str:
        self.lines.extend(header)
        if header:
            self.lines.append("")
        for i, e in enumerate(top.entries):
            if i:
                self.lines.append("")
            self.entry(e, 0)
        return "\n".join(self.lines) + "\n"

    def entry(self, e: Entry, indent: int, lead: str | None = None, trail: str = "") -> None:
        """``key: value`` at ``indent``; ``lead`` replaces the indentation (``- `` of a list item)."""
        pad = " " * indent
        prefix = (lead if lead is not None else pad) + _key(e.key) + ":"
        if lead is None:
            self._before(e.node, pad)
        v = e.value
        if isinstance(v, Scalar):
            trail = trail or self._trailing(e.node)
            folded = None if trail else wrapped(v, len(prefix) + 1, indent + 2)
            if folded:
                self.lines.append(f"{prefix} {folded[0]}")
                self.lines.extend(folded[1:])
            else:
                self.lines.append(f"{prefix} {scalar_text(v, False)}{trail}")
            return
        trail = trail or self._trailing(e.node)
        if self._one_line(v, len(prefix) + 1):  # a comment may run past the width: it stays on its line
            self.lines.append(f"{prefix} {flow_text(v)}{trail}")
            return
        self.lines.append(prefix + trail)
        if isinstance(v, Mapping):
            self.mapping(v, indent + 2)
        else:
            self.sequence(v, indent + 2)

    def _one_line(self, v: YNode, used: int) -> bool:
        empty = not (v.entries if isinstance(v, Mapping) else v.items)
        if empty:
            return True
        return _flowable(v) and not _has_comments(v, self.comments) and used + len(flow_text(v)) <= WIDTH

    def mapping(self, m: Mapping, indent: int) -> None:
        """Entries one per line; in a section, multi-line entries are set apart by blank lines."""
        previous_multi = False
        for i, e in enumerate(m.entries):
            saved, self.lines = self.lines, []
            self.entry(e, indent)
            block, self.lines = self.lines, saved
            multi = len(block) > 1
            if m.spaced and i and (multi or previous_multi):
                self.lines.append("")
            self.lines.extend(block)
            previous_multi = multi

    def sequence(self, s: Seq, indent: int) -> None:
        pad = " " * indent
        for i, item in enumerate(s.items):
            node = s.nodes[i] if s.nodes else None
            self._before(node, pad)
            if isinstance(item, Scalar):
                trail = self._trailing(node)
                folded = None if trail else wrapped(item, indent + 2, indent + 2)
                if folded:
                    self.lines.append(f"{pad}- {folded[0]}")
                    self.lines.extend(folded[1:])
                else:
                    self.lines.append(f"{pad}- {scalar_text(item, False)}{trail}")
            elif self._one_line(item, indent + 2):
                self.lines.append(f"{pad}- {flow_text(item)}{self._trailing(node)}")
            elif isinstance(item, Mapping):
                trail = self._trailing(node)
                for j, e in enumerate(item.entries):
                    self.entry(e, indent + 2, lead=f"{pad}- " if j == 0 else None, trail=trail if j == 0 else "")
            else:
                self.lines.append(f"{pad}-")
                self.sequence(item, indent + 2)
