"""The SQL target's text: golden files, byte-determinism, name checks, the statement splitter,
and the hook through which other stages add tables."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from decimal import Decimal
from pathlib import Path

import pytest

from kdsl.build import compile_model
from kdsl.emit.sql.dialects import DIALECTS, MYSQL, POSTGRESQL, SQLITE
from kdsl.emit.sql.statements import split
from kdsl.lower import relational
from kdsl.lower.relational import Check, Column, Table, table_provider
from tests.conftest import KITTING, ROOT, golden

CELL = ROOT / "tests" / "data" / "sql" / "cell"
GOLDEN = ROOT / "tests" / "data" / "sql" / "golden"


def _sql_files(model_dir: Path) -> dict[str, str]:
    result = compile_model(model_dir, ["sql"])
    assert result.ok, [d.message for d in result.diagnostics if d.is_error]
    return {p: t for p, t in result.files.items() if p.startswith("sql/")}


def _write(tmp_path: Path, text: str) -> Path:
    (tmp_path / "model.kdsl").write_text(textwrap.dedent(text).lstrip(), encoding="utf-8")
    return tmp_path


# ------------------------------------------------------------------ golden files


@pytest.mark.parametrize("dialect", sorted(DIALECTS))
def test_cell_output_matches_golden(dialect, update_golden):
    files = _sql_files(CELL)
    for name in ("schema.sql", "chain-world.sql"):
        golden(GOLDEN / dialect / name, files[f"sql/{dialect}/{name}"], update_golden)


def test_every_dialect_and_scenario_gets_its_files():
    files = _sql_files(KITTING)
    result = compile_model(KITTING, ["sql"])
    scenarios = [s.name for s in result.model.scenarios]
    expected = {f"sql/{d}/schema.sql" for d in DIALECTS} | {f"sql/{d}/{s}-world.sql" for d in DIALECTS for s in scenarios}
    assert set(files) == expected


# ------------------------------------------------------------------ determinism


_DUMP = "import json, sys; from pathlib import Path; from kdsl.build import compile_model; " \
    "r = compile_model(Path(sys.argv[1]), ['sql']); " \
    "print(json.dumps({p: t for p, t in r.files.items() if p.startswith('sql/')}, sort_keys=True))"  # fmt: skip


def _build_in_subprocess(model_dir: Path, seed: str) -> dict[str, str]:
    env = {**os.environ, "PYTHONHASHSEED": seed}
    out = subprocess.run([sys.executable, "-c", _DUMP, str(model_dir)], capture_output=True, text=True, env=env, cwd=ROOT, check=True)
    return json.loads(out.stdout)


@pytest.mark.parametrize("model_dir", [CELL, KITTING], ids=["cell", "kitting"])
def test_output_is_byte_deterministic(model_dir):
    a = _build_in_subprocess(model_dir, "1")
    b = _build_in_subprocess(model_dir, "4242")
    assert a.keys() == b.keys() and a
    for path in a:
        assert a[path] == b[path], path
    here = _sql_files(model_dir)
    assert here == a
    for text in a.values():
        assert "\r" not in text and text.endswith("\n") and not text.endswith("\n\n")


# ------------------------------------------------------------------ names SQL cannot keep apart


def _diagnostics(model_dir: Path):
    result = compile_model(model_dir, ["sql"])
    return [(d.code, d.span.line if d.span else None, d.span.column if d.span else None, d.message) for d in result.diagnostics if d.is_error]


def test_columns_differing_only_in_case(tmp_path):
    model = _write(
        tmp_path,
        """
        ontology T "t"
        class Thing
            size: decimal
            Size: decimal
            Other: ref Thing ?
            OtherName: ref Thing ?
        """,
    )
    found = _diagnostics(model)
    assert ("KD304", 4, 5, "the SQL columns 'hasThing_size' and 'hasThing_Size' of table 'Thing' differ only in case") in found
    assert ("KD304", 6, 5, "two attributes of Thing both become the SQL column 'hasThing_Other'") in found


def test_tables_differing_only_in_case_and_reserved_names(tmp_path):
    model = _write(
        tmp_path,
        """
        ontology T "t"
        class Order
        class ORDER
        class _kdsl_thing
        class Thing
            Part: Thing [0..*]
        class hasThing_Part
        class DirectPose
        """,
    )
    found = {(code, line, msg) for code, line, _col, msg in _diagnostics(model)}
    assert ("KD304", 3, "the SQL table of class ORDER ('ORDER') clashes with class Order ('Order')") in found
    assert ("KD304", 4, "the SQL table name '_kdsl_thing' is reserved for kdsl's own tables") in found
    assert ("KD304", 7, "the SQL table of class hasThing_Part ('hasThing_Part') clashes with Thing.Part ('hasThing_Part')") in found


def test_pose_view_names_are_reserved_only_with_poses(tmp_path):
    (tmp_path / "a").mkdir()
    plain = _write(tmp_path / "a", 'ontology T "t"\nclass DirectPose\n')
    assert _diagnostics(plain) == []  # no pose convention: no views, no clash
    (tmp_path / "b").mkdir()
    text = (CELL / "model.kdsl").read_text(encoding="utf-8").replace('import "scenarios.kdsl"\n', "")
    posed = _write(tmp_path / "b", text + "class ComposedPose\n")
    found = _diagnostics(posed)
    assert [f[0] for f in found] == ["KD304"] and "kdsl's own view 'ComposedPose'" in found[0][3]


def test_names_too_long_for_postgresql(tmp_path):
    long = "A" * 64
    model = _write(tmp_path, f'ontology T "t"\nclass {long}\nclass B\n    {"x" * 60}: decimal\n')
    found = {(code, line) for code, line, _c, _m in _diagnostics(model)}
    assert ("KD201", 2) in found and ("KD201", 4) in found


def test_long_constraint_names_are_shortened_deterministically():
    a = relational.constraint_name("fk", "T" * 40, "c" * 40)
    b = relational.constraint_name("fk", "T" * 40, "c" * 41)
    assert len(a) == len(b) == 63 and a != b
    assert relational.constraint_name("fk", "Part", "hasPart_SkuName") == "fk_Part_hasPart_SkuName"


# ------------------------------------------------------------------ dialects and statements


def test_literals_and_identifiers_per_dialect():
    assert SQLITE.ident('we"ird') == '"we""ird"' and MYSQL.ident("a`b") == "`a``b`"
    assert POSTGRESQL.string("O'Brien \\ x") == "'O''Brien \\ x'"
    assert MYSQL.string("O'Brien \\ x") == "_utf8mb4 X'4F27427269656E205C2078'"  # any backslash mode
    assert SQLITE.string("a\nb") == "CAST(X'610A62' AS TEXT)"
    assert POSTGRESQL.string("a\tb") == "convert_from(decode('610962', 'hex'), 'UTF8')"
    assert SQLITE.literal(Decimal("0.70")) == "0.7" and SQLITE.literal(Decimal("-1E+2")) == "-100"
    assert POSTGRESQL.literal(True) == "TRUE" and POSTGRESQL.literal(None) == "NULL"


@pytest.mark.parametrize(
    "dialect, script, expected",
    [
        (SQLITE, "SELECT 'a;b'; SELECT 2;", ["SELECT 'a;b'", "SELECT 2"]),
        (SQLITE, "-- c; c\nSELECT 1 -- x;\n;", ["SELECT 1"]),
        (SQLITE, "SELECT 'it''s; -- no'", ["SELECT 'it''s; -- no'"]),
        (SQLITE, 'INSERT INTO "a;""b" VALUES (1);', ['INSERT INTO "a;""b" VALUES (1)']),
        (MYSQL, "SELECT 'a\\';b'; SELECT `x;y`;", ["SELECT 'a\\';b'", "SELECT `x;y`"]),
        (POSTGRESQL, "SELECT 'a\\';b';", ["SELECT 'a\\'", "b';"]),  # no backslash escapes in standard SQL
    ],
)
def test_statement_splitter(dialect, script, expected):
    assert [s.text for s in split(script, dialect)] == expected


def test_splitter_reads_the_generated_scripts_like_the_databases():
    """Splitting every generated statement back gives statements with balanced quotes."""
    files = _sql_files(CELL)
    for path, text in files.items():
        dialect = DIALECTS[path.split("/")[1]]
        statements = split(text, dialect)
        assert statements[-1].text == "COMMIT" or dialect is MYSQL
        for s in statements:
            assert s.text.count(dialect.quote) % 2 == 0, (path, s.line)
            assert s.text.split(None, 1)[0] in {"PRAGMA", "BEGIN", "START", "COMMIT", "CREATE", "ALTER", "INSERT", "DELETE", "SET"}


# ------------------------------------------------------------------ the hook for other stages' tables


def test_a_table_provider_adds_a_table_with_rows(tmp_path):
    def provider(model):
        return [
            Table(
                "ZExtra",
                "extra",
                (Column("key", "name", False), Column("weight", "real"), Column("ok", "boolean", False)),
                ("key",),
                (Check("weight", bounds=((">", Decimal(0)),)),),
                doc="A test table.",
                rows=(("a", Decimal("1.5"), True), ("b's", None, False)),
            )
        ]

    table_provider(provider)
    try:
        files = _sql_files(CELL)
    finally:
        relational._PROVIDERS.remove(provider)
    pg = files["sql/postgresql/schema.sql"]
    assert 'CREATE TABLE "ZExtra" (' in pg and '"weight" DOUBLE PRECISION,' in pg
    assert 'CONSTRAINT "ck_ZExtra_weight" CHECK ("weight" > 0)' in pg
    assert """INSERT INTO "ZExtra" ("key", "weight", "ok") VALUES ('b''s', NULL, FALSE);""" in pg
    assert "CHECK (`ok` IN (0, 1))" not in files["sql/mysql/schema.sql"]
    assert 'CHECK ("ok" IN (0, 1))' in files["sql/sqlite/schema.sql"]
    assert "ZExtra" not in files["sql/postgresql/chain-world.sql"]  # model data, not world data
