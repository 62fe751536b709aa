"""World database stage, connections: a SQLAlchemy URL → engine and dialect, and plain errors.

Every failure becomes a :class:`DbError` (diagnostic KD502) that says what went wrong in the
user's terms — the server cannot be reached, it refused the login, the database does not
exist — with the URL shown without its password.
"""

from __future__ import annotations

from dataclasses import dataclass

import sqlalchemy as sa
from sqlalchemy import event
from sqlalchemy.engine import URL, Engine, make_url
from sqlalchemy.pool import NullPool

from kdsl.diagnostics import Diagnostic
from kdsl.emit.sql.dialects import DIALECTS, Dialect, for_backend

CONNECT_TIMEOUT = 10  # seconds


class DbError(Exception):
    def __init__(self, message: str, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint

    def diagnostic(self) -> Diagnostic:
        return Diagnostic("KD502", self.message, hint=self.hint)


@dataclass
class Database:
    engine: Engine
    dialect: Dialect
    url: URL

    @property
    def shown(self) -> str:
        return self.url.render_as_string(hide_password=True)

    @property
    def dbapi_error(self) -> type[Exception]:
        return self.engine.dialect.loaded_dbapi.Error


def open_database(url: str) -> Database:
    """An engine for ``url``; ``postgresql://`` and ``mysql://`` get the drivers kdsl ships with."""
    try:
        u = make_url(url)
    except (sa.exc.ArgumentError, ValueError) as e:
        raise DbError(
            f"'{url}' is not a database URL: {e}",
            hint="write it as sqlite:///path/world.sqlite, postgresql://user@host/database or mysql://user@host/database",
        ) from None
    dialect = for_backend(u.get_backend_name())
    if dialect is None:
        names = ", ".join(b for d in DIALECTS.values() for b in d.backends)
        raise DbError(f"kdsl cannot load into a '{u.get_backend_name()}' database", hint=f"kdsl knows: {names}")
    if "+" not in u.drivername:
        u = u.set(drivername=f"{u.get_backend_name()}+{dialect.driver}")
    args: dict[str, object] = {}
    if dialect.name in ("postgresql", "mysql"):
        args["connect_timeout"] = CONNECT_TIMEOUT
    try:
        engine = sa.create_engine(u, poolclass=NullPool, connect_args=args)
    except (sa.exc.NoSuchModuleError, ModuleNotFoundError, sa.exc.ArgumentError) as e:
        raise DbError(
            f"no database driver for {u.drivername}: {e}",
            hint=f"leave the driver out of the URL ({u.get_backend_name()}://...) to use {dialect.driver}",
        ) from None
    if dialect.name == "sqlite":
        _sqlite_transactions(engine)
    return Database(engine, dialect, u)


def _sqlite_transactions(engine: Engine) -> None:
    """Real transactions in SQLite, DDL included (SQLAlchemy's recipe for pysqlite), and
    foreign keys on: SQLite checks them only when asked, per connection."""

    @event.listens_for(engine, "connect")
    def _connect(dbapi_connection, _record) -> None:  # type: ignore[no-untyped-def]
        dbapi_connection.isolation_level = None
        cursor = dbapi_connection.cursor()
        cursor.execute("PRAGMA foreign_keys = ON")
        cursor.close()

    @event.listens_for(engine, "begin")
    def _begin(conn) -> None:  # type: ignore[no-untyped-def]
        conn.exec_driver_sql("BEGIN")


def explain(db: Database, error: BaseException) -> DbError:
    """A connection or statement error in the user's terms."""
    orig = getattr(error, "orig", None) or error
    text = str(orig).strip()
    first = message(orig)
    low = text.lower()
    where = f"{db.url.host or 'localhost'}:{db.url.port or _default_port(db.dialect)}"
    code = orig.args[0] if getattr(orig, "args", None) and isinstance(orig.args[0], int) else None
    if code in (2002, 2003, 2005, 2006, 2013) or any(
        s in low
        for s in ("connection refused", "could not translate host name", "timeout expired", "no route to host",
                  "name or service not known", "network is unreachable", "could not connect")
    ):  # fmt: skip
        return DbError(
            f"cannot reach the database server at {where} ({db.shown}): {first}",
            hint="is the server running, and are the host and port in --db right?",
        )
    if code in (1044, 1045, 1698) or any(
        s in low for s in ("password authentication failed", "no password supplied", "authentication failed")
    ) or ("role" in low and "does not exist" in low):
        user = db.url.username or "(none)"
        return DbError(
            f"the database server at {where} refused the login of user '{user}': {first}",
            hint="check the user name and password in --db",
        )
    if code == 1049 or ("database" in low and "does not exist" in low):
        return DbError(
            f"the database '{db.url.database}' does not exist on the server at {where}: {first}",
            hint="create it first (CREATE DATABASE ...), or name an existing one in --db",
        )
    if "unable to open database file" in low:
        return DbError(
            f"cannot open the SQLite database {db.url.database}: {first}",
            hint="does its folder exist, and may kdsl write there?",
        )
    return DbError(f"database error ({db.shown}): {first}")


def message(e: BaseException) -> str:
    """The database's own words, on one line: pymysql errors carry (code, text); libpq repeats
    the connection before its FATAL line."""
    args = getattr(e, "args", ())
    if len(args) == 2 and isinstance(args[0], int):
        text = f"{args[1]} (error {args[0]})"
    else:
        text = str(getattr(e, "message", None) or e).strip()
        if "FATAL:" in text:
            text = text.split("FATAL:", 1)[1].strip()
    return " ".join(text.splitlines()[0].split()) if text.strip() else type(e).__name__


def _default_port(d: Dialect) -> int | str:
    return {"postgresql": 5432, "mysql": 3306}.get(d.name, "-")
