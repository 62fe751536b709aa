"""``kdsl check``, cross-artifact: one target fed a model without one element is caught, at that element.

The kitting model is built in memory once; each test then replaces one target's files with
the files its emitter writes for the same model less one action, class, predicate, function,
attribute or scenario (or monkeypatches one emitter), and runs the consistency checks on the
mixed build. The readers are the independent tools (kdsl/consistency/read_*.py); the oracle
is the model element removed: the finding must be a KD301 at exactly its source span.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from kdsl import ir
from kdsl.build import BuildResult, compile_model
from kdsl.consistency.artifacts import check_artifacts
from kdsl.diagnostics import Diagnostic, Diagnostics, render_all
from kdsl.emit.base import targets
from tests.conftest import KITTING, MODELS, ROOT
from tests.consistency_support import _own_cache, check_cache  # noqa: F401


@pytest.fixture(scope="module")
def kitting() -> BuildResult:
    result = compile_model(KITTING)
    assert result.ok, render_all(result.diagnostics.errors, result.sources)
    return result


def run(result: BuildResult, files: dict[str, str] | None = None) -> list[Diagnostic]:
    diags = Diagnostics()
    check_artifacts(result, diags, files=files, out=Path("generated"))
    return diags.sorted()


def shown(found: list[Diagnostic], result: BuildResult) -> str:
    return render_all(found, result.sources)


def with_target(result: BuildResult, target: str, model: ir.Model) -> dict[str, str]:
    """The build's files, with ``target``'s replaced by what its emitter writes for ``model``."""
    files = {p: t for p, t in result.files.items() if result.owners[p] != target}
    files.update(targets()[target].emit(model))
    return files


# ------------------------------------------------------------------ models less one element


def _uses_function(node: object, name: str) -> bool:
    if isinstance(node, ir.FTerm):
        return node.function == name
    if isinstance(node, (ir.Comparison, ir.BinOp)):
        return _uses_function(node.left, name) or _uses_function(node.right, name)
    if isinstance(node, ir.NumericEffect):
        return _uses_function(node.target, name) or _uses_function(node.value, name)
    if isinstance(node, ir.Neg):
        return _uses_function(node.arg, name)
    return False


def _uses(node: object, name: str) -> bool:
    return (isinstance(node, ir.Literal) and node.predicate == name) or _uses_function(node, name)


def without(model: ir.Model, kind: str, name: str) -> ir.Model:
    """``model`` less the named element — and, for a predicate or function, every use of it."""
    if kind == "class":
        return model.model_copy(update={"classes": tuple(c for c in model.classes if c.name != name)})
    if kind == "action":
        return model.model_copy(update={"actions": tuple(a for a in model.actions if a.name != name)})
    if kind == "scenario":
        return model.model_copy(update={"scenarios": tuple(s for s in model.scenarios if s.name != name)})
    group = "predicates" if kind == "predicate" else "functions"
    actions = tuple(
        a.model_copy(
            update={
                "preconditions": tuple(c for c in a.preconditions if not _uses(c, name)),
                "effects": tuple(e for e in a.effects if not _uses(e, name)),
                "failures": tuple(
                    f.model_copy(update={"detected_by": tuple(d for d in f.detected_by if d.predicate != name)})
                    for f in a.failures
                ),
            }
        )
        for a in model.actions
    )
    scenarios = tuple(
        s.model_copy(
            update={"init": tuple(c for c in s.init if not _uses(c, name)), "goal": tuple(c for c in s.goal if not _uses(c, name))}
        )
        for s in model.scenarios
    )
    return model.model_copy(
        update={group: tuple(x for x in getattr(model, group) if x.name != name), "actions": actions, "scenarios": scenarios}
    )


def element(model: ir.Model, kind: str, name: str) -> ir.Node:
    group = {"class": model.classes, "action": model.actions, "predicate": model.predicates,
             "function": model.functions, "scenario": model.scenarios}[kind]  # fmt: skip
    return next(x for x in group if x.name == name)


def findings(found: list[Diagnostic], code: str, span: ir.Span | None) -> list[str]:
    return [d.message for d in found if d.code == code and d.span == span]


# ------------------------------------------------------------------ the full build agrees with itself


def test_the_kitting_build_is_consistent(kitting: BuildResult) -> None:
    found = run(kitting)
    assert [d for d in found if d.is_error] == [], shown(found, kitting)


def test_the_inventories_hold_the_whole_model(kitting: BuildResult) -> None:
    diags = Diagnostics()
    inventories = check_artifacts(kitting, diags)
    model = kitting.model
    assert set(inventories) == {"pddl", "owl", "xsd", "sql", "crcl"}
    pddl, owl, xsd, sql, crcl = (inventories[t] for t in ("pddl", "owl", "xsd", "sql", "crcl"))
    assert set(pddl.of("action")) == {a.name for a in model.actions} == set(owl.of("soap-action"))
    assert set(pddl.of("predicate")) == {p.name for p in model.predicates} == set(owl.of("soap-predicate"))
    assert set(pddl.of("function")) == {f.name for f in model.functions} == set(owl.of("soap-function"))
    assert set(pddl.of("scenario")) == {s.name for s in model.scenarios} == set(owl.of("soap-problem"))
    assert {c.name + "Type" for c in model.classes} == set(xsd.of("complexType"))
    assert {c.name for c in model.classes} <= {t.split("/", 1)[1] for t in sql.of("table") if t.startswith("mysql/")}
    assert set(crcl.of("commands")) == {a.name for a in model.actions if a.commands} == set(sql.of("commands"))
    assert len(xsd.of("world")) == len(model.scenarios)


OTHER_MODELS = [
    MODELS / "kitting-yaml",
    *(ROOT / "tests" / "data" / area / "cell" for area in ("pddl", "owl", "xsd", "sql")),
    ROOT / "tests" / "data" / "crcl" / "good",
]


@pytest.mark.parametrize("model_dir", OTHER_MODELS, ids=[p.relative_to(ROOT).as_posix() for p in OTHER_MODELS])
def test_other_models_are_consistent_too(model_dir: Path) -> None:
    """Models of other shapes (no pose convention, no robot commands, no xml_root, YAML)."""
    result = compile_model(model_dir)
    assert result.ok, render_all(result.diagnostics.errors, result.sources)
    diags = Diagnostics()
    inventories = check_artifacts(result, diags)
    assert set(inventories) == {"pddl", "owl", "xsd", "sql", "crcl"}
    assert not diags.has_errors, render_all(diags.errors, result.sources)


# ------------------------------------------------------------------ one element missing from one target

CASES = [
    # (target, kind, name, the message for the element)
    ("pddl", "action", "put-part", "action 'put-part' is not an action of pddl/domain.pddl"),
    ("owl", "action", "put-part", "action 'put-part' is not a PDDL_Action of owl/soap.owl"),
    ("crcl", "action", "take-part", "action 'take-part' is not an action of the command table crcl/commands.csv"),
    ("pddl", "predicate", "robot-holds-part", "predicate 'robot-holds-part' is not a predicate of pddl/domain.pddl"),
    ("owl", "predicate", "robot-holds-part", "predicate 'robot-holds-part' is not a predicate of the PDDL_Domain in owl/soap.owl"),
    ("pddl", "function", "quantity-kit", "function 'quantity-kit' is not a function of pddl/domain.pddl"),
    ("owl", "function", "quantity-kit", "function 'quantity-kit' is not a function of the PDDL_Domain in owl/soap.owl"),
    ("owl", "class", "Human", "class 'Human' is not an OWL class of owl/kitting.owl"),
    ("xsd", "class", "Human", "class 'Human' is not a complex type of xsd/kitting.xsd"),
    ("sql", "class", "Human", "class 'Human' is not a table of sql/sqlite/schema.sql"),
    ("pddl", "scenario", "a2b1c1", "scenario 'a2b1c1' is not a PDDL problem (pddl/problem-a2b1c1.pddl)"),
    ("owl", "scenario", "a2b1c1", "scenario 'a2b1c1' is not an ontology (owl/a2b1c1-init.owl)"),
    ("xsd", "scenario", "a2b1c1", "scenario 'a2b1c1' is not an XML world document (xml/a2b1c1-world.xml)"),
    ("sql", "scenario", "a2b1c1", "scenario 'a2b1c1' is not a world script (sql/sqlite/a2b1c1-world.sql)"),
]


@pytest.mark.parametrize(("target", "kind", "name", "message"), CASES, ids=[f"{c[1]}-{c[0]}" for c in CASES])
def test_an_element_missing_from_one_target_is_caught(kitting: BuildResult, target: str, kind: str, name: str, message: str) -> None:
    model = kitting.model
    files = with_target(kitting, target, without(model, kind, name))
    found = run(kitting, files)
    span = element(model, kind, name).span
    assert span is not None
    at_element = findings(found, "KD301", span)
    assert message in at_element, shown(found, kitting)
    # every KD301 at the element is about this element; the other targets stay quiet
    assert all(f"{kind} '{name}'" in m for m in at_element), at_element
    words = {"xsd": ("xsd", "xml"), "crcl": ("crcl", "commandtemplate")}.get(target, (target,))
    assert not [d for d in found if d.code == "KD301" and d.span == span and not any(w in d.message.lower() for w in words)]


def test_a_class_missing_from_sql_is_missing_in_every_dialect(kitting: BuildResult) -> None:
    files = with_target(kitting, "sql", without(kitting.model, "class", "Human"))
    found = findings(run(kitting, files), "KD301", element(kitting.model, "class", "Human").span)
    assert {m.split(" of ", 1)[1] for m in found if "is not a table" in m} == {
        "sql/sqlite/schema.sql", "sql/postgresql/schema.sql", "sql/mysql/schema.sql"
    }  # fmt: skip


def test_an_action_missing_from_crcl_also_disagrees_with_the_sql_table(kitting: BuildResult) -> None:
    files = with_target(kitting, "crcl", without(kitting.model, "action", "take-part"))
    found = findings(run(kitting, files), "KD301", element(kitting.model, "action", "take-part").span)
    assert any("differ between crcl/commands.csv (0 rows) and the CommandTemplate table of sql/sqlite/schema.sql" in m for m in found), found


def test_an_attribute_missing_from_one_target_is_caught_at_the_attribute(kitting: BuildResult) -> None:
    model = kitting.model
    kit = element(model, "class", "Kit")
    finished = next(a for a in kit.attributes if a.name == "Finished")
    lacking = model.model_copy(
        update={"classes": tuple(c.model_copy(update={"attributes": tuple(a for a in c.attributes if a is not finished)}) if c is kit else c for c in model.classes)}
    )
    for target, message in (
        ("xsd", "attribute 'Kit.Finished' is not an element of KitType in xsd/kitting.xsd"),
        ("owl", "attribute 'Kit.Finished' is not a property of owl/kitting.owl"),
        ("sql", "attribute 'Kit.Finished' is not a column of table Kit in sql/sqlite/schema.sql"),
    ):
        found = run(kitting, with_target(kitting, target, lacking))
        assert message in findings(found, "KD301", finished.span), shown(found, kitting)


def test_a_different_arity_is_caught(kitting: BuildResult, monkeypatch: pytest.MonkeyPatch) -> None:
    model = kitting.model
    put_part = element(model, "action", "put-part")
    # put-part with its last parameter dropped from the PDDL only (and the conditions naming it)
    fewer = put_part.model_copy(
        update={
            "params": put_part.params[:-1],
            "preconditions": tuple(c for c in put_part.preconditions if "partstray" not in getattr(c, "args", ()) and not _uses_function(c, "quantity-kit")),
            "effects": tuple(e for e in put_part.effects if "partstray" not in getattr(e, "args", ()) and not _uses_function(e, "quantity-kit")),
        }
    )
    changed = model.model_copy(update={"actions": tuple(fewer if a is put_part else a for a in model.actions)})
    found = run(kitting, with_target(kitting, "pddl", changed))
    assert "the number of parameters of action 'put-part' is 5 in the model but 4 in pddl/domain.pddl" in findings(found, "KD301", put_part.span), shown(found, kitting)


# ------------------------------------------------------------------ something the model does not define


def test_an_element_the_model_does_not_define_is_caught_in_the_generated_file(kitting: BuildResult) -> None:
    model = kitting.model
    put_part = element(model, "action", "put-part")
    extra = model.model_copy(update={"actions": model.actions + (put_part.model_copy(update={"name": "put-part-twice"}),)})
    for target, message in (
        ("pddl", "pddl/domain.pddl has the PDDL action 'put-part-twice', which comes from nothing in the model"),
        ("owl", "owl/soap.owl has the PDDL_Action 'put-part-twice', which comes from nothing in the model"),
        ("crcl", "crcl/commands.csv has the action 'put-part-twice', which comes from nothing in the model"),
    ):
        files = with_target(kitting, target, extra)
        found = [d for d in run(kitting, files) if d.code == "KD301" and d.message == message]
        assert len(found) == 1, shown(run(kitting, files), kitting)
        span = found[0].span
        assert span is not None and span.file == f"generated/{message.split(' ')[0]}"
        line = files[message.split(" ")[0]].splitlines()[span.line - 1]
        assert "put-part-twice" in line[span.column - 1 :]


# ------------------------------------------------------------------ names one to one (KD304)


def test_a_namer_that_merges_two_names_is_caught(kitting: BuildResult, monkeypatch: pytest.MonkeyPatch) -> None:
    """The XSD namer made lossy (every class starting 'Part' → 'PartType'), in the emitter and the check."""
    import kdsl.consistency.expect_xsd as expect_xsd
    import kdsl.emit.xml_world as xml_world
    import kdsl.emit.xsd as xsd

    def lossy(name: str) -> str:
        return ("Part" if name.startswith("Part") else name) + "Type"

    for module in (expect_xsd, xml_world, xsd):
        monkeypatch.setattr(module, "type_name", lossy)
    files = with_target(kitting, "xsd", kitting.model)
    found = run(kitting, files)
    model = kitting.model
    for name in ("PartRefAndPose", "PartsBin", "PartsTray", "PartsTrayWithParts"):
        messages = findings(found, "KD304", element(model, "class", name).span)
        assert any(f"class '{name}' and class 'Part' are both 'PartType' in the xsd output" in m for m in messages), shown(found, kitting)
    assert not findings(found, "KD304", element(model, "class", "Part").span)  # the first keeps its name


def test_a_name_the_target_reserves_is_caught(kitting: BuildResult, monkeypatch: pytest.MonkeyPatch) -> None:
    """The OWL predicate-class namer made to give a SOAP vocabulary term."""
    import kdsl.consistency.expect_owl as expect_owl

    monkeypatch.setattr(expect_owl, "predicate_class", lambda name: "PDDL_Action" if name == "robot-empty" else name)
    found = run(kitting)
    span = element(kitting.model, "predicate", "robot-empty").span
    assert "predicate 'robot-empty' would be 'PDDL_Action' in the owl output, which is the SOAP vocabulary term 'PDDL_Action'" in findings(found, "KD304", span)


# ------------------------------------------------------------------ partial builds


def test_a_partial_build_checks_only_the_targets_built(tmp_path: Path) -> None:
    result = compile_model(KITTING, ["pddl", "crcl"])
    assert result.ok
    diags = Diagnostics()
    inventories = check_artifacts(result, diags)
    assert set(inventories) == {"pddl", "crcl"}
    assert not diags.has_errors, render_all(diags.errors, result.sources)


def test_a_target_not_built_needs_none_of_its_readers() -> None:
    """In a fresh process: checking a PDDL-only build imports no OWL, XML or SQL reader."""
    code = (
        "import sys; from pathlib import Path; from kdsl.build import compile_model; "
        "from kdsl.consistency.artifacts import check_artifacts; from kdsl.diagnostics import Diagnostics; "
        f"r = compile_model(Path({str(KITTING)!r}), ['pddl']); d = Diagnostics(); check_artifacts(r, d); "
        "assert not d.has_errors; "
        "print(sorted(m for m in sys.modules if m.startswith(('kdsl.consistency.read_', 'kdsl.consistency.expect_')) or m == 'owlready2'))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, env={**os.environ, "KDSL_JOBS": "1"})
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "['kdsl.consistency.expect_pddl', 'kdsl.consistency.read_pddl', 'kdsl.consistency.read_up']"
