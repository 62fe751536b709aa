"""World database stage, steps: run a script's statements, verify foreign keys, and the
failure that says what the database holds afterwards."""

from __future__ import annotations

from typing import Iterable

from sqlalchemy.engine import Connection

from kdsl.db.connect import Database, DbError
from kdsl.emit.sql.statements import Statement
from kdsl.lower.relational import Relational

UNCHANGED = "the database is unchanged"

Paths = tuple[str, str]  # the schema script and the world script, for messages


class Failed(Exception):
    """A statement of a script failed; ``outcome`` (the hint) says what the database holds now."""

    def __init__(self, script: str, statement: Statement, error: BaseException) -> None:
        self.script, self.statement, self.error = script, statement, error
        self.outcome = UNCHANGED


def run(conn: Connection, db: Database, statements: list[Statement], script: str) -> None:
    # The DB-API cursor, without parameters: no driver reads '%' in a literal as a placeholder.
    cursor = conn.connection.cursor()
    try:
        for s in statements:
            try:
                cursor.execute(s.text)
            except db.dbapi_error as e:
                raise Failed(script, s, e) from None
    finally:
        cursor.close()


def verify(conn: Connection, db: Database, rel: Relational, script: str) -> None:
    """Every foreign-key value names a row of its target (MySQL loads cycles unchecked)."""
    q = db.dialect.ident
    for fk in rel.foreign_keys:
        sql = (
            f"SELECT c.{q(fk.column)} FROM {q(fk.table)} c WHERE c.{q(fk.column)} IS NOT NULL AND NOT EXISTS "
            f"(SELECT 1 FROM {q(fk.target)} t WHERE t.{q(fk.target_column)} = c.{q(fk.column)})"
        )
        dangling = conn.exec_driver_sql(sql).first()
        if dangling is not None:
            raise Failed(
                script,
                Statement(sql, 0),
                DbError(f"{fk.table}.{fk.column} names '{dangling[0]}', which is no {fk.target}"),
            )


def unique(names: Iterable[str]) -> list[str]:
    seen: set[str] = set()
    out = []
    for n in names:
        if n not in seen:
            seen.add(n)
            out.append(n)
    return out
