"""``kdsl db load`` on real SQLite, PostgreSQL and MariaDB: idempotent, all or nothing, clear errors."""

from __future__ import annotations

import shutil
import uuid
from pathlib import Path

import pytest
from typer.testing import CliRunner

from kdsl.build import compile_model
from kdsl.cli import app
from kdsl.db.connect import DbError
from kdsl.db.load import load_world
from kdsl.lower.relational import lower
from tests.sql_support import (  # noqa: F401  (fixtures)
    CELL,
    Target,
    mysql_target,
    postgresql_target,
    sql_build,
    sqlite_target,
    target,
    world_instances,
)

runner = CliRunner()


@pytest.fixture(scope="module")
def cell():
    return sql_build(CELL)


def _load(build, scenario: str, url: str, files: dict[str, str] | None = None, replace: bool = False):
    return load_world(lower(build.model), files or build.files, scenario, url, replace=replace)


def _copy_model(tmp_path: Path) -> Path:
    dest = tmp_path / "cell"
    shutil.copytree(CELL, dest, ignore=shutil.ignore_patterns(".kdsl", "generated"))
    return dest


def _cli(*args: str):
    return runner.invoke(app, ["db", "load", *args])


def _fail_midway(build, t: Target, scenario: str) -> dict[str, str]:
    """The build's files with the world script broken after half of its inserts."""
    key = f"sql/{t.dialect}/{scenario}-world.sql"
    lines = build.files[key].splitlines(keepends=True)
    inserts = [i for i, line in enumerate(lines) if line.startswith("INSERT INTO")]
    cut = inserts[len(inserts) // 2]
    bad = f"INSERT INTO {t.q('Sku')} ({t.q('_NAME')}) VALUES ('half way');\n"  # no such row in DataThing
    return {**build.files, key: "".join(lines[:cut] + [bad] + lines[cut:])}


# ------------------------------------------------------------------ the command


def test_cli_loads_into_the_default_sqlite_file(tmp_path):
    model = _copy_model(tmp_path)
    first = _cli(str(model), "--scenario", "chain")
    assert first.exit_code == 0, first.output
    db = model / ".kdsl" / "world.sqlite"
    assert db.is_file()
    assert "created the schema and loaded scenario chain" in first.output
    second = _cli(str(model), "--scenario", "chain")
    assert second.exit_code == 0, second.output
    assert "created" not in second.output and "loaded scenario chain" in second.output


def test_cli_unknown_scenario_is_a_usage_error(tmp_path):
    res = _cli(str(_copy_model(tmp_path)), "--scenario", "nope")
    assert res.exit_code == 2
    assert "no scenario 'nope'" in res.output and "chain" in res.output


def test_cli_model_errors_exit_1(tmp_path):
    model = _copy_model(tmp_path)
    (model / "scenarios.kdsl").write_text("scenario broken\n    world\n        x: NoSuchClass\n", encoding="utf-8")
    res = _cli(str(model), "--scenario", "broken")
    assert res.exit_code == 1
    assert "KD101" in res.output


def test_cli_database_errors_are_kd502_with_exit_2(tmp_path):
    res = _cli(str(_copy_model(tmp_path)), "--scenario", "chain", "--db", "postgresql://kdsl:s3cret@127.0.0.1:1/test")
    assert res.exit_code == 2
    assert "error[KD502]: cannot reach the database server at 127.0.0.1:1" in res.output
    assert "s3cret" not in res.output and "Traceback" not in res.output
    assert "hint: is the server running" in res.output


# ------------------------------------------------------------------ idempotent, all or nothing


def test_loading_twice_leaves_the_same_data(target: Target, cell):
    first = _load(cell, "chain", target.url)
    chain = next(s for s in cell.model.scenarios if s.name == "chain")
    assert first.created and first.objects == len(world_instances(chain))
    after_one = target.dump()
    second = _load(cell, "chain", target.url)
    assert not second.created
    assert target.dump() == after_one
    _load(cell, "empty", target.url)  # another world replaces it ...
    assert target.execute(f"SELECT COUNT(*) FROM {target.q('SolidObject')}") == [(1,)]
    _load(cell, "chain", target.url)  # ... and back
    assert target.dump() == after_one


def test_a_load_failing_midway_leaves_the_database_as_it_was(target: Target, cell):
    _load(cell, "empty", target.url)
    before = target.dump()
    with pytest.raises(DbError) as info:
        _load(cell, "chain", target.url, files=_fail_midway(cell, target, "chain"))
    assert "failed at line" in info.value.message and "chain-world.sql" in info.value.message
    assert info.value.hint == "the database is unchanged"
    assert target.dump() == before


def test_a_first_load_failing_leaves_no_schema_behind(target: Target, cell):
    assert target.tables() == []
    with pytest.raises(DbError):
        _load(cell, "chain", target.url, files=_fail_midway(cell, target, "chain"))
    assert target.tables() == []  # MySQL too: the schema its DDL committed is dropped again


def test_a_dangling_reference_inside_a_cycle_is_caught(target: Target, cell):
    """The rows of a reference cycle go in with checks deferred (MySQL: off); still refused."""
    _load(cell, "empty", target.url)
    before = target.dump()
    key = f"sql/{target.dialect}/chain-world.sql"
    text = cell.files[key]
    held = f"{target.q('hasGripper_HeldObject')}) VALUES ('gripper_1', 'thing_1')"
    assert held in text and "A reference cycle (gripper_1" in text
    broken = {**cell.files, key: text.replace(held, held.replace("'thing_1'", "'no_such_thing'"))}
    with pytest.raises(DbError):
        _load(cell, "chain", target.url, files=broken)
    assert target.dump() == before


# ------------------------------------------------------------------ versions and foreign tables


def _other_version(tmp_path: Path) -> Path:
    model = _copy_model(tmp_path)
    text = (model / "model.kdsl").read_text(encoding="utf-8")
    (model / "model.kdsl").write_text(text.replace("    Weight: PositiveDecimal\n", "    Weight: PositiveDecimal\n    Code: string ?\n"), encoding="utf-8")
    return model


def test_a_schema_of_another_model_version_is_refused(target: Target, cell, tmp_path):
    _load(cell, "chain", target.url)
    before = target.dump()
    other = compile_model(_other_version(tmp_path), ["sql"])
    assert other.ok
    with pytest.raises(DbError) as info:
        _load(other, "chain", target.url)
    assert "another version of model 'Cell'" in info.value.message
    assert "--replace" in (info.value.hint or "")
    assert target.dump() == before
    replaced = _load(other, "chain", target.url, replace=True)
    assert replaced.created
    assert "hasSku_Code" in [r[0] for r in _columns(target, "Sku")]


def _fail_in_schema(build, t: Target) -> dict[str, str]:
    """The build's files with the schema script broken just before its views."""
    key = f"sql/{t.dialect}/schema.sql"
    text = build.files[key]
    cut = text.index("CREATE VIEW")
    again = f"CREATE TABLE {t.q('DataThing')} ({t.q('x')} INTEGER);\n"  # it exists by then
    return {**build.files, key: text[:cut] + again + text[cut:]}


@pytest.mark.parametrize("breaks", ["world", "schema"])
def test_a_replace_failing_midway_leaves_the_old_schema_and_world(target: Target, cell, tmp_path, breaks):
    """--replace too is all or nothing: on MySQL, where DDL commits, the old tables stay until
    the new schema and world have loaded."""
    _load(cell, "chain", target.url)
    before = target.dump()
    other = compile_model(_other_version(tmp_path), ["sql"])
    files = _fail_midway(other, target, "chain") if breaks == "world" else _fail_in_schema(other, target)
    with pytest.raises(DbError) as info:
        _load(other, "chain", target.url, files=files, replace=True)
    assert "failed at line" in info.value.message
    assert ("schema.sql" if breaks == "schema" else "chain-world.sql") in info.value.message
    assert info.value.hint == "the database is unchanged"
    assert target.dump() == before
    assert _scratch_databases(target) == []
    assert not _load(cell, "chain", target.url).created  # still this model's schema, loadable as before


def test_a_replace_holds_exactly_the_new_schema_with_working_views(target: Target, cell, tmp_path):
    _load(cell, "chain", target.url)
    other = compile_model(_other_version(tmp_path), ["sql"])
    assert _load(other, "empty", target.url, replace=True).created
    listed = target.execute(f"SELECT {target.q('name')} FROM {target.q('_kdsl_object')}")
    assert target.tables() == sorted(r[0] for r in listed)
    assert _scratch_databases(target) == []
    view = f"SELECT COUNT(*) FROM {target.q('ComposedPose')}"
    assert target.execute(view) == [(1,)]  # the views read the new tables
    _load(other, "chain", target.url)
    assert target.execute(view)[0][0] > 1


def test_mariadb_replace_without_the_right_to_create_databases_is_refused(mysql_target: Target, cell, tmp_path):
    """--replace on MySQL needs a scratch database; a user who may not create one is told so,
    and the database is left as it was."""
    import pymysql
    from sqlalchemy.engine import make_url

    t = mysql_target
    _load(cell, "chain", t.url)
    before = t.dump()
    url = make_url(t.url)
    user = f"kdsl_t_{uuid.uuid4().hex[:8]}"
    t.execute(f"CREATE USER '{user}'@'%' IDENTIFIED BY 'pw'")
    try:
        t.execute(f"GRANT ALL PRIVILEGES ON `{url.database}`.* TO '{user}'@'%'")
        other = compile_model(_other_version(tmp_path), ["sql"])
        limited = url.set(username=user, password="pw").render_as_string(hide_password=False)
        with pytest.raises(DbError) as info:
            _load(other, "chain", limited, replace=True)
        assert "scratch database" in info.value.message
        assert (info.value.hint or "").startswith("the database is unchanged")
        assert t.dump() == before
    finally:
        try:
            t.execute(f"DROP USER '{user}'@'%'")
        except pymysql.err.MySQLError:
            pass


def test_mariadb_replace_failing_after_the_swap_says_so(mysql_target: Target, cell, tmp_path, monkeypatch):
    """The one step after the atomic swap — creating the views — failing: the hint tells what
    the database then holds, not that it is unchanged."""
    from kdsl.db import swap
    from kdsl.db.steps import Failed

    t = mysql_target
    _load(cell, "chain", t.url)
    other = compile_model(_other_version(tmp_path), ["sql"])
    calls = []
    real = swap.run

    def run(conn, db, statements, script):
        calls.append(statements)
        if len(calls) == 3:  # schema and world in the scratch database, then the views
            raise Failed(script, statements[0], RuntimeError("no views today"))
        real(conn, db, statements, script)

    monkeypatch.setattr(swap, "run", run)
    with pytest.raises(DbError) as info:
        _load(other, "chain", t.url, replace=True)
    assert all(st.text.startswith("CREATE VIEW") for st in calls[2])
    assert "views are missing" in (info.value.hint or "") and "unchanged" not in (info.value.hint or "")
    assert "hasSku_Code" in [r[0] for r in _columns(t, "Sku")]  # the new tables are in
    assert "ComposedPose" not in t.tables()
    assert _scratch_databases(t) == []


def _scratch_databases(t: Target) -> list[str]:
    """MySQL: the scratch databases a --replace of ``t`` made, if any is left."""
    if t.dialect != "mysql":
        return []
    name = t.execute("SELECT DATABASE()")[0][0]
    return [r[0] for r in t.execute("SHOW DATABASES") if r[0] != name and r[0].startswith(name)]


def test_a_doc_change_keeps_the_schema_version(target: Target, cell, tmp_path):
    _load(cell, "chain", target.url)
    model = _copy_model(tmp_path)
    text = (model / "model.kdsl").read_text(encoding="utf-8")
    (model / "model.kdsl").write_text(text.replace('"A reserved word: ORDER BY."', '"Orders, in other words."'), encoding="utf-8")
    changed = compile_model(model, ["sql"])
    assert changed.files[f"sql/{target.dialect}/schema.sql"] != cell.files[f"sql/{target.dialect}/schema.sql"]
    assert not _load(changed, "chain", target.url).created


def test_tables_kdsl_did_not_make_are_never_touched(target: Target, cell):
    target.execute(f"CREATE TABLE {target.q('Order')} (id INTEGER PRIMARY KEY)")
    with pytest.raises(DbError) as info:
        _load(cell, "chain", target.url, replace=True)
    assert "not made by kdsl" in info.value.message and "Order" in info.value.message
    assert target.tables() == ["Order"]


def test_an_unfinished_schema_is_recognised(target: Target, cell):
    schema = cell.files[f"sql/{target.dialect}/schema.sql"]
    target.run_script(schema.split("-- The schema version, last")[0] + ("COMMIT;\n" if target.dialect != "mysql" else ""))
    with pytest.raises(DbError) as info:
        _load(cell, "chain", target.url)
    assert "unfinished kdsl schema" in info.value.message
    assert _load(cell, "chain", target.url, replace=True).created


def _columns(t: Target, table: str) -> list[tuple]:
    if t.dialect == "sqlite":
        return [(r[1],) for r in t.execute(f'PRAGMA table_info("{table}")')]
    where = "current_schema()" if t.dialect == "postgresql" else "DATABASE()"
    return t.execute(f"SELECT column_name FROM information_schema.columns WHERE table_schema = {where} AND table_name = '{table}'")


# ------------------------------------------------------------------ connection errors


@pytest.mark.parametrize(
    "url, message",
    [
        ("postgresql://postgres@127.0.0.1:1/test", "cannot reach the database server at 127.0.0.1:1"),
        ("mysql://root@127.0.0.1:1/test", "cannot reach the database server at 127.0.0.1:1"),
        ("not a url", "is not a database URL"),
        ("oracle://scott@db/orcl", "cannot load into a 'oracle' database"),
        ("postgresql+nosuchdriver://u@h/d", "no database driver"),
    ],
)
def test_unreachable_servers_and_bad_urls(cell, url, message):
    with pytest.raises(DbError) as info:
        _load(cell, "chain", url)
    assert message in info.value.message
    assert info.value.hint


def test_sqlite_file_in_a_missing_folder(cell, tmp_path):
    with pytest.raises(DbError) as info:
        _load(cell, "chain", f"sqlite:///{tmp_path}/no/such/folder/world.sqlite")
    assert "cannot open the SQLite database" in info.value.message


def test_wrong_postgresql_credentials(cell, postgres_url):
    from sqlalchemy.engine import make_url

    url = make_url(postgres_url).set(username="kdsl_no_such_role", password="pw").render_as_string(hide_password=False)
    with pytest.raises(DbError) as info:
        _load(cell, "chain", url)
    assert "refused the login of user 'kdsl_no_such_role'" in info.value.message
    assert "pw@" not in info.value.message


def test_wrong_mariadb_credentials(cell, mysql_url):
    from sqlalchemy.engine import make_url

    url = make_url(mysql_url).set(username="kdsl_no_such_user", password="wrong").render_as_string(hide_password=False)
    with pytest.raises(DbError) as info:
        _load(cell, "chain", url)
    assert "refused the login of user 'kdsl_no_such_user'" in info.value.message
    assert "wrong" not in info.value.message


@pytest.mark.parametrize("service", ["postgres_url", "mysql_url"])
def test_missing_database(cell, service, request):
    from sqlalchemy.engine import make_url

    url = make_url(request.getfixturevalue(service)).set(database="kdsl_no_such_database")
    with pytest.raises(DbError) as info:
        _load(cell, "chain", url.render_as_string(hide_password=False))
    assert "'kdsl_no_such_database' does not exist" in info.value.message
