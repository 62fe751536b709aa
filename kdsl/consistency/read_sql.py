"""Consistency stage, SQL reader: the SQLite scripts run in an in-memory SQLite, the other dialects scanned.

``sql/sqlite/schema.sql`` is executed statement by statement (so a failure has a line), then
every ``sql/sqlite/<scenario>-world.sql`` after it, each in the same database (a world script
replaces the previous world). The inventory is what SQLite then holds: every table and view
with its columns, the rows of ``CommandTemplate``, and each world's objects (``_NAME`` and
``_CLASS`` of every root table) — read from the database, not from the script text.

The PostgreSQL and MySQL scripts are not run here (``kdsl db load`` and the SQL tests run them
on real servers); their ``CREATE TABLE`` and ``CREATE VIEW`` names are scanned, so a table
missing from one dialect is still found.
"""

from __future__ import annotations

import re
import sqlite3
from typing import Any

from kdsl.consistency.cache import cached
from kdsl.consistency.inventory import COMMANDS, Failure, Inventory

TABLE, VIEW, COLUMN, WORLD, OBJECT = "table", "view", "column", "world", "world-object"
COMMAND_TABLE = "CommandTemplate"
SQLITE = "sqlite"
ROOT_CLASS = "_CLASS"
KEY = "_NAME"

_CREATE = re.compile(r'^CREATE\s+(TABLE|VIEW)\s+(?:IF\s+NOT\s+EXISTS\s+)?([`"])((?:(?!\2).|\2\2)+)\2', re.MULTILINE | re.IGNORECASE)
# INSERT INTO "T" ("_NAME", ...) VALUES ('name', ...) — and ("_OWNER", ...) for a link row
_INSERT_OBJECT = re.compile(r"""INSERT INTO "[^"]+" \("(?:_NAME|_OWNER)"[^)]*\) VALUES \('((?:[^']|'')*)'""")
_TABLE_IN = re.compile(r'(?:INTO|TABLE|FROM|UPDATE)\s+([`"])((?:(?!\1).)+)\1', re.IGNORECASE)


def read_sql(files: dict[str, str]) -> Inventory:
    inv = Inventory("sql")
    dialects = sorted({p.split("/")[1] for p in files if p.startswith("sql/") and p.count("/") == 2})
    for d in dialects:
        schema = f"sql/{d}/schema.sql"
        worlds = sorted(p for p in files if p.startswith(f"sql/{d}/") and p.endswith("-world.sql"))
        for rel in worlds:
            inv.add(WORLD, f"{d}/{rel.rsplit('/', 1)[1][: -len('-world.sql')]}", None, rel)
        if schema not in files:
            continue
        if d != SQLITE:
            _scan(inv, d, schema, files[schema])
            continue
        text = files[schema]
        inv.merge(cached("sqlite:schema", sqlite3.sqlite_version, [schema, text], lambda: _schema(schema, text)))
        if inv.failed(schema):
            continue
        for rel in worlds:
            world = files[rel]
            inv.merge(cached("sqlite:world", sqlite3.sqlite_version, [schema, text, rel, world], lambda: _world(text, rel, world)))
    return inv


def _scan(inv: Inventory, dialect: str, rel: str, text: str) -> None:
    for kind, _, name in _CREATE.findall(text):
        inv.add(TABLE if kind.upper() == "TABLE" else VIEW, f"{dialect}/{name}", None, rel)


# ------------------------------------------------------------------ running the SQLite scripts


def statements(script: str) -> list[tuple[int, str]]:
    """The script's statements with the line each starts on (``sqlite3.complete_statement``)."""
    out: list[tuple[int, str]] = []
    buffer: list[str] = []
    start = 1
    for no, line in enumerate(script.splitlines(), start=1):
        if not buffer:
            if not line.strip() or line.lstrip().startswith("--"):
                continue
            start = no
        buffer.append(line)
        text = "\n".join(buffer)
        if sqlite3.complete_statement(text):
            out.append((start, text))
            buffer = []
    if buffer and "\n".join(buffer).strip():
        out.append((start, "\n".join(buffer)))
    return out


def run(db: sqlite3.Connection, rel: str, script: str) -> Failure | None:
    """Run every statement; the first that fails is the failure (its transaction rolled back)."""
    for line, statement in statements(script):
        try:
            db.execute(statement)
        except sqlite3.Error as e:
            if db.in_transaction:
                db.execute("ROLLBACK")
            return Failure(rel, f"{e} in: {_first_line(statement)}", "sqlite", line, None, _anchor(rel, statement))
    if db.in_transaction:
        db.execute("ROLLBACK")
        return Failure(rel, "the script leaves a transaction open", "sqlite")
    return None


def _anchor(rel: str, statement: str) -> tuple[str, str] | None:
    """The world object a world script's INSERT is about, else the table a statement names."""
    m = _INSERT_OBJECT.match(statement.strip())
    if m and rel.endswith("-world.sql"):
        scenario = rel.rsplit("/", 1)[1][: -len("-world.sql")]
        return OBJECT, f"{scenario}/{m.group(1).replace(chr(39) * 2, chr(39))}"
    m = _TABLE_IN.search(statement)
    if m:
        return TABLE, f"{rel.split('/')[1]}/{m.group(2)}"
    return None


def _first_line(statement: str) -> str:
    first = statement.strip().splitlines()[0]
    return first if len(first) <= 120 else first[:117] + "..."


def _connect() -> sqlite3.Connection:
    return sqlite3.connect(":memory:", isolation_level=None)  # autocommit: the scripts BEGIN and COMMIT


_SCHEMAS: dict[str, sqlite3.Connection] = {}  # schema text → a database holding it, per process


def _database(schema: str) -> sqlite3.Connection | None:
    if schema not in _SCHEMAS:
        db = _connect()
        if run(db, "", schema) is not None:
            return None
        _SCHEMAS.clear()
        _SCHEMAS[schema] = db
    return _SCHEMAS[schema]


def _schema(rel: str, text: str) -> Inventory:
    inv = Inventory("sql")
    db = _connect()
    failure = run(db, rel, text)
    if failure is not None:
        inv.fail(failure)
        return inv
    _SCHEMAS.clear()
    _SCHEMAS[text] = db
    for kind, name in db.execute("SELECT type, name FROM sqlite_master WHERE type IN ('table', 'view') ORDER BY name"):
        columns = [r[1] for r in db.execute(f"PRAGMA table_info({_quote(name)})")]
        inv.add(TABLE if kind == "table" else VIEW, f"{SQLITE}/{name}", None, rel)
        if kind == "table":
            for column in columns:
                inv.add(COLUMN, f"{SQLITE}/{name}.{column}", None, rel)
    if inv.has(TABLE, f"{SQLITE}/{COMMAND_TABLE}"):
        rows: dict[str, list[list[Any]]] = {}
        for action, step, command, arguments in db.execute(
            f'SELECT "action", "step", "command", "arguments" FROM {_quote(COMMAND_TABLE)} ORDER BY "action", "step"'
        ):
            rows.setdefault(action, []).append([step, command, arguments])
        for action, steps in rows.items():
            inv.add(COMMANDS, action, steps, rel)
    return inv


def _world(schema: str, rel: str, text: str) -> Inventory:
    inv = Inventory("sql")
    db = _database(schema)
    if db is None:
        return inv  # the schema's own failure is reported by its reading
    failure = run(db, rel, text)
    if failure is None:
        violations = db.execute("PRAGMA foreign_key_check").fetchall()
        if violations:
            table, rowid, parent, _ = violations[0]
            failure = Failure(rel, f"{len(violations)} foreign key(s) name no row, first in {table} (to {parent})", "sqlite", anchor=(TABLE, f"{SQLITE}/{table}"))
    if failure is not None:
        inv.fail(failure)
        return inv
    scenario = rel.rsplit("/", 1)[1][: -len("-world.sql")]
    for (table,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name").fetchall():
        columns = {r[1] for r in db.execute(f"PRAGMA table_info({_quote(table)})")}
        if ROOT_CLASS in columns and KEY in columns:
            for name, cls in db.execute(f"SELECT {_quote(KEY)}, {_quote(ROOT_CLASS)} FROM {_quote(table)}"):
                inv.add(OBJECT, f"{scenario}/{name}", cls, rel)
    return inv


def _quote(name: str) -> str:
    return '"' + name.replace('"', '""') + '"'
