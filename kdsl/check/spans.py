"""Check stage, helper: precise spans for the names inside a definition.

The IR keeps one span per node (a definition's name, a whole literal); a diagnostic about
a parameter type or the second argument of a literal should point at exactly that name.
The locator finds it by re-tokenizing the node's source lines (strings and comments are
single tokens, so a word inside them never matches) and falls back to the node's span.
Each line is tokenized once and indexed by token text, so a search goes straight to the
next occurrence of the name (a binary search in that name's columns): finding the names of
every term of a relation written on one long line, or the class after each of thousands of
objects listed on one line, costs no rescan of the line.
"""

from __future__ import annotations

import re
from bisect import bisect_left
from functools import lru_cache
from operator import itemgetter

from kdsl.diagnostics import SourceCache
from kdsl.ir import Span

_TOKEN = re.compile(
    r'"(?:[^"\\\n]|\\.)*"?'  # a string (possibly unterminated)
    r"|#.*"  # a comment
    r"|[A-Za-z_][A-Za-z0-9_]*(?:-[A-Za-z0-9_]+)*"  # a name
    r"|[0-9]+(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?"  # a number
    r"|\S"
)

Token = tuple[int, int, str]  # line, column (1-based), text
_COLUMN = itemgetter(0)


@lru_cache(maxsize=4096)
def _line_tokens(text: str) -> tuple[tuple[int, str], ...]:
    return tuple((m.start() + 1, m.group()) for m in _TOKEN.finditer(text))


@lru_cache(maxsize=4096)
def _line_index(text: str) -> dict[str, list[int]]:
    """The columns of each token of the line, by its text, in order."""
    index: dict[str, list[int]] = {}
    for col, tok in _line_tokens(text):
        index.setdefault(tok, []).append(col)
    return index


class Locator:
    """Finds names in the source text of the model's files."""

    def __init__(self, sources: SourceCache | None = None) -> None:
        self.sources = sources or SourceCache()
        self.looked_at = 0  # lines and tokens looked at by searches: what they cost, for the tests

    def _tokens(self, file: str, line: int) -> tuple[tuple[int, str], ...]:
        text = self.sources.line(file, line)
        return _line_tokens(text) if text is not None else ()

    def _find(self, file: str, start: tuple[int, int], stop: tuple[int, int], wanted: str) -> tuple[int, int] | None:
        """Where the first token ``wanted`` from ``start`` (inclusive) to ``stop`` (exclusive) is."""
        for line in range(start[0], stop[0] + 1):
            self.looked_at += 1
            text = self.sources.line(file, line)
            cols = _line_index(text).get(wanted) if text is not None else None
            if not cols:
                continue
            i = bisect_left(cols, start[1]) if line == start[0] else 0
            if i < len(cols):
                return (line, cols[i]) if (line, cols[i]) < stop else None
        return None

    def _stream(self, file: str, start: tuple[int, int], stop: tuple[int, int]):
        """Tokens from ``start`` (line, col; inclusive) to ``stop`` (exclusive)."""
        line = start[0]
        while line <= stop[0]:
            toks = self._tokens(file, line)
            i = bisect_left(toks, start[1], key=_COLUMN) if line == start[0] else 0
            for j in range(i, len(toks)):  # by index: a slice would copy the rest of the line
                col, text = toks[j]
                self.looked_at += 1
                if (line, col) >= stop:
                    return
                yield line, col, text
            line += 1

    @staticmethod
    def _region(span: Span, rest_of_line: bool) -> tuple[tuple[int, int], tuple[int, int]]:
        start = (span.line, span.column)
        if rest_of_line or span.end_line is None or span.end_column is None:
            stop = (span.line, 10**9)
        else:
            stop = (span.end_line, span.end_column)
        return start, stop

    @staticmethod
    def _span(file: str, line: int, col: int, text: str) -> Span:
        return Span(file=file, line=line, column=col, end_line=line, end_column=col + len(text))

    def name(self, span: Span | None, name: str, *, after: Span | None = None, line: bool = False) -> Span | None:
        """The first token ``name`` in ``span`` (or, with ``line``, on the rest of its line),
        starting after the end of ``after`` when given; else ``span`` itself."""
        if span is None:
            return None
        found = self.names(span, [name], after=after, line=line)
        return found[0]

    def names(self, span: Span | None, names: list[str], *, after: Span | None = None, line: bool = False) -> list[Span | None]:
        """Spans of ``names`` found one after the other (the second occurrence of a repeated
        argument is found for the second argument); a name not found gets ``span``."""
        if span is None:
            return [None] * len(names)
        start, stop = self._region(span, line)
        if after is not None and after.end_line is not None and after.end_column is not None:
            start = max(start, (after.end_line, after.end_column))
        out: list[Span | None] = []
        for wanted in names:
            at = self._find(span.file, start, stop, wanted)
            if at is None:  # not found: neither are the names after it
                out.extend([span] * (len(names) - len(out)))
                break
            out.append(self._span(span.file, at[0], at[1], wanted))
            start = (at[0], at[1] + 1)
        return out

    def after_keyword(self, span: Span | None, keyword: str) -> Span | None:
        """The token that follows ``keyword`` in ``span`` (a severity after 'severity')."""
        if span is None:
            return None
        start, stop = self._region(span, False)
        seen = False
        for ln, col, text in self._stream(span.file, start, stop):
            if seen:
                return self._span(span.file, ln, col, text)
            seen = text == keyword
        return span

    def in_block(self, span: Span | None, keyword: str, name: str) -> Span | None:
        """``name`` on a line of the block under ``span`` that starts with ``keyword``
        (a scenario named by a use case's ``scenario a, b`` line)."""
        if span is None:
            return None
        header = self.sources.line(span.file, span.line)
        if header is None:
            return span
        indent = len(header) - len(header.lstrip())
        line = span.line + 1
        while True:
            text = self.sources.line(span.file, line)
            if text is None:
                return span
            stripped = text.strip()
            if stripped and not stripped.startswith("#") and len(text) - len(text.lstrip()) <= indent:
                return span
            toks = self._tokens(span.file, line)
            if toks and toks[0][1] in (keyword, "-", f"{keyword}s"):
                for col, tok in toks[1:]:
                    if tok == name:
                        return self._span(span.file, line, col, tok)
            line += 1
