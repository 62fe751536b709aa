"""The kitting schema against NIST's: ``PDDLplans/kittingInstances.owlCreateTable.sql`` (2013).

NIST's script was generated from the 2013 ontology for MySQL. kdsl's SQLite schema is read
back by SQLite itself; NIST's is parsed from its text. Where both have a table or a column,
they must agree: the same tables, the same types, NOT NULL where NIST has it, foreign keys to
the same tables. docs/sql.md explains the columns whose names differ.
"""

from __future__ import annotations

import re
import sqlite3

import pytest

from kdsl.build import compile_model
from tests.conftest import KITTING, NIST_2013

NIST_SQL = NIST_2013 / "PDDLplans" / "kittingInstances.owlCreateTable.sql"
TYPE_FAMILY = {"DOUBLE": "REAL", "INTEGER": "INTEGER", "INT": "INTEGER", "VARCHAR": "TEXT", "BOOLEAN": "INTEGER"}


@pytest.fixture(scope="module")
def nist(reference):
    text = NIST_SQL.read_text(encoding="utf-8")
    tables: dict[str, dict[str, tuple[str, bool]]] = {}
    for m in re.finditer(r"CREATE TABLE (\w+)\((.*?)\)(?:ENGINE=InnoDB)?;", text, re.S):
        cols = {}
        for line in m.group(2).splitlines():
            c = re.match(r"(ha[sd]\w+|is\w+) (\w+)(?:\(\d+\))?( NOT NULL)?", line.strip())
            if c:
                cols[c.group(1)] = (TYPE_FAMILY[c.group(2).upper()], bool(c.group(3)))
        tables[m.group(1)] = cols
    fks = {
        (m.group(1), m.group(2)): m.group(3)
        for m in re.finditer(r"ALTER TABLE (\w+)\s+ADD (\w+) VARCHAR\(255\),\s+ADD CONSTRAINT \w+\s+"
                             r"FOREIGN KEY\(\w+\) REFERENCES (\w+)\(_NAME\);", text)
    }  # fmt: skip
    return tables, fks


@pytest.fixture(scope="module")
def ours():
    result = compile_model(KITTING, ["sql"])
    assert result.ok
    con = sqlite3.connect(":memory:")
    con.executescript(result.files["sql/sqlite/schema.sql"])
    names = [r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
    cols = {(t, r[1]): (r[2], bool(r[3])) for t in names for r in con.execute(f'PRAGMA table_info("{t}")')}
    fks = {(t, r[3]): r[2] for t in names for r in con.execute(f'PRAGMA foreign_key_list("{t}")')}
    return set(names), cols, fks


def test_every_nist_class_table_exists(nist, ours):
    nist_tables, _ = nist
    names, _, _ = ours
    class_tables = {t for t in nist_tables if not t.startswith("has")}
    assert len(class_tables) == 40
    assert class_tables <= names
    # kdsl has the three classes of kitting.xsd that NIST's ontology script lacks
    kdsl_classes = {c.name for c in compile_model(KITTING, ["sql"]).model.classes}
    assert kdsl_classes - class_tables == {"CylindricalShape", "Human", "Slot"}


def test_shared_columns_agree(nist, ours):
    nist_tables, _ = nist
    _, cols, _ = ours
    shared = 0
    for table, nist_cols in nist_tables.items():
        for name, (family, not_null) in nist_cols.items():
            if (table, name) not in cols:
                continue
            shared += 1
            sql_type, ours_not_null = cols[(table, name)]
            assert sql_type == family, (table, name)
            assert ours_not_null or not not_null, f"{table}.{name} is NOT NULL in NIST's schema"
    assert shared >= 25


def test_shared_foreign_keys_name_the_same_tables(nist, ours):
    _, nist_fks = nist
    _, _, fks = ours
    shared = {k: v for k, v in nist_fks.items() if k in fks}
    assert len(shared) >= 25, sorted(set(nist_fks) - set(fks))
    for key, target in shared.items():
        assert fks[key] == target, key
