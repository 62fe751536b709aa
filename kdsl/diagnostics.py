"""Diagnostics: the one error type of every stage, with stable codes, spans and carets.

Rendered as ``path:line:col: error[KD101]: message``, then the source line and a caret under
the span, then ``= hint: ...``; or as JSON. Stages collect diagnostics in a ``Diagnostics``
list and keep going, so one run reports every problem it can find.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import Iterable, Iterator

from kdsl.ir import Span


class Severity(str, Enum):
    ERROR = "error"
    WARNING = "warning"


# Stable codes. A code is never reused for another meaning; docs/diagnostics.md lists them.
CODES: dict[str, str] = {
    # KD0xx: reading and syntax
    "KD001": "unexpected character",
    "KD002": "unexpected token",
    "KD003": "unexpected end of input",
    "KD004": "inconsistent indentation",
    "KD005": "file cannot be read",
    "KD006": "file is not UTF-8 text",
    "KD007": "import not found",
    "KD008": "import cycle",
    "KD009": "nesting too deep",
    "KD010": "invalid literal",
    "KD011": "YAML syntax error",
    "KD012": "YAML structure error",
    "KD013": "no model found",
    # KD1xx: semantic rules
    "KD101": "unknown name",
    "KD102": "duplicate definition",
    "KD103": "inheritance cycle",
    "KD104": "wrong number of arguments",
    "KD105": "argument type mismatch",
    "KD106": "function used as a predicate",
    "KD107": "predicate used as a function",
    "KD108": "unknown parameter",
    "KD109": "undeclared object",
    "KD110": "unused definition",
    "KD111": "invalid cardinality",
    "KD112": "abstract class instantiated",
    "KD113": "unknown attribute",
    "KD114": "value does not fit the attribute",
    "KD115": "missing required attribute",
    "KD116": "value outside the type's restriction",
    "KD117": "empty enumeration or restriction",
    "KD118": "name is reserved",
    "KD119": "invalid failure mode",
    "KD120": "invalid setting",
    "KD121": "name of the wrong kind",
    "KD122": "invalid initial fact",
    "KD123": "recursive definition",
    "KD124": "restriction does not fit its base type",
    # KD2xx: target limits (a construct the target cannot express)
    "KD201": "construct not expressible in the target",
    # KD3xx: cross-artifact consistency (kdsl check)
    "KD301": "artifacts disagree",
    "KD302": "generated output is out of date",
    "KD303": "generated file does not reload",
    "KD304": "name collision in a target",
    # KD4xx: robot commands (CRCL)
    "KD401": "unknown CRCL command",
    "KD402": "invalid command argument",
    "KD403": "pose of something that has no pose",
    # KD5xx: run time
    "KD501": "planning failed",
    "KD502": "database error",
    "KD503": "plan cannot be bound to the world",
    "KD504": "spatial definition disagrees with the plan",
    "KD505": "action failed and was not recovered",
    # KD6xx: importers (documents of other tools read into a model)
    "KD601": "XML document is not well-formed",
    "KD602": "unknown element",
    "KD603": "element of the wrong type",
    "KD604": "missing required element",
    "KD605": "dangling name reference",
    "KD606": "invalid value in the document",
    "KD607": "document does not fit the schema",
    "KD608": "duplicate name in the document",
}


@dataclass(frozen=True)
class Diagnostic:
    code: str
    message: str
    span: Span | None = None
    severity: Severity = Severity.ERROR
    hint: str | None = None
    notes: tuple[tuple[str, Span | None], ...] = ()

    def __post_init__(self) -> None:
        if self.code not in CODES:
            raise ValueError(f"unregistered diagnostic code {self.code}")

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR

    def sort_key(self) -> tuple:
        s = self.span
        return (s.file, s.line, s.column, self.code) if s else ("", 0, 0, self.code)

    def to_json(self) -> dict:
        s = self.span
        return {
            "code": self.code,
            "severity": self.severity.value,
            "message": self.message,
            "file": s.file if s else None,
            "line": s.line if s else None,
            "column": s.column if s else None,
            "end_line": s.end_line if s else None,
            "end_column": s.end_column if s else None,
            "hint": self.hint,
        }


@dataclass
class Diagnostics:
    """An ordered collection that stages append to."""

    items: list[Diagnostic] = field(default_factory=list)
    _seen: set = field(default_factory=set, repr=False, compare=False)

    def add(self, d: Diagnostic) -> None:
        if d in self._seen and d in self.items:  # a set, so that huge inputs stay linear
            return
        self._seen.add(d)
        self.items.append(d)

    def error(self, code: str, message: str, span: Span | None = None, hint: str | None = None) -> None:
        self.add(Diagnostic(code, message, span, Severity.ERROR, hint))

    def warning(self, code: str, message: str, span: Span | None = None, hint: str | None = None) -> None:
        self.add(Diagnostic(code, message, span, Severity.WARNING, hint))

    def extend(self, ds: Iterable[Diagnostic]) -> None:
        for d in ds:
            self.add(d)

    @property
    def has_errors(self) -> bool:
        return any(d.is_error for d in self.items)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.items if d.is_error]

    def __iter__(self) -> Iterator[Diagnostic]:
        return iter(self.items)

    def __len__(self) -> int:
        return len(self.items)

    def sorted(self) -> list[Diagnostic]:
        return sorted(self.items, key=Diagnostic.sort_key)


class SourceCache:
    """Source text by file name, for rendering the line under a caret."""

    def __init__(self) -> None:
        self._texts: dict[str, str] = {}
        self._lines: dict[str, list[str]] = {}

    def add(self, name: str, text: str) -> None:
        self._texts[name] = text
        self._lines.pop(name, None)

    def lines(self, name: str) -> list[str] | None:
        """The file's lines (split once, so rendering many diagnostics of a big file stays fast)."""
        lines = self._lines.get(name)
        if lines is not None:
            return lines
        text = self._texts.get(name)
        if text is None:
            try:
                text = Path(name).read_text(encoding="utf-8", errors="replace")
            except (OSError, ValueError):
                return None
            self._texts[name] = text
        if "\x00" in text:  # a binary file: no line of it is worth showing
            text = ""
        # lines end at '\n' only, as the parser counts them (splitlines would also split at
        # form feeds and U+2028 and shift every later line)
        lines = self._lines[name] = [ln[:-1] if ln.endswith("\r") else ln for ln in text.split("\n")] if text else []
        return lines

    def line(self, name: str, lineno: int) -> str | None:
        lines = self.lines(name)
        if lines is not None and 1 <= lineno <= len(lines):
            return lines[lineno - 1]
        return None


def render(d: Diagnostic, sources: SourceCache | None = None) -> str:
    """Render one diagnostic the way compilers do: location, message, source line, caret."""
    sources = sources or SourceCache()
    head = f"{d.severity.value}[{d.code}]: {d.message}"
    out: list[str] = []
    s = d.span
    if s is None:
        out.append(head)
    else:
        out.append(f"{s.file}:{s.line}:{s.column}: {head}")
        src = sources.line(s.file, s.line)
        if src is not None:
            src = src.replace("\t", " ")
            if len(src) > 200:  # long lines (generated input): show a window around the column
                start = max(0, s.column - 80)
                shown = src[start : start + 160]
                col = s.column - start
            else:
                shown, col = src, s.column
            shown = "".join(c if c.isprintable() else "\ufffd" for c in shown)  # no control codes to the terminal
            width = 1
            if s.end_line == s.line and s.end_column and s.end_column > s.column:
                width = s.end_column - s.column
            width = max(1, min(width, len(shown) - col + 1))
            gutter = str(s.line)
            out.append(f"{' ' * len(gutter)} |")
            out.append(f"{gutter} | {shown}")
            out.append(f"{' ' * len(gutter)} | {' ' * (col - 1)}{'^' * width}")
    if d.hint:
        out.append(f"  = hint: {d.hint}")
    return "\n".join(out)


def render_all(ds: Iterable[Diagnostic], sources: SourceCache | None = None) -> str:
    sources = sources or SourceCache()
    return "\n".join(render(d, sources) for d in ds)


def to_json(ds: Iterable[Diagnostic]) -> str:
    return json.dumps([d.to_json() for d in ds], indent=2, sort_keys=True)


def did_you_mean(name: str, candidates: Iterable[str]) -> str | None:
    """A 'did you mean' hint from the closest candidate names, or None."""
    import difflib

    close = difflib.get_close_matches(name, sorted(set(candidates)), n=1, cutoff=0.6)
    if not close:
        lowered = {c.lower(): c for c in candidates}
        if name.lower() in lowered:
            close = [lowered[name.lower()]]
    return f"did you mean '{close[0]}'?" if close else None
