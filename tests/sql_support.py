"""Support for the SQL tests: the small test cell's SQL build, a fresh database per test on each
server, native script runners, table dumps, and an independent (numpy) composition of the
world's poses.

Each PostgreSQL target is a schema ``kdsl_test_<random>`` reached through ``search_path``;
each MariaDB target a database ``kdsl_test_<random>``; both are dropped after the test. The
scripts are run with each driver's own multi-statement execution, not kdsl's loader.
"""

from __future__ import annotations

import sqlite3
import uuid
from dataclasses import dataclass
from decimal import Decimal
from pathlib import Path
from typing import Iterator

import numpy as np
import pytest
from sqlalchemy.engine import make_url

from kdsl import ir
from kdsl.build import BuildResult, compile_model
from tests.conftest import ROOT

DIALECTS = ("sqlite", "postgresql", "mysql")
CELL = ROOT / "tests" / "data" / "sql" / "cell"  # a small model with awkward names and strings


def sql_build(model_dir: Path) -> BuildResult:
    """The SQL target's files of a model the rules accept."""
    result = compile_model(model_dir, ["sql"])
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]
    return result


@dataclass
class Target:
    """A throwaway database: its dialect, a SQLAlchemy URL for kdsl, and a native connection."""

    dialect: str
    url: str
    native: object  # sqlite3 / psycopg / pymysql connection, autocommit
    quote: str

    def q(self, name: str) -> str:
        return f"{self.quote}{name}{self.quote}"

    def run_script(self, script: str) -> None:
        """Run a whole generated script the way the database's own client would."""
        if self.dialect == "sqlite":
            self.native.executescript(script)  # type: ignore[attr-defined]
        elif self.dialect == "postgresql":
            self.native.execute(script)  # type: ignore[attr-defined]
        else:
            with self.native.cursor() as cur:  # type: ignore[attr-defined]
                cur.execute(script)
                while cur.nextset():  # each statement's result, so that errors surface
                    pass

    def execute(self, sql: str) -> list[tuple]:
        if self.dialect == "sqlite":
            return [tuple(r) for r in self.native.execute(sql).fetchall()]  # type: ignore[attr-defined]
        if self.dialect == "postgresql":
            cur = self.native.execute(sql)  # type: ignore[attr-defined]
            return [tuple(r) for r in cur.fetchall()] if cur.description else []
        with self.native.cursor() as cur:  # type: ignore[attr-defined]
            cur.execute(sql)
            return [tuple(r) for r in cur.fetchall()] if cur.description else []

    @property
    def integrity_errors(self) -> tuple[type[Exception], ...]:
        """What the database raises for a refused row (constraint violations)."""
        if self.dialect == "sqlite":
            return (sqlite3.IntegrityError,)
        if self.dialect == "postgresql":
            import psycopg

            return (psycopg.errors.IntegrityError,)
        import pymysql

        # MariaDB reports a failed CHECK as OperationalError 4025, the rest as IntegrityError
        return (pymysql.err.IntegrityError, pymysql.err.OperationalError)

    def refuses(self, sql: str, kind: str) -> None:
        """``sql`` fails with a violation of the given kind: fk, check, not_null, unique, type."""
        with pytest.raises(self.integrity_errors) as info:
            self.execute(sql)
        e = info.value
        if self.dialect == "sqlite":
            text = {"fk": "FOREIGN KEY constraint failed", "check": "CHECK constraint failed",
                    "not_null": "NOT NULL constraint failed", "unique": "UNIQUE constraint failed",
                    "type": "cannot store"}[kind]  # fmt: skip
            assert text in str(e), (sql, str(e))
        elif self.dialect == "postgresql":
            import psycopg.errors as pe

            cls = {"fk": pe.ForeignKeyViolation, "check": pe.CheckViolation, "not_null": pe.NotNullViolation,
                   "unique": pe.UniqueViolation}[kind]  # fmt: skip
            assert isinstance(e, cls), (sql, repr(e))
        else:
            codes = {"fk": (1451, 1452), "check": (4025, 3819), "not_null": (1048,), "unique": (1062,)}[kind]
            assert e.args[0] in codes, (sql, e.args)

    def tables(self) -> list[str]:
        if self.dialect == "sqlite":
            rows = self.execute("SELECT name FROM sqlite_master WHERE type IN ('table', 'view')")
        elif self.dialect == "postgresql":
            rows = self.execute("SELECT table_name FROM information_schema.tables WHERE table_schema = current_schema()")
        else:
            rows = self.execute("SELECT table_name FROM information_schema.tables WHERE table_schema = DATABASE()")
        return sorted(r[0] for r in rows)

    def dump(self) -> dict[str, list[tuple]]:
        """Every row of every table, sorted: equal dumps mean equal data."""
        out = {}
        for t in self.tables():
            rows = self.execute(f"SELECT * FROM {self.q(t)}")
            out[t] = sorted(tuple(_plain(v) for v in r) for r in rows)
        return out


def _plain(v: object) -> object:
    if isinstance(v, Decimal):
        return float(v)
    return v


@pytest.fixture
def sqlite_target(tmp_path: Path) -> Iterator[Target]:
    path = tmp_path / "world.sqlite"
    con = sqlite3.connect(path, isolation_level=None)
    con.execute("PRAGMA foreign_keys = ON")
    try:
        yield Target("sqlite", f"sqlite:///{path}", con, '"')
    finally:
        con.close()


@pytest.fixture
def postgresql_target(postgres_url: str) -> Iterator[Target]:
    import psycopg

    url = make_url(postgres_url)
    schema = f"kdsl_test_{uuid.uuid4().hex[:12]}"
    admin = psycopg.connect(
        host=url.host, port=url.port, user=url.username, password=url.password, dbname=url.database, autocommit=True
    )
    admin.execute(f'CREATE SCHEMA "{schema}"')
    con = psycopg.connect(
        host=url.host,
        port=url.port,
        user=url.username,
        password=url.password,
        dbname=url.database,
        autocommit=True,
        options=f"-csearch_path={schema}",
    )
    kdsl_url = url.update_query_dict({"options": f"-csearch_path={schema}"}).render_as_string(hide_password=False)
    try:
        yield Target("postgresql", kdsl_url, con, '"')
    finally:
        con.close()
        admin.execute(f'DROP SCHEMA "{schema}" CASCADE')
        admin.close()


@pytest.fixture
def mysql_target(mysql_url: str) -> Iterator[Target]:
    import pymysql
    from pymysql.constants import CLIENT

    url = make_url(mysql_url)
    name = f"kdsl_test_{uuid.uuid4().hex[:12]}"
    args = dict(host=url.host, port=url.port or 3306, user=url.username, password=url.password or "", charset="utf8mb4")
    admin = pymysql.connect(autocommit=True, **args)
    with admin.cursor() as cur:
        cur.execute(f"CREATE DATABASE `{name}` CHARACTER SET utf8mb4")
    con = pymysql.connect(database=name, autocommit=True, client_flag=CLIENT.MULTI_STATEMENTS, **args)
    kdsl_url = url.set(database=name).render_as_string(hide_password=False)
    try:
        yield Target("mysql", kdsl_url, con, "`")
    finally:
        con.close()
        with admin.cursor() as cur:
            cur.execute(f"DROP DATABASE IF EXISTS `{name}`")
        admin.close()


@pytest.fixture(params=DIALECTS)
def target(request: pytest.FixtureRequest) -> Target:
    """A fresh database of each dialect in turn."""
    return request.getfixturevalue(f"{request.param}_target")


# ------------------------------------------------------------------ the oracle for poses


def world_instances(scenario: ir.Scenario) -> dict[str, ir.Instance]:
    """Every instance of the world, nested ones too, by name."""
    out: dict[str, ir.Instance] = {}
    stack = list(scenario.world)
    while stack:
        inst = stack.pop()
        out.setdefault(inst.name, inst)
        for s in inst.slots:
            values = s.value.items if isinstance(s.value, ir.ListValue) else (s.value,)
            stack.extend(v for v in values if isinstance(v, ir.Instance))
    return out


def _slot(inst: ir.Instance, name: str) -> ir.Value | None:
    for s in inst.slots:
        if s.attribute == name:
            return s.value
    return None


def _number(inst: ir.Instance, name: str) -> float:
    v = _slot(inst, name)
    assert isinstance(v, ir.Number), (inst.name, name)
    return float(v.value)


def composed_poses(scenario: ir.Scenario) -> dict[str, np.ndarray]:
    """4x4 pose of every located object in its root's coordinates, by matrix products.

    The root is the object located relative to itself; a pose is [X Y Z | P] with Y = Z x X.
    Objects whose chain meets a location without a pose (or no root) have none.
    """
    instances = world_instances(scenario)
    local: dict[str, tuple[str, np.ndarray | None]] = {}
    for name, inst in instances.items():
        loc = _slot(inst, "PrimaryLocation")
        if not isinstance(loc, ir.Instance):
            continue
        ref = _slot(loc, "RefObjectName")
        if not isinstance(ref, ir.Ref):
            continue
        point, xa, za = (_slot(loc, n) for n in ("Point", "XAxis", "ZAxis"))
        m = None
        if all(isinstance(v, ir.Instance) for v in (point, xa, za)):
            x = np.array([_number(xa, c) for c in "IJK"])  # type: ignore[arg-type]
            z = np.array([_number(za, c) for c in "IJK"])  # type: ignore[arg-type]
            m = np.eye(4)
            m[:3, 0], m[:3, 1], m[:3, 2] = x, np.cross(z, x), z
            m[:3, 3] = [_number(point, c) for c in "XYZ"]  # type: ignore[arg-type]
        local[name] = (ref.name, m)
    out: dict[str, np.ndarray] = {}

    def pose(name: str, depth: int = 0) -> np.ndarray | None:
        if name in out:
            return out[name]
        if name not in local or depth > len(local):
            return None
        ref, m = local[name]
        if ref == name:
            result = np.eye(4)
        elif m is None:
            return None
        else:
            parent = pose(ref, depth + 1)
            if parent is None:
                return None
            result = parent @ m
        out[name] = result
        return result

    for name in local:
        pose(name)
    return out
