"""``kdsl check``, the readers: a generated file its independent tool refuses is a KD303 at the model source.

Each test breaks one file of the in-memory kitting build the way a faulty emitter would, then
checks that the tool's own message comes through, with the generated file's line, anchored at
the model element the text came from. Also: the cache (an unchanged file is not read again),
the fast unified-planning environment (it reads exactly what the ordinary one reads), and
HermiT behind --reason.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kdsl import ir
from kdsl.build import BuildResult, compile_model
from kdsl.consistency import cache
from kdsl.consistency.artifacts import check_artifacts
from kdsl.consistency.read_owl import read_owl
from kdsl.consistency.read_pddl import read_pddl
from kdsl.consistency.read_up import parse_up
from kdsl.consistency.read_sql import read_sql, statements
from kdsl.consistency.read_xsd import read_xsd
from kdsl.consistency.worlds import instances
from kdsl.diagnostics import Diagnostic, Diagnostics, render_all
from tests.conftest import KITTING
from tests.consistency_support import _own_cache, built_kitting, cell, check_cache, kdsl  # noqa: F401


@pytest.fixture(scope="module")
def kitting() -> BuildResult:
    result = compile_model(KITTING)
    assert result.ok, render_all(result.diagnostics.errors, result.sources)
    return result


def broken(result: BuildResult, rel: str, old: str, new: str) -> dict[str, str]:
    files = dict(result.files)
    assert old in files[rel], f"{old!r} not in {rel}"
    files[rel] = files[rel].replace(old, new, 1)
    return files


def run(result: BuildResult, files: dict[str, str], reason: bool = False) -> list[Diagnostic]:
    diags = Diagnostics()
    check_artifacts(result, diags, reason=reason, files=files)
    return diags.sorted()


def reloads(found: list[Diagnostic]) -> list[Diagnostic]:
    return [d for d in found if d.code == "KD303"]


def line_of(text: str, needle: str) -> int:
    return text[: text.index(needle)].count("\n") + 1


def named(model: ir.Model, group: str, name: str) -> ir.Node:
    return next(x for x in getattr(model, group) if x.name == name)


# ------------------------------------------------------------------ each tool's refusal


def test_a_pddl_syntax_error_points_at_its_action(kitting: BuildResult) -> None:
    files = broken(kitting, "pddl/domain.pddl", "(:action put-part", "(:action put-part (")
    found = reloads(run(kitting, files))
    line = line_of(files["pddl/domain.pddl"], "(:action put-part")
    span = named(kitting.model, "actions", "put-part").span
    mine = [d for d in found if d.span == span]
    assert mine and all(d.is_error for d in mine), render_all(found, kitting.sources)
    assert any(re.match(rf"pddl/domain\.pddl:{line}:\d+ \(from action 'put-part'\) does not reload in pddl: Unexpected token", d.message) for d in mine), [d.message for d in mine]


def test_what_only_unified_planning_refuses_is_caught(kitting: BuildResult) -> None:
    # NIST's domain declares :derived-predicates; the pddl package reads it, unified-planning does not
    files = broken(kitting, "pddl/domain.pddl", ":strips", ":strips :derived-predicates")
    found = reloads(run(kitting, files))
    assert [d.message.split(" does not reload in ")[1].split(":")[0] for d in found] == ["unified-planning"], render_all(found, kitting.sources)
    assert found[0].span == kitting.model.ontology.span


def test_a_negative_initial_value_is_a_warning_for_the_strict_reader(kitting: BuildResult) -> None:
    rel = "pddl/problem-a2b1c1.pddl"
    files = broken(kitting, rel, "(= (capacity-kit kit_a2b1c1 part_a_tray) 2)", "(= (capacity-kit kit_a2b1c1 part_a_tray) -2)")
    model = kitting.model
    a2b1c1 = named(model, "scenarios", "a2b1c1")
    init = tuple(
        c.model_copy(update={"right": ir.Number(value=-2)}) if isinstance(c, ir.Comparison) and c.left.function == "capacity-kit" and c.left.args[1] == "part_a_tray" else c
        for c in a2b1c1.init
    )
    changed = model.model_copy(update={"scenarios": tuple(s.model_copy(update={"init": init}) if s is a2b1c1 else s for s in model.scenarios)})
    result = BuildResult(changed, Diagnostics(), kitting.sources, kitting.files, kitting.owners, kitting.model_files)
    found = reloads(run(result, files))
    assert found and all(not d.is_error for d in found), render_all(found, kitting.sources)
    assert "negative initial value" in found[0].message and found[0].span == a2b1c1.span


def test_an_invalid_xml_value_points_at_its_world_instance(kitting: BuildResult) -> None:
    rel = "xml/a2b1c1-world.xml"
    files = broken(kitting, rel, "<X>8.5</X>", "<X>eight</X>")
    found = reloads(run(kitting, files))
    point = next(i for i in instances(named(kitting.model, "scenarios", "a2b1c1")) if i.name == "changing_station_point")
    x = next(slot for slot in point.slots if slot.attribute == "X")
    line = line_of(files[rel], "<X>eight</X>")
    assert [d.span for d in found] == [x.span], render_all(found, kitting.sources)
    assert found[0].message.startswith(f"{rel}:{line} (from world instance 'changing_station_point' of scenario 'a2b1c1') does not reload in xmlschema:")
    assert "'eight'" in found[0].message and "/KittingWorkstation/" in found[0].message


def test_a_schema_that_does_not_load_skips_its_worlds(kitting: BuildResult) -> None:
    files = broken(kitting, "xsd/kitting.xsd", "<xs:complexType", "<xs:complexTyp")
    found = run(kitting, files)
    assert [d.message.split(" ")[0].split(":")[0] for d in reloads(found)] == ["xsd/kitting.xsd"], render_all(found, kitting.sources)
    assert not [d for d in found if d.code == "KD301" and "xsd" in d.message], "no expectation is checked against a schema that failed"


def test_a_failing_sql_insert_points_at_its_world_instance(kitting: BuildResult) -> None:
    rel = "sql/sqlite/a2b1c1-world.sql"
    files = broken(kitting, rel, 'INSERT INTO "Robot" ("_NAME"', 'INSERT INTO "Robot" ("_NAME", "nope"')
    found = reloads(run(kitting, files))
    robot = next(i for i in instances(named(kitting.model, "scenarios", "a2b1c1")) if i.name == "robot_1")
    line = line_of(files[rel], 'INSERT INTO "Robot" ("_NAME", "nope"')
    assert [(d.span, d.message.split(" (from")[0]) for d in found] == [(robot.span, f"{rel}:{line}")], render_all(found, kitting.sources)
    assert "table Robot has no column named nope" in found[0].message


def test_a_failing_sql_schema_statement_points_at_its_class(kitting: BuildResult) -> None:
    rel = "sql/sqlite/schema.sql"
    files = broken(kitting, rel, 'CREATE TABLE "Robot" (', 'CREATE TABLE "Robot" (\n    "_NAME" TEXT,')
    found = reloads(run(kitting, files))
    assert [d.span for d in found] == [named(kitting.model, "classes", "Robot").span], render_all(found, kitting.sources)
    assert "duplicate column name: _NAME" in found[0].message


def test_a_dangling_sql_reference_is_caught(kitting: BuildResult) -> None:
    rel = "sql/sqlite/a2b2c1-world.sql"
    text = kitting.files[rel]
    last_link = [line for line in text.splitlines() if line.startswith('INSERT INTO "hasPartsTrayWithParts_Part"')][-1]
    files = broken(kitting, rel, last_link, last_link.replace("');", "_gone');"))
    found = reloads(run(kitting, files))
    assert len(found) == 1 and "FOREIGN KEY constraint failed" in found[0].message, render_all(found, kitting.sources)


def test_an_owl_file_that_does_not_parse_is_one_finding(kitting: BuildResult) -> None:
    files = broken(kitting, "owl/soap.owl", "</rdf:RDF>", "<unclosed")
    found = reloads(run(kitting, files))
    # the scenario ontologies import soap.owl: not loaded, not reported again
    assert [d.message.split(":")[0] for d in found] == ["owl/soap.owl"], render_all(found, kitting.sources)
    assert "owlready2" in found[0].message and found[0].span == kitting.model.ontology.span


def test_a_bad_command_row_points_at_its_action(kitting: BuildResult) -> None:
    files = broken(kitting, "crcl/commands.csv", "take-part,3,", "take-part,three,")
    found = reloads(run(kitting, files))
    assert any(d.span == named(kitting.model, "actions", "take-part").span and "step 'three' is not an integer" in d.message for d in found), render_all(found, kitting.sources)


# ------------------------------------------------------------------ the readers' own behaviour


def test_sql_statements_keep_their_lines() -> None:
    script = "-- a comment\nCREATE TABLE t (\n  a TEXT\n);\n\nINSERT INTO t VALUES ('x;\ny');\nINSERT INTO t VALUES ('z');\n"
    assert [(line, s.split()[0]) for line, s in statements(script)] == [(2, "CREATE"), (6, "INSERT"), (8, "INSERT")]


def test_unified_planning_reads_the_same_with_the_fast_environment(kitting: BuildResult) -> None:
    from unified_planning.io import PDDLReader

    domain = kitting.files["pddl/domain.pddl"]
    problem = kitting.files["pddl/problem-a4b4c2.pddl"]
    fast = parse_up(domain, problem)
    ordinary = PDDLReader().parse_problem_string(domain, problem)
    assert str(fast) == str(ordinary)


def test_an_unchanged_file_is_not_read_again(kitting: BuildResult, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("KDSL_CACHE_DIR", str(tmp_path))
    sql = {p: t for p, t in kitting.files.items() if p.startswith("sql/")}
    first = read_sql(sql)
    assert list((tmp_path / "consistency").glob("*.json"))

    def no_reading(*args, **kwargs):
        raise AssertionError("read again")

    import kdsl.consistency.read_sql as read_sql_module

    monkeypatch.setattr(read_sql_module, "_schema", no_reading)
    monkeypatch.setattr(read_sql_module, "_world", no_reading)
    assert read_sql(sql).to_json() == first.to_json()
    changed = dict(sql)
    changed["sql/sqlite/a2b1c1-world.sql"] += "\n"
    with pytest.raises(AssertionError, match="read again"):
        read_sql(changed)
    monkeypatch.setenv("KDSL_NO_CACHE", "1")
    with pytest.raises(AssertionError, match="read again"):
        read_sql(sql)


def test_a_cache_that_cannot_be_written_is_no_error(kitting: BuildResult, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder", encoding="utf-8")
    monkeypatch.setenv("KDSL_CACHE_DIR", str(blocker))
    xsd = {p: t for p, t in kitting.files.items() if p.startswith(("xsd/", "xml/"))}
    assert not read_xsd(xsd).failures
    assert cache.cache_dir() == blocker / "consistency"


def test_the_pddl_reader_keeps_the_case_of_names(kitting: BuildResult) -> None:
    inv = read_pddl({p: t for p, t in kitting.files.items() if p.startswith("pddl/")})
    assert "EndEffector" in inv.of("type") and "put-part" in inv.of("action")
    assert inv.get("object", "a2b1c1/kit_a2b1c1") == "Kit"


# ------------------------------------------------------------------ HermiT, with --reason only


@pytest.mark.java
def test_reason_runs_hermit_on_the_ontologies(cell: Path, java: str) -> None:
    code, output = kdsl("check", cell, "--reason")
    assert code == 0, output


@pytest.mark.java
def test_hermit_finds_an_inconsistent_ontology(kitting: BuildResult, java: str) -> None:
    owl = {p: t for p, t in kitting.files.items() if p.startswith("owl/")}
    rel = "owl/a2b1c1-init.owl"
    # the world's robot made a Part as well: Robot and Part are disjoint (single inheritance)
    text = owl[rel]
    at = text.index('rdf:about="&scenario;robot_1"')
    close = text.index(">", at) + 1
    owl[rel] = text[:close] + '\n        <rdf:type rdf:resource="&kitting;Part"/>' + text[close:]
    assert not read_owl(owl).failures, "owlready2 alone loads it"
    inv = read_owl(owl, reason=True)
    assert [f.tool for f in inv.failures] == ["HermiT"] and "inconsistent" in inv.failures[0].message


# ------------------------------------------------------------------ side by side


def test_the_readers_give_the_same_findings_in_one_process_or_several(kitting: BuildResult, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    files = broken(kitting, "xml/a2b1c1-world.xml", "<X>8.5</X>", "<X>eight</X>")
    files = broken(kitting, "crcl/commands.csv", "take-part,3,", "take-part,three,") | {"xml/a2b1c1-world.xml": files["xml/a2b1c1-world.xml"]}
    seen = []
    for jobs in ("1", "2"):
        monkeypatch.setenv("KDSL_JOBS", jobs)
        monkeypatch.setenv("KDSL_CACHE_DIR", str(tmp_path / jobs))  # each reads everything itself
        diags = Diagnostics()
        inventories = check_artifacts(kitting, diags, files=files)
        seen.append(([d.to_json() for d in diags], {t: inv.to_json() for t, inv in inventories.items()}))
    assert seen[0] == seen[1]
    assert len([d for d in seen[0][0] if d["code"] == "KD303"]) == 2


def test_a_pddl_comment_change_is_not_read_again(kitting: BuildResult, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """The PDDL readers skip comments: a documentation edit (a comment in PDDL) keeps their readings."""
    import kdsl.consistency.read_pddl as read_pddl_module
    import kdsl.consistency.read_up as read_up_module

    monkeypatch.setenv("KDSL_CACHE_DIR", str(tmp_path))
    pddl = {p: t for p, t in kitting.files.items() if p.startswith("pddl/")}
    first = read_pddl(pddl)

    def no_reading(*args, **kwargs):
        raise AssertionError("read again")

    for module, name in ((read_pddl_module, "_domain"), (read_pddl_module, "_problem"), (read_up_module, "_unified_planning")):
        monkeypatch.setattr(module, name, no_reading)
    commented = dict(pddl)
    commented["pddl/domain.pddl"] = commented["pddl/domain.pddl"].replace("; The Robot robot", "; Now the Robot robot", 1)
    assert commented != pddl
    assert read_pddl(commented).to_json() == first.to_json()
    changed = dict(pddl)
    changed["pddl/domain.pddl"] = changed["pddl/domain.pddl"].replace("(:action put-part", "(:action put-parts", 1)
    with pytest.raises(AssertionError, match="read again"):
        read_pddl(changed)


def test_the_pddl_package_reads_the_same_with_its_grammar_reused(kitting: BuildResult) -> None:
    from pddl.parser.domain import DomainParser
    from pddl.parser.problem import ProblemParser

    from kdsl.consistency.read_pddl import parse

    domain = kitting.files["pddl/domain.pddl"]
    assert parse("domain", domain) == DomainParser()(domain)
    for rel in ("pddl/problem-a2b1c1.pddl", "pddl/problem-a4b4c2.pddl", "pddl/problem-a2b1c1.pddl"):
        mine, theirs = parse("problem", kitting.files[rel]), ProblemParser()(kitting.files[rel])
        assert mine == theirs and str(mine) == str(theirs) and mine.objects == theirs.objects
