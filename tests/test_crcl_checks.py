"""The robot-command rules: KD401 unknown command, KD402 bad argument, KD403 pose of nothing posable."""

from __future__ import annotations

from pathlib import Path

import pytest

from kdsl.build import compile_model
from kdsl.check.crcl import check_robot_commands
from kdsl.diagnostics import Diagnostics, render_all
from kdsl.frontend.loader import load_model
from tests.conftest import ROOT, golden

DATA = ROOT / "tests" / "data" / "crcl"
BAD = DATA / "bad"


def _crcl_diagnostics(model_dir: Path):
    loaded = load_model(model_dir)
    assert loaded.model is not None and not loaded.diagnostics.has_errors, render_all(loaded.diagnostics, loaded.sources)
    diags = Diagnostics()
    check_robot_commands(loaded.model, diags)
    return loaded, diags.sorted()


def _at(diags, line: int):
    found = [d for d in diags if d.span is not None and d.span.line == line]
    assert found, f"no diagnostic on line {line}"
    return found


def _line_of(text: str, model_dir: Path = BAD) -> int:
    lines = (model_dir / "model.kdsl").read_text(encoding="utf-8").splitlines()
    return next(i for i, line in enumerate(lines, start=1) if text in line)


@pytest.mark.parametrize(
    ("source", "code", "column", "words"),
    [
        # the three cases of the acceptance list
        ("MoveToo(to: pose(part))", "KD401", 9, ["unknown CRCL command 'MoveToo'"]),
        ("SetEndEffector(setting: 1.5)", "KD402", 33, ["1.5", ">= 0 and <= 1"]),
        ("MoveTo(to: pose(gripper))", "KD403", 25, ["'gripper' is not a parameter of action 'pick'"]),
        # and the other rules
        ("MoveTo(to: pose(robot))", "KD403", 25, ["Robot", "PrimaryLocation"]),
        ("MoveTo(to: slot(kit, part))", "KD403", 25, ["DesignName"]),
        ("MoveTo(to: part)", "KD402", 20, ["pose expression"]),
        ("straigt: true", "KD402", 32, ["no argument 'straigt'"]),
        ("MoveTo(straight: true)", "KD402", 9, ["needs the argument to"]),
        ("above(pose(part), -0.1)", "KD402", 38, ["height"]),
        ("over(pose(part), 0.1)", "KD402", 20, ["unknown pose function 'over'"]),
        ("MoveThroughTo(to: pose(part))", "KD402", 9, ["at least 2 Waypoints"]),
        ("SetTransSpeed(fraction: 0.5, setting: 1)", "KD402", 38, ["only one of fraction, setting"]),
        ("SetTransSpeed(0.5)", "KD402", 23, ["name this argument"]),
        ('Dwell(seconds: "long")', "KD402", 24, ["expects a number"]),
        ("Dwell(seconds: -1)", "KD402", 24, [">= 0"]),
        ("{prat}", "KD402", 17, ["'{prat}'", "not a parameter"]),
        ("Slowly", "KD402", 36, ["one of Immediate, Fast, Normal"]),
        ("InitCanon()", "KD401", 9, ["not a CRCL middle command"]),
        ("SetEndPoseTolerance()", "KD402", 9, ["PoseToleranceType"]),
    ],
)
def test_each_bad_command_gives_one_located_diagnostic(source, code, column, words):
    _, diags = _crcl_diagnostics(BAD)
    line = _line_of(source)
    found = _at(diags, line)
    assert len(found) == 1, [d.message for d in found]
    d = found[0]
    assert (d.code, d.span.column) == (code, column), (d.code, d.span, d.message)
    for w in words:
        assert w in d.message


def test_did_you_mean_hints():
    _, diags = _crcl_diagnostics(BAD)
    hints = {d.span.line: d.hint for d in diags}
    assert hints[_line_of("MoveToo(")] == "did you mean 'MoveTo'?"
    assert hints[_line_of("straigt")] == "did you mean 'straight'?"
    assert hints[_line_of("{prat}")] == "did you mean 'part'?"
    assert hints[_line_of("Slowly")] == "did you mean 'Normal'?" or hints[_line_of("Slowly")] is None


def test_the_valid_command_of_the_bad_model_is_not_reported():
    _, diags = _crcl_diagnostics(BAD)
    assert not [d for d in diags if d.span.line == _line_of("MoveTo(to: above(pose(part), 0.2), straight: false)")]


def test_rendered_diagnostics_are_golden(update_golden):
    loaded, diags = _crcl_diagnostics(BAD)
    golden(DATA / "bad.expected", render_all(diags, loaded.sources) + "\n", update_golden)


def test_good_model_has_no_findings():
    _, diags = _crcl_diagnostics(DATA / "good")
    assert diags == []


def test_build_reports_them_through_the_semantic_rules():
    """`kdsl build`/`check` run the rule: the bad model does not build, with the same codes."""
    result = compile_model(BAD, ["crcl"])
    assert not result.ok
    codes = {d.code for d in result.diagnostics if d.code.startswith("KD4")}
    assert codes == {"KD401", "KD402", "KD403"}


def test_they_run_with_the_rules_errors_once_and_read_the_model_as_the_rules_do(tmp_path):
    """A model the rules refuse still gets its robot commands checked, in the same run and
    once; names the rules report (an unknown class, a parameter given twice) give no second
    finding here."""
    (tmp_path / "model.kdsl").write_text(
        "class Point\n    X: decimal\n"
        "class SolidObject abstract\n    PrimaryLocation: Point\n"
        "class Robot\nclass Part is SolidObject\n"
        "predicate holding(robot: Robot, part: Part)\n"
        "action pick(robot: Robot, part: Part, part: Robot, tool: Gripper)\n"
        "    requires\n        not holding(robot, part)\n    effects\n        holding(robot, part)\n"
        "    robot commands\n"
        "        MoveTo(to: pose(part))\n"  # the first 'part', a Part: it has a pose
        "        MoveTo(to: pose(tool))\n"  # a Gripper, which the rules report as unknown
        "        MoveTo(to: pose(gripper))\n"  # no parameter: KD403
        "        Dwell(seconds: -1)\n",  # KD402
        encoding="utf-8",
    )
    result = compile_model(tmp_path, None)
    found = sorted((d.code, d.span.line) for d in result.diagnostics if d.is_error)
    assert found == [("KD101", 8), ("KD102", 8), ("KD402", 17), ("KD403", 16)]


def test_yaml_spelling_gives_the_same_located_diagnostics():
    model_dir = DATA / "bad-yaml"
    _, diags = _crcl_diagnostics(model_dir)
    lines = (model_dir / "model.yaml").read_text(encoding="utf-8").splitlines()

    def where(text: str) -> tuple[int, int]:
        n = next(i for i, line in enumerate(lines, start=1) if text in line)
        return n, lines[n - 1].index(text) + 1

    got = [(d.code, d.span.line, d.span.column) for d in diags]
    assert got == [
        ("KD401", *where("MoveToo")),
        ("KD402", *where("1.5")),
        ("KD403", *where("gripper")),
    ]


def test_numbers_beyond_double_are_refused_quickly():
    """The DSL parser refuses them first (KD010); an IR from elsewhere must not hang the emitter."""
    from decimal import Decimal

    from kdsl import ir
    from kdsl.crcl.translate import translate_action

    span = ir.Span(file="x.kdsl", line=3, column=24)
    huge = ir.Arg(name="seconds", value=ir.Number(value=Decimal("1e999999999"), span=span), span=span)
    action = ir.Action(name="wait", commands=(ir.RobotCommand(name="Dwell", args=(huge,), span=span),))
    diags = Diagnostics()
    assert translate_action(action, ir.Model(actions=(action,)), diags) == []
    assert [(d.code, d.span.column) for d in diags] == [("KD402", 24)]
    assert "beyond the range" in diags.items[0].message
