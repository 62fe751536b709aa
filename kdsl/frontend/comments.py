"""Front-end helper for the exporters: the comments of a model file, by line.

Comments are not part of the IR, but a model exported to the other spelling should keep them:
``kdsl export`` asks, for each node it writes, for the comment lines just above the node's
source line and for the comment at the end of it. Each comment is handed out once.
"""

from __future__ import annotations

import bisect

import yaml


class Comments:
    """Full-line and end-of-line comments of one DSL or YAML file."""

    def __init__(self, full: dict[int, str], trailing: dict[int, str], code: set[int]) -> None:
        self._full = full  # line → comment text, for lines that hold only a comment
        self._trailing = trailing  # line → comment after code on that line
        self._code = code  # lines that hold code
        self._used: set[int] = set()

    @classmethod
    def of(cls, text: str, yaml_file: bool) -> "Comments":
        return _yaml_comments(text) if yaml_file else _dsl_comments(text)

    def header(self) -> list[str]:
        """The comment lines that open the file, before anything else."""
        out = []
        line = 1
        while line in self._full and line not in self._used:
            out.append(self._full[line])
            self._used.add(line)
            line += 1
        return out

    def before(self, node) -> list[str]:
        """Unused comment lines between the previous line of code and the node's line."""
        line = _line_of(node)
        if line is None:
            return []
        found = []
        k = line - 1
        while k >= 1 and k not in self._code:
            if k in self._full and k not in self._used:
                found.append(k)
            k -= 1
        self._used.update(found)
        return [self._full[k] for k in sorted(found)]

    def has(self, node) -> bool:
        """Whether ``before`` or ``trailing`` would hand out a comment for ``node``."""
        line = _line_of(node)
        if line is None:
            return False
        if line in self._trailing and -line not in self._used:
            return True
        k = line - 1
        while k >= 1 and k not in self._code:
            if k in self._full and k not in self._used:
                return True
            k -= 1
        return False

    def trailing(self, node) -> str | None:
        line = _line_of(node)
        if line is None or line not in self._trailing or -line in self._used:
            return None
        self._used.add(-line)
        return self._trailing[line]


def _line_of(node) -> int | None:
    span = getattr(node, "span", None)
    return span.line if span is not None else None


def _dsl_comments(text: str) -> Comments:
    full: dict[int, str] = {}
    trailing: dict[int, str] = {}
    code: set[int] = set()
    for no, raw in enumerate(text.split("\n"), start=1):
        stripped = raw.strip()
        if not stripped:
            continue
        if stripped.startswith("#"):
            full[no] = stripped
            continue
        code.add(no)
        at = _dsl_comment_start(raw)
        if at is not None:
            trailing[no] = raw[at:].strip()
    return Comments(full, trailing, code)


def _dsl_comment_start(line: str) -> int | None:
    """The column of a '#' outside the line's double-quoted strings, if any."""
    in_string = escaped = False
    for i, ch in enumerate(line):
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch == "#":
            return i
    return None


def _yaml_comments(text: str) -> Comments:
    """YAML comments, found after the last token of each line (so '#' in a text is no comment)."""
    lines = text.split("\n")
    starts = [0] + [i + 1 for i, ch in enumerate(text) if ch == "\n"]

    def position(index: int) -> tuple[int, int]:  # lines end at '\n' only, as in the spans
        row = bisect.bisect_right(starts, index) - 1
        return row + 1, index - starts[row]

    last_end: dict[int, int] = {}
    covered: set[int] = set()
    try:
        loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
        for tok in yaml.scan(text, Loader=loader):
            if isinstance(tok, (yaml.StreamStartToken, yaml.StreamEndToken)):
                continue
            (first, _), (last, end_col) = position(tok.start_mark.index), position(tok.end_mark.index)
            covered.update(range(first, last + 1))
            last_end[last] = max(last_end.get(last, 0), end_col)
    except yaml.YAMLError:
        return Comments({}, {}, set())
    full: dict[int, str] = {}
    trailing: dict[int, str] = {}
    for no, raw in enumerate(lines, start=1):
        stripped = raw.strip()
        if no not in covered:
            if stripped.startswith("#"):
                full[no] = stripped
            continue
        rest = raw[last_end.get(no, 0) :]
        at = rest.find("#")
        if at >= 0:
            trailing[no] = rest[at:].strip()
    return Comments(full, trailing, covered)
