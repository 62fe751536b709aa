"""World database stage, loading: create the schema if needed and load one scenario's world.

The loader runs the very scripts ``kdsl build`` writes (``sql/<dialect>/schema.sql`` and
``sql/<dialect>/<scenario>-world.sql``), statement by statement, and owns the transaction:

* the database is inspected first: empty (the schema is created), holding this model's
  schema (its hash in ``_kdsl_schema`` matches), or holding something else — another
  model version, an unfinished schema, or tables kdsl did not make — which is refused
  (KD502) unless ``replace`` asks to drop kdsl's own tables first;
* on SQLite and PostgreSQL, DDL is transactional: schema and world go in one transaction,
  so a failure leaves the database exactly as it was;
* MySQL commits at every CREATE, so there a first load creates the schema in a step of its
  own and, if creating it or loading the world then fails, drops the tables it created
  again; the world itself is still one transaction. ``replace`` builds the new schema and
  world in a scratch database and, once they have loaded, swaps the tables in with one
  ``RENAME TABLE`` (atomic): a failure before it leaves the old tables untouched;
* before committing, every foreign key is verified with a query (MySQL cannot defer its
  checks, so the rows of a reference cycle go in with checks off; this catches any
  dangling name among them, and gives a readable message on every database).
"""

from __future__ import annotations

from dataclasses import dataclass

import sqlalchemy as sa
from sqlalchemy.engine import Connection

from kdsl.db.connect import Database, DbError, explain, message, open_database
from kdsl.db.steps import Failed, Paths, run, unique, verify
from kdsl.db.swap import replace_by_swap
from kdsl.emit.sql import SqlEmitter
from kdsl.emit.sql.statements import Statement, split
from kdsl.emit.sql.views import VIEW_NAMES
from kdsl.lower.relational import OBJECT_TABLE, SCHEMA_TABLE, Relational
from kdsl.lower.world_rows import world_rows


@dataclass
class LoadResult:
    url: str
    dialect: str
    scenario: str
    created: bool  # the schema was created by this load
    objects: int
    rows: int
    notes: tuple[str, ...] = ()  # what the user should know besides (leftovers)


@dataclass
class _State:
    kind: str  # empty | current | other | incomplete | foreign
    detail: str = ""
    names: tuple[str, ...] = ()  # tables and views found that kdsl would create


def load_world(
    rel: Relational, files: dict[str, str], scenario: str, url: str, replace: bool = False
) -> LoadResult:
    """Load ``scenario`` into the database at ``url``. Raises DbError, leaving the database
    unchanged; in the rare case where that could not be done, its hint says what it holds."""
    db = open_database(url)
    d = db.dialect
    schema_path, world_path = f"sql/{d.name}/schema.sql", f"sql/{d.name}/{scenario}-world.sql"
    if world_path not in files:
        names = sorted(p.rsplit("/", 1)[1][: -len("-world.sql")] for p in files if p.startswith(f"sql/{d.name}/") and p.endswith("-world.sql"))
        raise DbError(f"the model has no scenario '{scenario}'", hint=f"its scenarios are: {', '.join(names) or '(none)'}")
    schema_text, world_text = files[schema_path], files[world_path]
    schema = [s for s in split(schema_text, d) if not s.framing]
    world = [s for s in split(world_text, d) if not s.framing]
    want = SqlEmitter().schema(rel, d).hash
    try:
        with db.engine.connect() as conn:
            state = _inspect(conn, rel, want)
            conn.rollback()
            if state.kind == "foreign":
                raise DbError(
                    f"the database {db.shown} already has tables or views named like this model's "
                    f"({', '.join(state.names[:6])}{', ...' if len(state.names) > 6 else ''}), not made by kdsl",
                    hint="load into another database (or PostgreSQL schema); kdsl never drops tables it did not create",
                )
            if state.kind in ("other", "incomplete") and not replace:
                raise DbError(
                    f"the database {db.shown} holds {state.detail}",
                    hint="load into a fresh database, or pass --replace to drop kdsl's tables (and their data) first",
                )
            drop = state.kind in ("other", "incomplete")
            created = state.kind != "current"
            paths = (schema_path, world_path)
            notes: tuple[str, ...] = ()
            if d.transactional_ddl:
                _in_one_transaction(conn, db, rel, schema if created else [], world, drop, paths)
            elif drop:
                notes = replace_by_swap(conn, db, rel, schema, world, paths)
            else:
                _in_steps(conn, db, rel, schema if created else [], world, paths)
    except Failed as f:
        where = f" at line {f.statement.line} of {f.script}" if f.statement.line else ""
        raise DbError(
            f"loading scenario {scenario} into {db.shown} failed{where}: {message(f.error)}",
            hint=f.outcome,
        ) from None
    except DbError:
        raise
    except (sa.exc.SQLAlchemyError, db.dbapi_error) as e:
        raise explain(db, e) from None
    finally:
        db.engine.dispose()
    w = world_rows(rel, next(s for s in rel.model.scenarios if s.name == scenario))
    return LoadResult(db.shown, d.name, scenario, created, w.objects, len(w.rows), notes)


def _in_one_transaction(
    conn: Connection, db: Database, rel: Relational, schema: list[Statement], world: list[Statement], drop: bool, paths: Paths
) -> None:
    with conn.begin():
        if drop:
            _drop(conn, db, rel)
        run(conn, db, schema, paths[0])
        run(conn, db, world, paths[1])
        verify(conn, db, rel, paths[1])


def _in_steps(
    conn: Connection, db: Database, rel: Relational, schema: list[Statement], world: list[Statement], paths: Paths
) -> None:
    """MySQL, an empty database or this model's schema: DDL commits, so the schema is its own
    step, undone by hand if anything fails."""
    if schema:
        try:
            run(conn, db, schema, paths[0])
            conn.commit()
        except BaseException as e:
            _undo(conn, db, rel, e if isinstance(e, Failed) else None)
            raise
    try:
        with conn.begin():
            run(conn, db, world, paths[1])
            verify(conn, db, rel, paths[1])
    except BaseException as e:
        if schema:  # this run created the schema: take it away again
            _undo(conn, db, rel, e if isinstance(e, Failed) else None)
        raise


def _undo(conn: Connection, db: Database, rel: Relational, failed: Failed | None) -> None:
    """Drop the tables this load created; if that fails too, the failure's hint says so."""
    try:
        if conn.in_transaction():
            conn.rollback()
        _drop(conn, db, rel, current_only=True)
        conn.commit()
    except (sa.exc.SQLAlchemyError, db.dbapi_error) as e:
        if failed is None:
            raise
        failed.outcome = (
            f"the tables this load created could not all be dropped again ({message(getattr(e, 'orig', None) or e)}): "
            "the database holds an unfinished kdsl schema; load again with --replace"
        )


def _drop(conn: Connection, db: Database, rel: Relational, current_only: bool = False) -> None:
    """Drop kdsl's views and tables: those the database lists in _kdsl_object, and this model's."""
    d = db.dialect
    names = [(t.name, "table") for t in rel.all_tables] + [(v, "view") for v in VIEW_NAMES]
    if not current_only:
        present = set(sa.inspect(conn).get_table_names())
        if OBJECT_TABLE in present:
            listed = conn.exec_driver_sql(f"SELECT {d.ident('name')}, {d.ident('kind')} FROM {d.ident(OBJECT_TABLE)}")
            names = [(n, k) for n, k in listed] + names
    views = [n for n, k in names if k == "view"]
    tables = [n for n, k in names if k == "table"]
    for s in d.defer_on:
        conn.exec_driver_sql(s)
    for v in unique(reversed(views)):
        conn.exec_driver_sql(f"DROP VIEW IF EXISTS {d.ident(v)}")
    for t in unique(reversed(tables)):
        conn.exec_driver_sql(d.drop_table.format(name=d.ident(t)))
    for s in d.defer_off:
        conn.exec_driver_sql(s)


def _inspect(conn: Connection, rel: Relational, want: str) -> _State:
    insp = sa.inspect(conn)
    present = set(insp.get_table_names()) | set(insp.get_view_names())
    if SCHEMA_TABLE in present:
        q = conn.dialect.identifier_preparer.quote
        rows = conn.exec_driver_sql(f"SELECT {q('schema_hash')}, {q('model')} FROM {q(SCHEMA_TABLE)}").fetchall()
        if not rows:
            return _State("incomplete", "an unfinished kdsl schema (its creation was interrupted)")
        if any(h == want for h, _ in rows):
            return _State("current")
        h, m = rows[0]
        return _State("other", f"the schema of another version of model '{m}' (schema {h[:12]}; this model's is {want[:12]})")
    ours = {n.lower() for n in [t.name for t in rel.all_tables] + list(VIEW_NAMES)}
    clash = tuple(sorted(n for n in present if n.lower() in ours))
    if clash:
        return _State("foreign", names=clash)
    return _State("empty")


__all__ = ["DbError", "LoadResult", "load_world"]
