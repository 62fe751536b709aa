"""SQL emitter, statements: split a generated script into statements, as each database reads it.

``kdsl db load`` runs the very scripts ``kdsl build`` writes, statement by statement, inside
its own transaction. The splitter knows what the emitter writes: ``--`` comments, string
literals (``''`` doubled; backslash escapes in MySQL), quoted identifiers (``"..."``,
`` `...` ``), and ``;`` ending a statement.
"""

from __future__ import annotations

from dataclasses import dataclass

from kdsl.emit.sql.dialects import Dialect

# Statements that frame a script for the database's own client; the loader owns the
# transaction and the connection settings instead.
FRAMING = ("BEGIN", "START TRANSACTION", "COMMIT", "PRAGMA foreign_keys = ON")


@dataclass(frozen=True)
class Statement:
    text: str  # without comments and the final ';'
    line: int  # where it starts in the script, from 1

    @property
    def framing(self) -> bool:
        return self.text in FRAMING


def split(script: str, dialect: Dialect) -> list[Statement]:
    out: list[Statement] = []
    buf: list[str] = []
    start_line = line = 1
    quote: str | None = None  # the open quote: ' or an identifier quote
    i, n = 0, len(script)
    while i < n:
        c = script[i]
        if quote is None and script.startswith("--", i):
            end = script.find("\n", i)
            i = n if end < 0 else end
            continue
        if quote is None and c == ";":
            _emit(out, buf, start_line)
            buf = []
            i += 1
            continue
        if not buf and c.isspace():
            line += c == "\n"
            i += 1
            continue
        if not buf:
            start_line = line
        buf.append(c)
        line += c == "\n"
        if quote is None:
            if c in ("'", '"', "`"):
                quote = c
        elif c == "\\" and quote == "'" and dialect.backslash_escapes and i + 1 < n:
            buf.append(script[i + 1])
            line += script[i + 1] == "\n"
            i += 1
        elif c == quote:
            if i + 1 < n and script[i + 1] == quote:  # a doubled quote stands for itself
                buf.append(quote)
                i += 1
            else:
                quote = None
        i += 1
    _emit(out, buf, start_line)
    return out


def _emit(out: list[Statement], buf: list[str], line: int) -> None:
    text = "".join(buf).strip()
    if text:
        out.append(Statement(text, line))
