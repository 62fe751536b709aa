"""SQL emitter, dialects: what differs between SQLite, PostgreSQL and MySQL/MariaDB, as data.

One relational lowering and one set of templates serve all three; a dialect is a table of
type names, quoting, statement flags and the few statements that have no common spelling
(deferring foreign-key checks, transactions). Adding a dialect is adding an entry here.
"""

from __future__ import annotations

import re

from dataclasses import dataclass
from decimal import Decimal
from typing import Mapping

from kdsl.emit.base import format_number


@dataclass(frozen=True)
class Dialect:
    name: str  # the folder under generated/sql/
    title: str
    backends: tuple[str, ...]  # SQLAlchemy backend names that mean this dialect
    driver: str  # the SQLAlchemy driver kdsl uses when a URL names none
    quote: str  # identifier quote character
    types: Mapping[str, str]  # logical column type → SQL type
    table_suffix: str = ""
    inline_foreign_keys: bool = False  # in CREATE TABLE (SQLite cannot ALTER TABLE ADD CONSTRAINT)
    fk_suffix: str = ""
    boolean_check: bool = False  # no boolean type: CHECK (c IN (0, 1))
    # A backslash in a string literal escapes (MySQL's default, but not under the
    # NO_BACKSLASH_ESCAPES mode): such strings are written as UTF-8 hex, the same in both.
    backslash_escapes: bool = False
    # A string given by its UTF-8 bytes in hex: for text with line breaks or other control
    # characters (kept out of the script's lines, which are normalised) and, in MySQL, backslashes.
    hex_string: str = "CAST(X'{hex}' AS TEXT)"
    begin: str = "BEGIN"
    transactional_ddl: bool = True  # MySQL commits at every CREATE: no transaction in schema.sql
    preamble: tuple[str, ...] = ()  # statements each script starts with, outside the transaction
    defer_on: tuple[str, ...] = ()  # foreign-key checks off (deferred) for a group of statements
    defer_off: tuple[str, ...] = ()
    float_cast: str = "DOUBLE PRECISION"
    drop_table: str = "DROP TABLE IF EXISTS {name}"
    run_hint: str = ""  # how to run a script with the database's own client

    def ident(self, name: str) -> str:
        """A quoted identifier: every name is quoted, so reserved words and case survive."""
        q = self.quote
        return f"{q}{name.replace(q, q + q)}{q}"

    def string(self, text: str) -> str:
        if not _plain(text) or (self.backslash_escapes and "\\" in text):
            return self.hex_string.format(hex=text.encode("utf-8").hex().upper())
        return "'" + text.replace("'", "''") + "'"

    def literal(self, value: object) -> str:
        if value is None:
            return "NULL"
        if isinstance(value, bool):
            return "TRUE" if value else "FALSE"
        if isinstance(value, (int, Decimal)):
            return format_number(value)
        return self.string(str(value))


_CONTROL = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029]")


def _plain(text: str) -> bool:
    """No control characters or line separators (those are written as hex)."""
    return _CONTROL.search(text) is None


SQLITE = Dialect(
    name="sqlite",
    title="SQLite",
    backends=("sqlite",),
    driver="pysqlite",
    quote='"',
    # STRICT tables (SQLite 3.37+) accept only these five type names, and refuse a value of
    # another type instead of storing it anyway.
    types={"name": "TEXT", "token": "TEXT", "text": "TEXT", "real": "REAL", "integer": "INTEGER", "bigint": "INTEGER", "boolean": "INTEGER"},
    table_suffix=" STRICT",
    inline_foreign_keys=True,
    boolean_check=True,
    preamble=("PRAGMA foreign_keys = ON",),  # off by default, per connection
    defer_on=("PRAGMA defer_foreign_keys = ON",),
    defer_off=("PRAGMA defer_foreign_keys = OFF",),
    float_cast="REAL",
    run_hint="sqlite3 -bail world.sqlite < FILE",
)

POSTGRESQL = Dialect(
    name="postgresql",
    title="PostgreSQL",
    backends=("postgresql",),
    driver="psycopg",
    quote='"',
    types={
        "name": "VARCHAR(255)", "token": "VARCHAR(255)", "text": "TEXT", "real": "DOUBLE PRECISION",
        "integer": "INTEGER", "bigint": "BIGINT", "boolean": "BOOLEAN",
    },  # fmt: skip
    # DEFERRABLE so that SET CONSTRAINTS ALL DEFERRED can postpone checks within a reference
    # cycle; INITIALLY IMMEDIATE so that every other statement is checked at once.
    fk_suffix=" DEFERRABLE INITIALLY IMMEDIATE",
    defer_on=("SET CONSTRAINTS ALL DEFERRED",),
    defer_off=("SET CONSTRAINTS ALL IMMEDIATE",),  # checks the deferred ones now
    drop_table="DROP TABLE IF EXISTS {name} CASCADE",
    hex_string="convert_from(decode('{hex}', 'hex'), 'UTF8')",
    run_hint="psql -v ON_ERROR_STOP=1 -f FILE DATABASE",
)

MYSQL = Dialect(
    name="mysql",
    title="MySQL/MariaDB",
    backends=("mysql", "mariadb"),
    driver="pymysql",
    quote="`",
    types={
        "name": "VARCHAR(255)", "token": "VARCHAR(255)", "text": "TEXT", "real": "DOUBLE",
        "integer": "INT", "bigint": "BIGINT", "boolean": "BOOLEAN",
    },  # fmt: skip
    # InnoDB for foreign keys and transactions; a binary collation so that names and
    # enumeration values compare with case, as in the model and the other databases.
    table_suffix=" ENGINE=InnoDB DEFAULT CHARSET=utf8mb4 COLLATE=utf8mb4_bin",
    backslash_escapes=True,
    hex_string="_utf8mb4 X'{hex}'",
    begin="START TRANSACTION",
    transactional_ddl=False,
    # MySQL cannot defer a foreign-key check; it can switch checks off for the session. The
    # rows of a cycle name only rows of the same script, and kdsl db load verifies every
    # foreign key before it commits.
    defer_on=("SET FOREIGN_KEY_CHECKS = 0",),
    defer_off=("SET FOREIGN_KEY_CHECKS = 1",),
    float_cast="DOUBLE",
    run_hint="mysql DATABASE < FILE",
)

DIALECTS: dict[str, Dialect] = {d.name: d for d in (SQLITE, POSTGRESQL, MYSQL)}


def for_backend(backend: str) -> Dialect | None:
    """The dialect of a SQLAlchemy backend name (``sqlite``, ``postgresql``, ``mysql``, ``mariadb``)."""
    for d in DIALECTS.values():
        if backend in d.backends:
            return d
    return None
