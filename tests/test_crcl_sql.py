"""The command tables in the SQL output: loaded with the schema into real SQLite, PostgreSQL, MariaDB.

Each database runs the generated scripts with its own driver's multi-statement execution
(not kdsl's loader), then the ``CommandTemplate`` rows are read back and compared with
``crcl/commands.csv``; the database itself must refuse a command that is not CRCL's.
"""

from __future__ import annotations

import csv
import io
import sqlite3
import uuid

import pytest
from sqlalchemy.engine import make_url

from kdsl.build import compile_model
from tests.conftest import KITTING

SCENARIO = "a2b2c1"
QUERY = "SELECT {a}, {s}, {c}, {g} FROM {t} ORDER BY {a}, {s}"
BAD_ROW = "INSERT INTO {t} ({a}, {s}, {c}, {g}) VALUES ('take-part', 99, 'MovTo', '')"


@pytest.fixture(scope="module")
def build():
    result = compile_model(KITTING, ["sql", "crcl"])
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]
    return result


def _expected(build) -> list[tuple]:
    rows = list(csv.DictReader(io.StringIO(build.files["crcl/commands.csv"])))
    return sorted((r["action"], int(r["step"]), r["command"], r["arguments"]) for r in rows)


def _sql(template: str, q: str) -> str:
    names = dict(a="action", s="step", c="command", g="arguments", t="CommandTemplate")
    return template.format(**{k: f"{q}{v}{q}" for k, v in names.items()})


def _scripts(build, dialect: str) -> tuple[str, str]:
    return build.files[f"sql/{dialect}/schema.sql"], build.files[f"sql/{dialect}/{SCENARIO}-world.sql"]


def test_rows_load_on_sqlite(build, tmp_path):
    schema, world = _scripts(build, "sqlite")
    con = sqlite3.connect(tmp_path / "cell.sqlite")
    try:
        con.executescript(schema)
        con.executescript(world)  # the world tables beside it; loading a world keeps the templates
        got = [tuple(r) for r in con.execute(_sql(QUERY, '"'))]
        assert sorted(got) == _expected(build)
        with pytest.raises(sqlite3.IntegrityError):
            con.execute(_sql(BAD_ROW, '"'))
    finally:
        con.close()


def test_rows_load_on_postgresql(build, postgres_url):
    psycopg = pytest.importorskip("psycopg")
    url = make_url(postgres_url)
    schema_name = f"kdsl_crcl_{uuid.uuid4().hex[:10]}"
    with psycopg.connect(
        host=url.host, port=url.port, user=url.username, password=url.password, dbname=url.database, autocommit=True
    ) as con:
        con.execute(f'CREATE SCHEMA "{schema_name}"')
        try:
            con.execute(f'SET search_path TO "{schema_name}"')
            schema, world = _scripts(build, "postgresql")
            con.execute(schema)
            con.execute(world)
            got = [tuple(r) for r in con.execute(_sql(QUERY, '"'))]
            assert sorted(got) == _expected(build)
            with pytest.raises(psycopg.errors.CheckViolation):
                con.execute(_sql(BAD_ROW, '"'))
        finally:
            con.execute(f'DROP SCHEMA "{schema_name}" CASCADE')


def test_rows_load_on_mariadb(build, mysql_url):
    pymysql = pytest.importorskip("pymysql")
    from pymysql.constants import CLIENT

    url = make_url(mysql_url)
    db = f"kdsl_crcl_{uuid.uuid4().hex[:10]}"
    con = pymysql.connect(
        host=url.host,
        port=url.port or 3306,
        user=url.username,
        password=url.password or "",
        client_flag=CLIENT.MULTI_STATEMENTS,
        autocommit=True,
        charset="utf8mb4",
    )
    try:
        with con.cursor() as cur:
            cur.execute(f"CREATE DATABASE `{db}` CHARACTER SET utf8mb4")
            cur.execute(f"USE `{db}`")
            for script in _scripts(build, "mysql"):
                cur.execute(script)
                while cur.nextset():  # every statement's result, so errors surface here
                    pass
            cur.execute(_sql(QUERY, "`"))
            got = [(a, int(s), c, g) for a, s, c, g in cur.fetchall()]
            assert sorted(got) == _expected(build)
            with pytest.raises(pymysql.err.OperationalError, match="CONSTRAINT"):
                cur.execute(_sql(BAD_ROW, "`"))
    finally:
        with con.cursor() as cur:
            cur.execute(f"DROP DATABASE IF EXISTS `{db}`")
        con.close()
