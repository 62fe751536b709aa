"""World database stage, MySQL ``--replace``: load the new schema and world into a scratch
database, then swap the tables in with one ``RENAME TABLE``.

MySQL commits at every CREATE and DROP, so dropping the old tables first would lose them
if the load then failed. Instead the new schema and world are loaded, and their foreign
keys verified, in a scratch database ``<db>_kdsl_new_<random>``; only then does one
``RENAME TABLE`` — atomic in MySQL and MariaDB: all of it happens or none — move kdsl's old
tables out into a second scratch database ``<db>_kdsl_old_<random>`` and the new ones in
(InnoDB keeps their foreign keys; constraint names are per database, so old and new never
clash). Views cannot change databases: after the swap the old ones are dropped and the
new ones created from the schema script. Both scratch databases are dropped at the end.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass, field

import sqlalchemy as sa
from sqlalchemy.engine import Connection

from kdsl.db.connect import Database, DbError, explain
from kdsl.db.steps import UNCHANGED, Failed, Paths, run, unique, verify
from kdsl.emit.sql.statements import Statement
from kdsl.emit.sql.views import VIEW_NAMES
from kdsl.lower.relational import OBJECT_TABLE, Relational


@dataclass
class _Scratch:
    target: str  # the database loaded into
    new: str  # where the new schema and world are built
    old: str  # where the old tables go in the swap
    made: list[str] = field(default_factory=list)  # the scratch databases created so far


def replace_by_swap(
    conn: Connection, db: Database, rel: Relational, schema: list[Statement], world: list[Statement], paths: Paths
) -> tuple[str, ...]:
    """Replace kdsl's tables with the new schema and world; notes for the user (leftovers)."""
    q = db.dialect.ident
    target = conn.exec_driver_sql("SELECT DATABASE()").scalar_one()
    token = uuid.uuid4().hex[:8]  # names are at most 64 characters
    s = _Scratch(target, f"{target[:36]}_kdsl_new_{token}", f"{target[:36]}_kdsl_old_{token}")
    try:
        old_tables, old_views = _present(conn, db, rel)
        conn.exec_driver_sql(f"CREATE DATABASE {q(s.new)} CHARACTER SET utf8mb4")
        conn.commit()
    except (sa.exc.SQLAlchemyError, db.dbapi_error) as e:
        raise DbError(
            f"--replace on MySQL loads the new schema into a scratch database first, and creating "
            f"the database {s.new} failed: {explain(db, e).message}",
            hint=f"{UNCHANGED}; let the user create and drop databases, or drop kdsl's tables by hand",
        ) from None
    s.made.append(s.new)
    try:
        _build(conn, db, rel, schema, world, paths, s)
        _swap(conn, db, old_tables, paths, s)
        _new_views(conn, db, old_views, schema, paths[0])
    except (Failed, DbError) as e:
        left = _drop_databases(conn, db, s.made)
        if left:
            note = f"; the scratch database {' and '.join(left)} could not be dropped: drop it by hand"
            if isinstance(e, Failed):
                e.outcome += note
            else:
                e.hint = (e.hint or "") + note
        raise
    except BaseException:
        _drop_databases(conn, db, s.made)
        raise
    left = _drop_databases(conn, db, s.made)
    return tuple(f"the scratch database {n} could not be dropped: drop it by hand" for n in left)


def _build(
    conn: Connection, db: Database, rel: Relational, schema: list[Statement], world: list[Statement], paths: Paths, s: _Scratch
) -> None:
    """The new schema and world, complete and verified, in the scratch database."""
    q = db.dialect.ident
    try:
        conn.exec_driver_sql(f"USE {q(s.new)}")
        conn.commit()
        run(conn, db, schema, paths[0])
        conn.commit()
        with conn.begin():
            run(conn, db, world, paths[1])
            verify(conn, db, rel, paths[1])
        conn.exec_driver_sql(f"USE {q(s.target)}")
        conn.exec_driver_sql(f"CREATE DATABASE {q(s.old)} CHARACTER SET utf8mb4")
        conn.commit()
    except (sa.exc.SQLAlchemyError, db.dbapi_error) as e:
        raise DbError(explain(db, e).message, hint=UNCHANGED) from None
    s.made.append(s.old)


def _swap(conn: Connection, db: Database, old_tables: list[str], paths: Paths, s: _Scratch) -> None:
    """One statement: the old tables out, the new ones in — all of it, or nothing."""
    q = db.dialect.ident
    try:
        new_tables = [n for n, kind in _objects(conn, s.new) if kind == "BASE TABLE"]
        moves = [f"{q(s.target)}.{q(t)} TO {q(s.old)}.{q(t)}" for t in old_tables]
        moves += [f"{q(s.new)}.{q(t)} TO {q(s.target)}.{q(t)}" for t in new_tables]
        conn.exec_driver_sql("RENAME TABLE " + ", ".join(moves))
        conn.commit()
    except (sa.exc.SQLAlchemyError, db.dbapi_error) as e:
        raise Failed(paths[0], Statement("RENAME TABLE", 0), getattr(e, "orig", None) or e) from None


def _new_views(conn: Connection, db: Database, old_views: list[str], schema: list[Statement], script: str) -> None:
    """After the swap: the old views go (they read the tables by name), the new ones come."""
    q = db.dialect.ident
    try:
        for v in unique(reversed(old_views)):
            conn.exec_driver_sql(f"DROP VIEW IF EXISTS {q(v)}")
        conn.commit()
        run(conn, db, [st for st in schema if st.text.startswith("CREATE VIEW")], script)
        conn.commit()
    except (Failed, sa.exc.SQLAlchemyError, db.dbapi_error) as e:
        f = e if isinstance(e, Failed) else Failed(script, Statement("CREATE VIEW", 0), getattr(e, "orig", None) or e)
        f.outcome = (
            "the new schema and world have replaced the old tables, but some of its views are missing: "
            f"run the CREATE VIEW statements of {script} by hand"
        )
        raise f from None


def _present(conn: Connection, db: Database, rel: Relational) -> tuple[list[str], list[str]]:
    """kdsl's tables and views in the database: those _kdsl_object lists, and this model's."""
    d = db.dialect
    found = dict(_objects(conn, None))
    names = [t.name for t in rel.all_tables] + list(VIEW_NAMES)
    if found.get(OBJECT_TABLE) == "BASE TABLE":
        listed = conn.exec_driver_sql(f"SELECT {d.ident('name')} FROM {d.ident(OBJECT_TABLE)} ORDER BY {d.ident('position')}")
        names = [n for (n,) in listed] + names
    ours = unique(n for n in names if n in found)
    return [n for n in ours if found[n] == "BASE TABLE"], [n for n in ours if found[n] == "VIEW"]


def _objects(conn: Connection, database: str | None) -> list[tuple[str, str]]:
    """(name, BASE TABLE or VIEW) of each table and view in ``database`` (default: the current one)."""
    where, args = ("DATABASE()", ()) if database is None else ("%s", (database,))
    rows = conn.exec_driver_sql(
        f"SELECT table_name, table_type FROM information_schema.tables WHERE table_schema = {where} ORDER BY table_name",
        args,
    )
    return [(n, k) for n, k in rows]


def _drop_databases(conn: Connection, db: Database, names: list[str]) -> list[str]:
    """Drop the scratch databases, on a connection of their own (the load's may have died);
    the names of those that could not be dropped."""
    try:
        conn.rollback()  # no lock of the load's left on them
    except (sa.exc.SQLAlchemyError, db.dbapi_error):
        pass
    left = []
    try:
        with db.engine.connect() as c:
            for n in names:
                try:
                    c.exec_driver_sql(f"DROP DATABASE IF EXISTS {db.dialect.ident(n)}")
                    c.commit()
                except (sa.exc.SQLAlchemyError, db.dbapi_error):
                    left.append(n)
    except (sa.exc.SQLAlchemyError, db.dbapi_error):
        return list(names)
    return left


__all__ = ["replace_by_swap"]
