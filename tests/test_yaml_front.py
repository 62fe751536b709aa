"""The YAML front end and the exporters: both spellings give equal IR, spans point into the YAML
file, bad YAML gives located KD011/KD012 diagnostics, and IR → YAML/DSL → IR round-trips.

Oracles: the DSL front end (an independent reader of the same model), PyYAML itself for what
the writer quotes, the YAML text searched directly for where spans must point, and the
committed hand-written fixtures in tests/data/yaml/.
"""

from __future__ import annotations

import os
import subprocess
import sys
from decimal import Decimal
from pathlib import Path

import pytest
import yaml

from kdsl import ir
from kdsl.commands.export import export_model
from kdsl.diagnostics import render_all
from kdsl.frontend.loader import load_model
from kdsl.frontend.yaml_layout import Scalar, plain_ok, scalar_text, wrapped
from kdsl.frontend.yaml_writer import model_to_yaml
from kdsl.syntax.parser import parse_fragment
from kdsl.syntax.printer import model_to_dsl
from tests.conftest import KITTING, MODELS, ROOT, golden

KITTING_YAML = MODELS / "kitting-yaml"
DATA = ROOT / "tests" / "data" / "yaml"
ALL = DATA / "all"
BAD = DATA / "bad"


# ------------------------------------------------------------------ helpers


def load_ok(path: Path) -> ir.Model:
    loaded = load_model(path)
    errors = [d for d in loaded.diagnostics if d.is_error]
    assert not errors, render_all(errors, loaded.sources)
    assert loaded.model is not None
    return loaded.model


def first_difference(a, b, where: str = "model") -> str | None:
    """Where two IR trees differ (spans ignored), for a readable failure message."""
    if type(a) is not type(b):
        return f"{where}: {type(a).__name__} != {type(b).__name__}"
    if isinstance(a, tuple):
        if len(a) != len(b):
            return f"{where}: {len(a)} items != {len(b)} items"
        for i, (x, y) in enumerate(zip(a, b)):
            found = first_difference(x, y, f"{where}[{i}]")
            if found:
                return found
        return None
    if isinstance(a, ir.Node):
        for f in type(a).model_fields:
            if f != "span":
                found = first_difference(getattr(a, f), getattr(b, f), f"{where}.{f}")
                if found:
                    return found
        return None
    return None if a == b else f"{where}: {a!r} != {b!r}"


def assert_same_ir(a: ir.Model, b: ir.Model) -> None:
    assert a == b, first_difference(a, b)


def nodes(n):
    """Every IR node under ``n``, depth first."""
    if isinstance(n, ir.Node):
        yield n
        for f in type(n).model_fields:
            if f != "span":
                yield from nodes(getattr(n, f))
    elif isinstance(n, tuple):
        for x in n:
            yield from nodes(x)


def where(text: str, needle: str, nth: int = 1) -> tuple[int, int]:
    """Line and column (from 1) of the ``nth`` occurrence of ``needle`` in ``text``."""
    at = -1
    for _ in range(nth):
        at = text.index(needle, at + 1)
    line = text.count("\n", 0, at) + 1
    return line, at - (text.rfind("\n", 0, at) + 1) + 1


# ------------------------------------------------------------------ equal IR


def test_kitting_dsl_and_yaml_twin_give_equal_ir() -> None:
    dsl, twin = load_ok(KITTING), load_ok(KITTING_YAML)
    assert len(dsl.classes) == 43 and len(dsl.predicates) == 33 and len(dsl.actions) == 10 and len(dsl.scenarios) == 7
    assert_same_ir(dsl, twin)


def test_every_construct_in_both_spellings_gives_equal_ir() -> None:
    dsl, hand = load_ok(ALL / "model.kdsl"), load_ok(ALL / "model.yaml")
    assert_same_ir(dsl, hand)


def test_the_small_model_uses_every_construct() -> None:
    """Every field of every IR node class takes a non-default value somewhere in tests/data/yaml/all."""
    model = load_ok(ALL / "model.yaml")
    used: dict[type, set[str]] = {}
    for n in nodes(model):
        for name, info in type(n).model_fields.items():
            value = getattr(n, name)
            default = None if info.is_required() else info.get_default()
            if name != "span" and value not in (default, "", ()):
                used.setdefault(type(n), set()).add(name)
    classes = [c for c in vars(ir).values() if isinstance(c, type) and issubclass(c, ir.Node) and c is not ir.Node]
    missing = {c.__name__: sorted(set(c.model_fields) - {"span"} - used.get(c, set())) for c in classes}
    assert {k: v for k, v in missing.items() if v} == {}
    ops = {type(n).__name__ + n.op for n in nodes(model) if hasattr(n, "op")}
    for op in ("<", "<=", "=", "!=", ">=", ">"):
        assert "Comparison" + op in ops
    for op in ("+", "-", "*", "/"):
        assert "BinOp" + op in ops
    assert {"NumericEffectincrease", "NumericEffectdecrease", "NumericEffectassign"} <= ops
    assert {"Bound>", "Bound>=", "Bound<", "Bound<="} <= ops


def test_yaml_scalars_are_read_from_their_text_not_yaml_1_1_typing() -> None:
    model = load_ok(ALL / "model.yaml")
    assert model.ontology.version == "1.10"  # not the float 1.1
    answer = next(t for t in model.types if t.name == "Answer")
    assert answer.values == ("yes", "no", "on", "off")  # not booleans
    robot = model.scenarios[0].world[0]
    slots = {s.attribute: s.value for s in robot.slots}
    assert slots["Weight"] == ir.Number(value=Decimal("0.70")) and str(slots["Weight"].value) == "0.70"
    assert slots["Answer"] == ir.Ref(name="no")
    assert slots["Enabled"] == ir.Bool(value=True)
    assert slots["name"] == ir.String(value="the robot")  # a quoted scalar is a text
    end_effector = slots["EndEffector"]
    assert dict((s.attribute, s.value) for s in end_effector.slots)["Weight"] == ir.Number(value=Decimal("1e3"))


# ------------------------------------------------------------------ spans


def test_spans_point_into_the_yaml_file() -> None:
    path = ALL / "model.yaml"
    text = path.read_text(encoding="utf-8")
    model = load_ok(path)

    def at(node, needle: str, nth: int = 1) -> None:
        assert node.span is not None and node.span.file.endswith("model.yaml")
        assert (node.span.line, node.span.column) == where(text, needle, nth), (node, needle)

    robot = next(c for c in model.classes if c.name == "Robot")
    at(robot, "Robot:\n")
    at(robot.attributes[1], "Weight: PositiveDecimal")
    action = model.actions[0]
    at(action, "put-part:")
    at(action.preconditions[2], "quantity-kit(kit, partstray) < capacity")
    comparison = action.preconditions[2]
    at(comparison.right, "capacity-kit(kit, partstray)\n")
    # inside a single-quoted command: the argument's position, shifted past the quote
    move = action.commands[0]
    at(move, "MoveTo(to: above")
    at(move.args[1], "straight: false")
    # a formula folded over two lines: the atom on the second line
    holds = model.predicates[0].definition
    over = next(n for n in nodes(holds) if isinstance(n, ir.Atom) and n.name == "Over")
    at(over, "Over(part, robot.EndEffector.Tool)")
    assert over.span.end_line == over.span.line and over.span.end_column == over.span.column + len("Over(part, robot.EndEffector.Tool)")
    # both objects of one 'a, b: Part' key
    scenario = model.scenarios[0]
    at(scenario.objects[1], "part_a_1, part_a_2")
    at(scenario.objects[2], "part_a_2: Part")
    # a number in a flow mapping, a nested instance (at its class), a slot (at its key)
    point = next(n for n in nodes(scenario.world[0]) if isinstance(n, ir.Instance) and n.cls == "Point")
    at(point, "Point, X: 0.5")
    at(point.slots[2].value, "-0.7")
    at(scenario.world[0].slots[0], "Weight: 0.70")
    at(model.settings[-1], "origin:")


def test_lines_are_counted_at_newlines_only(tmp_path: Path) -> None:
    """PyYAML also breaks lines at U+2028; spans count as the caret renderer does."""
    (tmp_path / "model.yaml").write_text('classes:\n  A: {doc: "x\u2028y"}\n  B: {is: A, abstrct: true}\n', encoding="utf-8")
    loaded = load_model(tmp_path)
    (d,) = loaded.diagnostics
    assert (d.code, d.span.line, d.span.column) == ("KD012", 3, 14)
    assert loaded.sources.line(d.span.file, 3).startswith("  B:")


def test_every_span_of_the_kitting_twin_points_at_its_own_text() -> None:
    """For each node that names something, the YAML text at its span starts with that name."""
    loaded = load_model(KITTING_YAML)
    checked = 0
    for n in nodes(loaded.model):
        expected = {
            ir.Class: "name", ir.Predicate: "name", ir.Action: "name", ir.Scenario: "name", ir.Relation: "name",
            ir.Attribute: "name", ir.Atom: "name", ir.Literal: "predicate", ir.FTerm: "function", ir.Ref: "name",
            ir.Slot: "attribute", ir.RobotCommand: "name", ir.ObjectDecl: "name", ir.Setting: "name",
        }.get(type(n))
        if expected is None:
            continue
        s = n.span
        assert s is not None and s.file.endswith(".yaml"), n
        line = loaded.sources.line(s.file, s.line)
        word = getattr(n, expected)
        shown = line[s.column - 1 :]
        if isinstance(n, ir.Literal) and n.negated:
            assert shown.startswith("not "), (s, line)
            continue
        assert shown.startswith(word), (s, line, word)
        checked += 1
    assert checked > 5000


# ------------------------------------------------------------------ bad input


BAD_FILES = sorted(BAD.glob("*.yaml"))


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.stem for p in BAD_FILES])
def test_bad_yaml_is_located(path: Path, update_golden: bool) -> None:
    """Each file's first line says the code and line:column of its first diagnostic."""
    _, code, position = path.read_text(encoding="utf-8").splitlines()[0].split()[1:4]
    loaded = load_model(path)
    diags = loaded.diagnostics.sorted()
    assert diags, "no diagnostic"
    first = diags[0]
    assert (first.code, f"{first.span.line}:{first.span.column}") == (code, position), render_all(diags, loaded.sources)
    golden(path.with_suffix(".out"), render_all(diags, loaded.sources) + "\n", update_golden)


@pytest.mark.parametrize(
    ("name", "data", "code", "line", "column"),
    [
        ("empty", b"", "KD013", 1, 1),
        ("comment-only", b"# nothing yet\n", "KD013", 1, 1),
        ("binary", b"\x00\x01\x02\xff junk", "KD006", 1, 1),
        ("not-utf8", b"classes:\n  R\xe9: {}\n", "KD006", 2, 4),
        ("control-character", b'classes:\n  A: {doc: "x\x01y"}\n', "KD011", 2, 14),
        ("deep-flow", b"settings:\n  a: " + b"[" * 3000 + b"]" * 3000 + b"\n", "KD011", 2, 1004),
    ],
)
def test_unreadable_yaml_files(tmp_path: Path, name: str, data: bytes, code: str, line: int, column: int) -> None:
    path = tmp_path / "model.yaml"
    path.write_bytes(data)
    diags = load_model(tmp_path).diagnostics.sorted()
    assert (diags[0].code, diags[0].span.line, diags[0].span.column) == (code, line, column)


def test_deeply_nested_instances_are_refused(tmp_path: Path) -> None:
    levels = 80
    lines = ["scenarios:", "  s:", "    world:", "      a:"]
    for i in range(levels):
        pad = "  " * (4 + i)
        lines += [f"{pad}class: C", f"{pad}In:"]
    lines.append("  " * (4 + levels) + "class: C")
    (tmp_path / "model.yaml").write_text("\n".join(lines) + "\n", encoding="utf-8")
    assert [d.code for d in load_model(tmp_path).diagnostics] == ["KD009"]


def test_deeply_nested_formulas_are_refused(tmp_path: Path) -> None:
    formula = "not " * 300 + "a(b)"
    (tmp_path / "model.yaml").write_text(f"relations:\n  R:\n    formula: {formula}\n", encoding="utf-8")
    diags = load_model(tmp_path).diagnostics.sorted()
    assert [(d.code, d.span.line) for d in diags] == [("KD009", 3)]


def test_several_problems_are_reported_in_one_run(tmp_path: Path) -> None:
    (tmp_path / "model.yaml").write_text(
        "clases: {}\nclasses:\n  Robot: {abstract: maybe}\nactions:\n  go:\n    requires: ['p(a,']\n", encoding="utf-8"
    )
    diags = load_model(tmp_path).diagnostics.sorted()
    assert [(d.code, d.span.line) for d in diags] == [("KD012", 1), ("KD012", 3), ("KD003", 6)]


def test_bad_yaml_on_the_command_line_exits_1_without_traceback(tmp_path: Path) -> None:
    (tmp_path / "model.yaml").write_text("classes:\n  Robot:\n    requires: []\n", encoding="utf-8")
    run = subprocess.run(
        [sys.executable, "-m", "kdsl", "export", "dsl", str(tmp_path), "--out", str(tmp_path / "out")],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert run.returncode == 1
    assert "error[KD012]: unknown key 'requires' in class 'Robot'" in run.stderr
    assert "model.yaml:3:5" in run.stderr and "Traceback" not in run.stderr


# ------------------------------------------------------------------ fragments


def test_parse_fragment_shifts_positions_and_errors() -> None:
    tree, error = parse_fragment("at(robot, here)", "condition", "f.yaml", 7, 12)
    assert error is None and (tree.meta.line, tree.meta.column, tree.meta.end_column) == (7, 12, 27)
    _, error = parse_fragment("at(robot here)", "condition", "f.yaml", 7, 12)
    assert (error.code, error.span.line, error.span.column) == ("KD002", 7, 21)
    _, error = parse_fragment("increase f(a) by", "effect", "f.yaml", 3, 5)
    assert (error.code, error.span.column) == ("KD003", 21)


# ------------------------------------------------------------------ writer and round trips


TRICKY = [
    "plain words", "key: value", "a #hash", "- dash", "-0.7", "yes", "no", "1.10", "1e3", "null", "~", "true",
    "it's", '"quoted"', "@at", "%percent", "`tick", "!bang", "*star", "&amp", "?query", "a, b", "[x]", "{y}",
    "tab\there", "new\nline", "trailing ", " leading", "double  space", "unicode ü ∑", "bell\x07", "back\\slash",
    "ends with:", "---", "...", "#comment", "x" * 150, ("long words " * 30).strip(), ("a: b " * 30).strip(),
]


@pytest.mark.parametrize("text", TRICKY)
def test_written_scalars_read_back_unchanged(text: str) -> None:
    for kind in ("text", "dsl", "string"):
        for flow in (False, True):
            shown = scalar_text(Scalar(text, kind), flow)
            doc = f"k: [{shown}]" if flow else f"k: {shown}"
            node = yaml.compose(doc, Loader=yaml.SafeLoader).value[0][1]
            value = node.value[0] if flow else node
            assert value.value == text, (kind, flow, shown)
            if kind == "string":
                assert value.style == '"'
        for kind in ("text", "dsl"):
            folded = wrapped(Scalar(text, kind), 3, 2)
            if folded is not None:
                assert len(folded) > 1 and all(len(line) <= 100 for line in folded[1:])
                assert yaml.safe_load("k: " + "\n".join(folded))["k"] == text


def test_plain_ok_is_conservative() -> None:
    for text in TRICKY:
        if plain_ok(text, False):
            assert yaml.compose(f"k: {text}", Loader=yaml.SafeLoader).value[0][1].value == text


@pytest.mark.parametrize("source", [KITTING, ALL / "model.kdsl"], ids=["kitting", "every-construct"])
def test_ir_to_yaml_to_ir(tmp_path: Path, source: Path) -> None:
    model = load_ok(source)
    (tmp_path / "model.yaml").write_text(model_to_yaml(model), encoding="utf-8")
    assert_same_ir(model, load_ok(tmp_path))


@pytest.mark.parametrize("source", [KITTING, ALL / "model.yaml"], ids=["kitting", "every-construct"])
def test_ir_to_dsl_to_ir(tmp_path: Path, source: Path) -> None:
    model = load_ok(source)
    (tmp_path / "model.kdsl").write_text(model_to_dsl(model), encoding="utf-8")
    assert_same_ir(model, load_ok(tmp_path))


@pytest.mark.parametrize(
    ("source", "spelling"),
    [(KITTING, "dsl"), (KITTING_YAML, "dsl"), (ALL / "model.yaml", "yaml"), (ALL / "model.kdsl", "dsl")],
    ids=["kitting-dsl", "twin-to-dsl", "all-yaml", "all-dsl"],
)
def test_file_by_file_export_loads_back_equal(tmp_path: Path, source: Path, spelling: str) -> None:
    result = export_model(source, spelling)
    assert result.ok
    for rel, text in result.files.items():
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text(text, encoding="utf-8")
    assert_same_ir(load_ok(source), load_ok(tmp_path))


def test_committed_twin_is_in_sync_with_export() -> None:
    result = export_model(KITTING, "yaml")
    on_disk = {p.relative_to(KITTING_YAML).as_posix(): p.read_text(encoding="utf-8") for p in KITTING_YAML.rglob("*.yaml")}
    assert sorted(result.files) == sorted(on_disk)
    stale = [rel for rel in result.files if result.files[rel] != on_disk[rel]]
    assert not stale, f"models/kitting-yaml is out of date ({stale}); run: kdsl export yaml models/kitting --out models/kitting-yaml"


def test_exporting_the_twin_again_gives_the_twin() -> None:
    """YAML → YAML is a fixed point: comments, layout and quoting survive a second export."""
    result = export_model(KITTING_YAML, "yaml")
    on_disk = {p.relative_to(KITTING_YAML).as_posix(): p.read_text(encoding="utf-8") for p in KITTING_YAML.rglob("*.yaml")}
    assert result.files == on_disk


def test_twin_is_plain_valid_yaml() -> None:
    """Other YAML tools read the twin too: one document, unique keys, no tags or aliases."""
    for path in sorted(KITTING_YAML.rglob("*.yaml")):
        text = path.read_text(encoding="utf-8")
        assert isinstance(yaml.safe_load(text), dict)
        stack = [yaml.compose(text, Loader=yaml.SafeLoader)]
        while stack:
            node = stack.pop()
            if isinstance(node, yaml.MappingNode):
                keys = [k.value for k, _ in node.value]
                assert len(keys) == len(set(keys)), (path, sorted(k for k in keys if keys.count(k) > 1))
                stack.extend(v for _, v in node.value)
            elif isinstance(node, yaml.SequenceNode):
                stack.extend(node.value)
            assert not node.tag.startswith("!") or node.tag.startswith("tag:yaml.org"), (path, node.tag)
        assert text.endswith("\n") and "\r" not in text and "\t" not in text


def test_export_is_deterministic_across_hash_seeds(tmp_path: Path) -> None:
    outs = []
    for seed in ("1", "4242"):
        out = tmp_path / f"out{seed}"
        env = dict(os.environ, PYTHONHASHSEED=seed)
        run = subprocess.run(
            [sys.executable, "-m", "kdsl", "export", "yaml", str(KITTING), "--out", str(out)],
            capture_output=True, text=True, cwd=ROOT, env=env,
        )
        assert run.returncode == 0, run.stderr
        outs.append({p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()})
    assert outs[0] == outs[1]
    assert set(outs[0]) == {p.relative_to(KITTING_YAML).as_posix() for p in KITTING_YAML.rglob("*.yaml")}


def test_export_refuses_to_write_over_its_own_model(tmp_path: Path) -> None:
    (tmp_path / "model.kdsl").write_text("class Robot\n", encoding="utf-8")
    run = subprocess.run(
        [sys.executable, "-m", "kdsl", "export", "yaml", str(tmp_path), "--out", str(tmp_path)],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert run.returncode == 2 and "holds the model" in run.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["model.kdsl"]


def test_export_refuses_a_folder_that_is_not_a_model(tmp_path: Path) -> None:
    (tmp_path / "notes.txt").write_text("keep me\n", encoding="utf-8")
    run = subprocess.run(
        [sys.executable, "-m", "kdsl", "export", "yaml", str(ALL), "--out", str(tmp_path)],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert run.returncode == 2 and "refusing" in run.stderr
    assert (tmp_path / "notes.txt").read_text(encoding="utf-8") == "keep me\n"


def test_the_example_of_docs_yaml_md_is_one_model_in_both_spellings(tmp_path: Path) -> None:
    text = (ROOT / "docs" / "yaml.md").read_text(encoding="utf-8")
    blocks = text.split("```")
    dsl = next(b for b in blocks if b.startswith("\n# DSL: cell.kdsl"))
    yml = next(b for b in blocks if b.startswith("yaml\n# YAML: cell.yaml"))
    (tmp_path / "cell.kdsl").write_text(dsl.lstrip("\n"), encoding="utf-8")
    (tmp_path / "cell.yaml").write_text(yml[len("yaml\n") :], encoding="utf-8")
    (tmp_path / "objects.kdsl").write_text("class Kit\n", encoding="utf-8")
    (tmp_path / "objects.yaml").write_text("classes:\n  Kit: {}\n", encoding="utf-8")
    assert_same_ir(load_ok(tmp_path / "cell.kdsl"), load_ok(tmp_path / "cell.yaml"))
