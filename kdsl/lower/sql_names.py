"""Lowering for SQL, names: the model names SQL cannot keep apart, found before any output.

SQLite and MySQL compare identifiers without case; PostgreSQL cuts them at 63 characters;
kdsl's own tables start with ``_kdsl``. Each finding is reported at the model's source span
(KD304 name collision in a target, KD201 a name too long).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from kdsl import ir
from kdsl.lower.relational import MAX_IDENTIFIER, META_PREFIX, Column, Relational, Table, column_name


@dataclass(frozen=True)
class NameClash:
    """Two names the databases cannot tell apart, or a name too long for them."""

    message: str
    span: ir.Span | None
    code: str = "KD304"
    hint: str | None = None


def check_names(rel: Relational, reserved: Sequence[str] = ()) -> list[NameClash]:
    """Names SQL cannot keep apart: SQLite and MySQL compare identifiers without case, and
    PostgreSQL cuts them at 63 characters. ``reserved`` are further table or view names."""
    found: list[NameClash] = []
    seen: dict[str, Table] = {}
    for name in reserved:
        seen[name.lower()] = Table(name, "extra", (), ())
    for t in rel.tables:
        key = t.name.lower()
        if len(t.name) > MAX_IDENTIFIER:
            found.append(
                NameClash(
                    f"the SQL table name '{t.name}' is longer than {MAX_IDENTIFIER} characters",
                    t.span,
                    "KD201",
                    "PostgreSQL cuts names at 63 characters; shorten the class or attribute name",
                )
            )
        if key.startswith(META_PREFIX) and t.kind != "extra":
            found.append(NameClash(f"the SQL table name '{t.name}' is reserved for kdsl's own tables", t.span))
        elif key in seen:
            found.append(
                NameClash(
                    f"the SQL table of {_describe(t)} clashes with {_describe(seen[key])}",
                    t.span,
                    hint="SQL compares names without case; rename one of them",
                )
            )
        else:
            seen[key] = t
        cols: dict[str, str] = {}
        for c in t.columns:
            if len(c.name) > MAX_IDENTIFIER:
                found.append(
                    NameClash(
                        f"the SQL column name '{c.name}' of table '{t.name}' is longer than {MAX_IDENTIFIER} characters",
                        _attribute_span(rel, t, c) or t.span,
                        "KD201",
                        "PostgreSQL cuts names at 63 characters; shorten the class or attribute name",
                    )
                )
            if c.name.lower() in cols:
                first = cols[c.name.lower()]
                what = (
                    f"two attributes of {t.cls} both become the SQL column '{c.name}'"
                    if first == c.name
                    else f"the SQL columns '{first}' and '{c.name}' of table '{t.name}' differ only in case"
                )
                found.append(
                    NameClash(
                        what,
                        _attribute_span(rel, t, c, nth=2 if first == c.name else 1) or t.span,
                        hint="SQLite and MySQL compare names without case, and a reference drops its 'Name' suffix; rename one of the attributes",
                    )
                )
            cols.setdefault(c.name.lower(), c.name)
    return found


def _describe(t: Table) -> str:
    if t.kind == "class":
        return f"class {t.cls} ('{t.name}')"
    if t.kind == "link":
        return f"{t.cls}.{t.attribute} ('{t.name}')"
    if t.span is None and t.kind == "extra" and not t.columns:
        return f"kdsl's own view '{t.name}'"
    return f"the table '{t.name}'"


def _attribute_span(rel: Relational, table: Table, column: Column, nth: int = 1) -> ir.Span | None:
    """The span of the (``nth``) attribute that makes ``column``."""
    if table.kind != "class" or table.cls is None:
        return None
    seen = 0
    for a in rel.classes[table.cls].attributes:
        if not a.many and column_name(table.cls, a) == column.name:
            seen += 1
            if seen == nth:
                return a.span
    return None
