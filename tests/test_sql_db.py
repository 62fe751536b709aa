"""The generated SQL on real databases: SQLite, PostgreSQL and MariaDB (servers required in CI).

The scripts run through each driver's own multi-statement execution; the databases are the
oracle: they must accept the DDL and every scenario's world, refuse dangling references,
values outside restrictions and enumerations, and missing required values, keep awkward
names and strings intact, and compute the same poses as numpy does from the model.
"""

from __future__ import annotations

from decimal import Decimal

import numpy as np
import pytest

from kdsl import ir
from tests.conftest import KITTING
from tests.sql_support import (  # noqa: F401  (fixtures)
    CELL,
    Target,
    composed_poses,
    mysql_target,
    postgresql_target,
    sql_build,
    sqlite_target,
    target,
    world_instances,
)


@pytest.fixture(scope="module")
def cell():
    return sql_build(CELL)


@pytest.fixture(scope="module")
def kitting():
    return sql_build(KITTING)


def _load(t: Target, build, scenario: str) -> None:
    t.run_script(build.files[f"sql/{t.dialect}/schema.sql"])
    t.run_script(build.files[f"sql/{t.dialect}/{scenario}-world.sql"])


def _scenario(build, name: str) -> ir.Scenario:
    return next(s for s in build.model.scenarios if s.name == name)


def _class_counts(build, scenario: ir.Scenario) -> dict[str, int]:
    """Objects per table by the model: each instance counts in its class and every ancestor."""
    parents = {c.name: c.parent for c in build.model.classes}
    counts: dict[str, int] = {}
    for inst in world_instances(scenario).values():
        c: str | None = inst.cls
        while c is not None:
            counts[c] = counts.get(c, 0) + 1
            c = parents.get(c)
    return counts


def _check_counts(t: Target, build, scenario: str) -> None:
    for cls, n in _class_counts(build, _scenario(build, scenario)).items():
        assert t.execute(f"SELECT COUNT(*) FROM {t.q(cls)}") == [(n,)], cls


def _check_poses(t: Target, build, scenario: str) -> dict[str, tuple]:
    expected = composed_poses(_scenario(build, scenario))
    rows = t.execute(
        f"SELECT {', '.join(t.q(c) for c in ('name', 'x', 'y', 'z', 'vxx', 'vxy', 'vxz', 'vzx', 'vzy', 'vzz'))} "
        f"FROM {t.q('ComposedPose')}"
    )
    got = {r[0]: tuple(float(v) for v in r[1:]) for r in rows}
    assert sorted(got) == sorted(expected)
    for name, m in expected.items():
        want = (*m[:3, 3], *m[:3, 0], *m[:3, 2])
        np.testing.assert_allclose(got[name], want, atol=1e-9, err_msg=name)
    return got


# ------------------------------------------------------------------ every scenario loads


def test_cell_schema_and_every_world_load(target: Target, cell):
    t = target
    t.run_script(cell.files[f"sql/{t.dialect}/schema.sql"])
    for s in cell.model.scenarios:
        t.run_script(cell.files[f"sql/{t.dialect}/{s.name}-world.sql"])
        _check_counts(t, cell, s.name)
        assert t.execute(f"SELECT {t.q('scenario')} FROM {t.q('_kdsl_world')}") == [(s.name,)]


def test_kitting_schema_and_every_world_load(target: Target, kitting):
    t = target
    t.run_script(kitting.files[f"sql/{t.dialect}/schema.sql"])
    assert kitting.model.scenarios
    for s in kitting.model.scenarios:
        t.run_script(kitting.files[f"sql/{t.dialect}/{s.name}-world.sql"])
        _check_counts(t, kitting, s.name)


# ------------------------------------------------------------------ poses


def test_composed_poses_equal_numpy_on_cell(target: Target, cell):
    _load(target, cell, "chain")
    got = _check_poses(target, cell, "chain")
    assert {"station", "table_1", "order_1", "gripper_1", "thing_1", "lost"} <= set(got)


@pytest.mark.parametrize("scenario", ["a2b1c1", "a4b3c2d1"])
def test_composed_poses_equal_numpy_on_kitting(target: Target, kitting, scenario):
    _load(target, kitting, scenario)
    got = _check_poses(target, kitting, scenario)
    assert len(got) > 20


def test_direct_pose_is_the_local_pose(sqlite_target: Target, cell):
    t = sqlite_target
    _load(t, cell, "chain")
    rows = t.execute('SELECT "ref", "x", "y", "z", "vyx", "vyy", "vyz" FROM "DirectPose" WHERE "name" = \'order_1\'')
    # order_1: X axis (0, 0, 1), Z axis (-1, 0, 0): Y = Z x X = (0, 1, 0)
    assert rows == [("table_1", 0.25, 0.5, 0.1, 0.0, 1.0, 0.0)]


def test_same_poses_on_all_three_databases(sqlite_target, postgresql_target, mysql_target, cell):
    results = []
    for t in (sqlite_target, postgresql_target, mysql_target):
        _load(t, cell, "chain")
        results.append(_check_poses(t, cell, "chain"))
    for other in results[1:]:
        assert sorted(other) == sorted(results[0])
        for name in results[0]:
            np.testing.assert_allclose(other[name], results[0][name], atol=1e-12)


# ------------------------------------------------------------------ constraints are enforced


def test_dangling_reference_refused(target: Target, cell):
    t = target
    _load(t, cell, "chain")
    q = t.q
    t.refuses(f"UPDATE {q('Gripper')} SET {q('hasGripper_HeldObject')} = 'nobody'", "fk")
    t.refuses(f"UPDATE {q('PhysicalLocation')} SET {q('hasPhysicalLocation_RefObject')} = 'nowhere'", "fk")
    t.refuses(f"INSERT INTO {q('hasWorkstation_Sku')} VALUES ('station', 3, 'no_such_sku')", "fk")
    t.refuses(f"INSERT INTO {q('hasWorkstation_Sku')} VALUES ('nobody', 3, 'sku_a')", "fk")
    # class-table inheritance: a subclass row needs its parent's row
    t.refuses(f"INSERT INTO {q('Table')} ({q('_NAME')}, {q('hasTable_Height')}) VALUES ('ghost', 1)", "fk")
    # and a referenced row cannot go
    t.refuses(f"DELETE FROM {q('Sku')} WHERE {q('_NAME')} = 'sku_b'", "fk")
    # the world stays as loaded
    assert t.execute(f"SELECT {q('hasGripper_HeldObject')} FROM {q('Gripper')}") == [("thing_1",)]


def test_checks_and_not_null_refused(target: Target, cell):
    t = target
    _load(t, cell, "chain")
    q = t.q
    order = q("Order")
    for assignment, kind in (
        (f"{q('hasOrder_select')} = 'purple'", "check"),  # enumeration
        (f"{q('hasOrder_select')} = 'BLUE'", "check"),  # enumerations keep their case (MySQL: binary collation)
        (f"{q('hasOrder_Fill')} = 100.5", "check"),  # Percent <= 100
        (f"{q('hasOrder_Quantity')} = 0", "check"),  # positiveInteger
        (f"{q('hasOrder_group')} = NULL", "not_null"),  # required
    ):
        t.refuses(f"UPDATE {order} SET {assignment}", kind)
    t.refuses(f"UPDATE {q('Table')} SET {q('hasTable_Height')} = 0", "check")  # PositiveDecimal
    t.refuses(f"UPDATE {q('SolidObject')} SET {q('_CLASS')} = 'Sku'", "check")  # not a SolidObject class
    t.refuses(f"INSERT INTO {q('hasOrder_Items')} VALUES ('order_1', 4, 'sku_a')", "check")  # Items [0..3]
    t.refuses(f"INSERT INTO {q('DataThing')} ({q('_NAME')}, {q('_CLASS')}) VALUES ('sku_a', 'Sku')", "unique")
    if t.dialect == "sqlite":  # STRICT tables: a value of the wrong type is refused, not stored
        t.refuses(f"UPDATE {order} SET {q('hasOrder_Quantity')} = 'three'", "type")
        t.refuses(f"UPDATE {order} SET {q('hasOrder_Urgent')} = 2", "check")


def test_world_script_refuses_a_schema_of_another_version(target: Target, cell):
    t = target
    _load(t, cell, "chain")
    before = t.dump()
    other = cell.files[f"sql/{t.dialect}/empty-world.sql"]
    digest = cell.files[f"sql/{t.dialect}/schema.sql"].rsplit("VALUES ('", 1)[1][:64]
    assert digest in other
    with pytest.raises(t.integrity_errors):
        t.run_script(other.replace(digest, "0" * 64))
    t.execute("ROLLBACK")  # what the client does when it stops at the error and disconnects
    assert t.dump() == before


# ------------------------------------------------------------------ names and values survive


def test_reserved_words_mixed_case_and_strings_round_trip(target: Target, cell):
    t = target
    _load(t, cell, "chain")
    q = t.q
    insts = world_instances(_scenario(cell, "chain"))
    order = insts["order_1"]
    want = {s.attribute: s.value for s in order.slots}
    row = t.execute(
        f"SELECT {q('hasOrder_group')}, {q('hasOrder_select')}, {q('hasOrder_Quantity')}, {q('hasOrder_Fill')}, "
        f"{q('hasOrder_Urgent')} FROM {q('Order')} WHERE {q('_NAME')} = 'order_1'"
    )
    assert row == [(want["group"].value, want["select"].name, 3, 12.5, True)] or row == [
        (want["group"].value, want["select"].name, 3, 12.5, 1)
    ]
    skus = dict(t.execute(f"SELECT {q('_NAME')}, {q('hasSku_Description')} FROM {q('Sku')}"))
    for name in ("sku_a", "sku_b"):
        desc = next(s.value for s in insts[name].slots if s.attribute == "Description")
        assert skus[name] == desc.value
    assert "'" in skus["sku_a"] and "\\" in skus["sku_a"] and "\n" in skus["sku_b"]
    items = t.execute(f"SELECT {q('_VALUE')} FROM {q('hasOrder_Items')} ORDER BY {q('_POSITION')}")
    assert [r[0] for r in items] == ["sku_a", "sku_b", "sku_a"]
    notes = t.execute(f"SELECT {q('_VALUE')} FROM {q('hasOrder_Notes')} ORDER BY {q('_POSITION')}")
    assert [r[0] for r in notes] == [v.value for v in want["Notes"].items]
    assert notes[-1][0] == "tab\there  \nend  "  # a line break with blanks before it survives
    assert t.execute(f"SELECT {q('hasMixedCaseThing_camelCase')} FROM {q('MixedCaseThing')}") == [(-7,)]
    assert {"Order", "Table", "MixedCaseThing"} <= set(t.tables())


# ------------------------------------------------------------------ the lowering, read back by SQLite


def test_sqlite_reads_back_the_relational_scheme(sqlite_target: Target, kitting):
    """Every class a table keyed by _NAME; NOT NULL exactly for required single values;
    a foreign key for every class-typed single value; a link table for every many value."""
    t = sqlite_target
    t.run_script(kitting.files["sql/sqlite/schema.sql"])
    tables = set(t.tables())
    classes = {c.name: c for c in kitting.model.classes}
    for c in kitting.model.classes:
        info = {r[1]: r for r in t.execute(f"PRAGMA table_info(\"{c.name}\")")}
        assert info["_NAME"][5] == 1, c.name  # the primary key
        fks = {r[3]: r[2] for r in t.execute(f"PRAGMA foreign_key_list(\"{c.name}\")")}
        if c.parent:
            assert fks["_NAME"] == c.parent
        else:
            assert "_CLASS" in info
        for a in c.attributes:
            stem = a.name[:-4] if a.ref and a.name.endswith("Name") else a.name  # OWL property names
            col = f"has{c.name}_{stem}"
            if a.max is None or a.max > 1:
                assert col in tables and col not in info
                link = {r[3]: r[2] for r in t.execute(f"PRAGMA foreign_key_list(\"{col}\")")}
                assert link["_OWNER"] == c.name
                assert link.get("_VALUE") == (a.type if a.type in classes else None)
                continue
            assert info[col][3] == (1 if a.min >= 1 else 0), col  # notnull
            assert fks.get(col) == (a.type if a.type in classes else None), col


def test_decimal_values_keep_their_digits(sqlite_target: Target, kitting):
    t = sqlite_target
    _load(t, kitting, "a2b1c1")
    insts = world_instances(_scenario(kitting, "a2b1c1"))
    points = dict(((n, x) for n, x in t.execute('SELECT "_NAME", "hasPoint_X" FROM "Point"')))
    for name, x in points.items():
        want = next(s.value.value for s in insts[name].slots if s.attribute == "X")
        assert Decimal(repr(x)) == want or abs(float(want) - x) < 1e-12


def test_mysql_strings_survive_either_backslash_mode(mysql_target: Target, cell):
    t = mysql_target
    t.execute("SET SESSION sql_mode = CONCAT(@@sql_mode, ',NO_BACKSLASH_ESCAPES')")
    _load(t, cell, "chain")
    desc = next(s.value.value for s in world_instances(_scenario(cell, "chain"))["sku_a"].slots if s.attribute == "Description")
    assert "\\" in desc
    assert t.execute("SELECT `hasSku_Description` FROM `Sku` WHERE `_NAME` = 'sku_a'") == [(desc,)]
