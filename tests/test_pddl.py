"""The PDDL emitter on small models: golden output, both readers, derived requirements,
the target's diagnostics, the namer, determinism and a unified-planning round trip.

The oracles are independent of kdsl: the ``pddl`` package and unified-planning's reader
(whose problem kind says which features a problem really uses).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from kdsl import ir
from kdsl.build import compile_model
from kdsl.diagnostics import Diagnostics
from kdsl.emit.pddl import PddlEmitter, lower
from kdsl.frontend.loader import load_model
from kdsl.lower.pddl_names import OBJECT, SYMBOL, TYPE, Namer
from tests.conftest import KITTING, ROOT, golden
from tests.pddl_oracle import domain_facts, pddl_files, problem_facts, up_problem

DATA = ROOT / "tests" / "data" / "pddl"
CELL = DATA / "cell"
GOLDEN = DATA / "golden"


def write_files(out: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        (out / rel).write_text(text, encoding="utf-8", newline="\n")
    return out / "pddl"


def build_text(tmp_path: Path, text: str) -> tuple[Path, ir.Model]:
    """Build a one-file model with the PDDL target; the model must have no errors."""
    (tmp_path / "model.kdsl").write_text(text, encoding="utf-8")
    result = compile_model(tmp_path, ["pddl"])
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics.errors]
    return write_files(tmp_path / "out", result.files), result.model


def pddl_check(tmp_path: Path, text: str) -> list:
    """The PDDL target's own diagnostics (KD2xx, KD304) for a model, the semantic rules aside."""
    (tmp_path / "model.kdsl").write_text(text, encoding="utf-8")
    loaded = load_model(tmp_path)
    assert loaded.model is not None and not loaded.diagnostics.has_errors, list(loaded.diagnostics)
    diags = Diagnostics()
    PddlEmitter().check(loaded.model, diags)
    return diags.items


# ------------------------------------------------------------------ the small model, golden and read back


@pytest.fixture(scope="module")
def cell(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, str], Path]:
    result = compile_model(CELL, ["pddl"])
    assert result.ok, [d.message for d in result.diagnostics.errors]
    return result.files, write_files(tmp_path_factory.mktemp("cell"), result.files)


def test_cell_output_is_golden(cell, update_golden: bool) -> None:
    files, _ = cell
    assert sorted(files) == ["pddl/domain.pddl", "pddl/problem-one-box.pddl", "pddl/problem-skip-damaged.pddl"]
    for rel, text in files.items():
        golden(GOLDEN / Path(rel).name, text, update_golden)


def test_cell_domain_read_by_the_pddl_package(cell) -> None:
    _, out = cell
    d = domain_facts(out / "domain.pddl")
    assert d.name == "cell-domain"
    assert d.requirements == {":strips", ":typing", ":negative-preconditions", ":numeric-fluents"}
    # The class hierarchy, without the classes no parameter or object uses (the value type Mass).
    assert d.types == {"Robot": "Thing", "Part": "Thing", "Container": "Thing", "Box": "Container",
                       "Table": "Container", "Thing": None}  # fmt: skip
    assert d.predicates["part-on-table"] == ("Part", "Table")
    assert d.predicates["cell-ready"] == ()
    assert d.functions == {"parts-in": ("Box",), "capacity": ("Box",), "moves": ()}
    params, pre, eff = d.actions["place"]
    assert params == (("robot", "Robot"), ("part", "Part"), ("box", "Box"))
    assert pre == {"(robot-holds ?robot ?part)", "(< (parts-in ?box) (capacity ?box))"}
    assert "(not (robot-holds ?robot ?part))" in eff and "(increase (parts-in ?box) 1)" in eff
    assert "(not (part-damaged ?part))" in d.actions["pick"][1]


def test_cell_domain_keeps_documentation_and_drops_run_time_definitions(cell) -> None:
    files, _ = cell
    domain = files["pddl/domain.pddl"]
    assert "    ; TRUE iff ?part lies on ?table. A second documentation line.\n" in domain
    assert "  ; The robot picks a part up from the table.\n  (:action pick\n" in domain
    assert "Inside" not in domain and "TPP" not in domain  # the 'holds when' definition is run time only


def test_cell_problems_read_by_both_readers(cell) -> None:
    _, out = cell
    p = problem_facts(out / "problem-skip-damaged.pddl")
    assert p.name == "skip-damaged" and p.domain == "cell-domain"
    assert p.objects == {("arm", "Robot"), ("good", "Part"), ("bad", "Part"), ("bin1", "Box"), ("bin2", "Box"),
                         ("bench", "Table")}  # fmt: skip
    assert "(= (capacity bin2) 1.5)" in p.init and "(part-damaged bad)" in p.init
    assert p.goal == {"(part-in-box good bin2)", "(<= (moves) 10)"}
    for name in ("one-box", "skip-damaged"):
        problem = up_problem(out / "domain.pddl", out / f"problem-{name}.pddl")
        assert {a.name for a in problem.actions} == {"pick", "place"}
        assert problem.user_type("box").father == problem.user_type("container")  # it lower-cases names


def test_objects_are_grouped_by_type_in_declaration_order(cell) -> None:
    files, _ = cell
    text = files["pddl/problem-skip-damaged.pddl"]
    objects = text[text.index("(:objects") : text.index("(:init")].splitlines()[1:-2]
    assert [line.strip() for line in objects] == ["arm - Robot", "good bad - Part", "bin1 bin2 - Box", "bench - Table"]


# ------------------------------------------------------------------ requirements are derived


HEADER = """ontology Req
class Thing
class Robot is Thing
predicate free(r: Robot)
predicate busy(r: Robot)
"""


def up_features(out: Path, problem: str) -> set[str]:
    """The features unified-planning finds in a problem: its independent account of what is used."""
    kind = up_problem(out / "domain.pddl", out / f"problem-{problem}.pddl").kind
    return {f for f in kind.features}


REQUIREMENT_CASES = {
    "strips": (
        """action work(r: Robot)
    requires
        free(r)
    effects
        busy(r)
scenario s
    objects
        r1: Robot
    init
        free(r1)
    goal
        busy(r1)
""",
        {":strips", ":typing"},
    ),
    "negated-precondition": (
        """action work(r: Robot)
    requires
        not busy(r)
    effects
        busy(r)
scenario s
    objects
        r1: Robot
    goal
        busy(r1)
""",
        {":strips", ":typing", ":negative-preconditions"},
    ),
    "negated-goal": (
        """action rest(r: Robot)
    requires
        busy(r)
    effects
        not busy(r)
scenario s
    objects
        r1: Robot
    init
        busy(r1)
    goal
        not busy(r1)
""",
        {":strips", ":typing", ":negative-preconditions"},
    ),
    "numeric": (
        """function jobs(r: Robot)
action work(r: Robot)
    requires
        free(r)
        jobs(r) <= 3
    effects
        increase jobs(r) by 1
        busy(r)
scenario s
    objects
        r1: Robot
    init
        free(r1)
        jobs(r1) = 0
    goal
        busy(r1)
""",
        {":strips", ":typing", ":numeric-fluents"},
    ),
    "not-equal": (
        """function jobs(r: Robot)
action work(r: Robot)
    requires
        jobs(r) != 3
    effects
        busy(r)
scenario s
    objects
        r1: Robot
    init
        jobs(r1) = 0
    goal
        busy(r1)
""",
        {":strips", ":typing", ":negative-preconditions", ":numeric-fluents"},
    ),
}


@pytest.mark.parametrize("case", sorted(REQUIREMENT_CASES))
def test_requirements_are_what_the_model_uses(case: str, tmp_path: Path) -> None:
    body, expected = REQUIREMENT_CASES[case]
    out, _ = build_text(tmp_path, HEADER + body)
    assert domain_facts(out / "domain.pddl").requirements == expected
    used = up_features(out, "s")
    # unified-planning's account of the same files agrees with each declared requirement.
    assert ("NEGATIVE_CONDITIONS" in used) == (":negative-preconditions" in expected)
    assert bool(used & {"INT_FLUENTS", "REAL_FLUENTS", "NUMERIC_FLUENTS"}) == (":numeric-fluents" in expected)
    assert ("FLAT_TYPING" in used) == (":typing" in expected)


def test_a_model_without_parameters_or_objects_is_untyped(tmp_path: Path) -> None:
    out, _ = build_text(tmp_path, "ontology Tiny\npredicate on()\naction go()\n    effects\n        on()\n"
                                  "scenario s\n    goal\n        on()\n")  # fmt: skip
    text = (out / "domain.pddl").read_text(encoding="utf-8")
    assert "(:requirements :strips)" in text and "(:types" not in text
    assert domain_facts(out / "domain.pddl").requirements == {":strips"}
    assert len(up_problem(out / "domain.pddl", out / "problem-s.pddl").actions) == 1


def test_expressions_and_negative_numbers_read_by_both_readers(tmp_path: Path) -> None:
    out, _ = build_text(tmp_path, HEADER + """function level()
action tune(r: Robot)
    requires
        level() > -2
    effects
        busy(r)
        decrease level() by 2 * (level() - 0.5)
action flip(r: Robot)
    effects
        assign level() to -level()
scenario s
    objects
        r1: Robot
    init
        level() = 4
    goal
        busy(r1)
        level() = 0 - 1
""")
    actions = domain_facts(out / "domain.pddl").actions
    assert "(> (level) (- 2))" in actions["tune"][1]  # PDDL numbers have no sign: (- 2)
    assert "(decrease (level) (* 2 (- (level) 0.5)))" in actions["tune"][2]
    assert "(assign (level) (- (level)))" in actions["flip"][2]
    assert "(= (level) (- 0 1))" in problem_facts(out / "problem-s.pddl").goal
    assert len(up_problem(out / "domain.pddl", out / "problem-s.pddl").goals) == 1


# ------------------------------------------------------------------ the target's diagnostics


def codes(diags) -> list[tuple[str, str, int, int]]:
    return [(d.code, d.severity.value, d.span.line, d.span.column) for d in diags]


def test_assign_and_another_change_of_one_value_is_an_error(tmp_path: Path) -> None:
    text = """ontology C
class Thing
function level(t: Thing)
action reset(t: Thing, u: Thing)
    effects
        increase level(t) by 1
        increase level(t) by 2
        increase level(u) by 1
        assign level(u) to 0
"""
    diags = pddl_check(tmp_path, text)
    assert codes(diags) == [("KD201", "error", 9, 9)]  # two increases commute; an assign does not
    assert "level(u)" in diags[0].message
    # unified-planning's reader agrees: the same action in PDDL is refused.
    model = load_model(tmp_path).model
    out = write_files(tmp_path / "out", PddlEmitter().emit(model))
    (out / "problem.pddl").write_text(
        "(define (problem p) (:domain c-domain) (:objects a - Thing) (:init (= (level a) 0)) (:goal (and)))\n"
    )
    with pytest.raises(Exception, match="conflict"):
        up_problem(out / "domain.pddl", out / "problem.pddl")


def test_a_negative_initial_value_is_written_signed_with_a_warning(tmp_path: Path) -> None:
    text = """ontology I
class Thing
predicate on(t: Thing)
function level(t: Thing)
action go(t: Thing)
    requires
        level(t) < 0
    effects
        on(t)
scenario s
    objects
        t1: Thing
    init
        level(t1) = -2
    goal
        on(t1)
"""
    diags = pddl_check(tmp_path, text)
    assert codes(diags) == [("KD201", "warning", 14, 9)]
    out, _ = build_text(tmp_path, text)
    assert "(= (level t1) -2)" in (out / "problem-s.pddl").read_text(encoding="utf-8")
    problem = up_problem(out / "domain.pddl", out / "problem-s.pddl")  # planners read it ...
    assert str(problem.initial_values[problem.fluent("level")(problem.object("t1"))]) == "-2"
    with pytest.raises(Exception):  # ... a strict reader does not, hence the warning
        problem_facts(out / "problem-s.pddl")


def test_names_pddl_cannot_keep_are_renamed_with_a_warning(tmp_path: Path) -> None:
    text = """ontology N
class Thing
class thing
predicate ready(t: Thing)
predicate Ready(t: thing)
predicate either(t: Thing)
action go(t: Thing, T: Thing)
    effects
        ready(t)
        either(T)
scenario s
    objects
        _spare, t1: Thing
        u: thing
    init
        Ready(u)
    goal
        ready(t1)
        either(_spare)
"""
    diags = pddl_check(tmp_path, text)
    assert sorted(codes(diags)) == sorted([
        ("KD304", "warning", 3, 7),  # class 'thing' and 'Thing': PDDL ignores case
        ("KD304", "warning", 5, 11),  # predicate 'Ready' and 'ready'
        ("KD304", "warning", 6, 11),  # 'either' is a keyword
        ("KD304", "warning", 7, 21),  # parameter 'T' and 't'
        ("KD201", "warning", 13, 9),  # '_spare' does not start with a letter
    ])  # fmt: skip
    model = load_model(tmp_path).model
    out = write_files(tmp_path / "out", PddlEmitter().emit(model))
    d = domain_facts(out / "domain.pddl")
    assert {"Thing", "thing_1"} <= set(d.types)
    assert d.predicates == {"ready": ("Thing",), "Ready_1": ("thing_1",), "either_1": ("Thing",)}
    assert d.actions["go"][0] == (("t", "Thing"), ("T_1", "Thing"))
    p = problem_facts(out / "problem-s.pddl")
    assert ("x_spare", "Thing") in p.objects and "(either_1 x_spare)" in p.goal
    assert len(up_problem(out / "domain.pddl", out / "problem-s.pddl").goals) == 1


def test_the_namer_keeps_legal_names_and_maps_back() -> None:
    namer = Namer()
    assert namer.name(TYPE, "KitTray") == "KitTray"
    assert namer.name(TYPE, "kittray") == "kittray_1"
    assert namer.name(TYPE, "KitTray") == "KitTray"  # stable
    assert namer.name(SYMBOL, "kittray") == "kittray"  # another namespace
    assert namer.name(OBJECT, "and") == "and_1"
    assert namer.name(OBJECT, "9lives") == "x9lives"
    assert namer.name(OBJECT, "a.b") == "a_b"
    assert namer.reverse[(TYPE, "kittray_1")] == "kittray"
    assert [r.reason for r in namer.renamings] == ["collision", "reserved", "illegal", "illegal"]


def test_a_model_with_a_pddl_error_does_not_build(tmp_path: Path) -> None:
    (tmp_path / "model.kdsl").write_text(
        "ontology E\nclass Thing\nfunction f(t: Thing)\naction a(t: Thing)\n    effects\n"
        "        assign f(t) to 1\n        increase f(t) by 1\n",
        encoding="utf-8",
    )
    out = tmp_path / "generated"
    run = subprocess.run(
        [sys.executable, "-m", "kdsl", "build", str(tmp_path), "--target", "pddl"],
        capture_output=True, text=True, cwd=ROOT, timeout=120,
    )  # fmt: skip
    assert run.returncode == 1, run.stderr
    assert "model.kdsl:7:9: error[KD201]" in run.stderr and "Traceback" not in run.stderr
    assert not out.exists()


# ------------------------------------------------------------------ determinism and round trip


def test_lowering_is_pure_and_repeatable() -> None:
    model = load_model(CELL).model
    assert lower(model) == lower(model)
    assert PddlEmitter().emit(model) == PddlEmitter().emit(model)


@pytest.mark.parametrize("model_dir", [KITTING, CELL], ids=["kitting", "cell"])
def test_build_is_byte_identical_across_runs_and_hash_seeds(model_dir: Path, tmp_path: Path) -> None:
    outputs = []
    for seed in ("0", "4242"):
        out = tmp_path / f"seed-{seed}"
        env = {**os.environ, "PYTHONHASHSEED": seed}
        run = subprocess.run(
            [sys.executable, "-m", "kdsl", "build", str(model_dir), "--out", str(out), "--target", "pddl"],
            capture_output=True, text=True, env=env, cwd=ROOT, timeout=120,
        )  # fmt: skip
        assert run.returncode == 0, run.stderr
        outputs.append({p.relative_to(out).as_posix(): p.read_bytes() for p in sorted((out / "pddl").iterdir())})
        assert len(outputs[-1]) > 1
    assert outputs[0] == outputs[1]
    assert outputs[0] == {k: v.encode("utf-8") for k, v in pddl_files(model_dir).items()}
    assert all(b"\r" not in data and data.endswith(b")\n") for data in outputs[0].values())


@pytest.mark.parametrize("which", ["cell", "kitting"])
def test_round_trip_through_unified_planning_writer(which: str, cell, tmp_path: Path) -> None:
    from unified_planning.io import PDDLWriter

    if which == "cell":
        out, problem_name = cell[1], "one-box"
    else:
        out, problem_name = write_files(tmp_path / "k", pddl_files(KITTING)), "a2b2c1"
    problem = up_problem(out / "domain.pddl", out / f"problem-{problem_name}.pddl")
    writer = PDDLWriter(problem)
    writer.write_domain(str(tmp_path / "domain.pddl"))
    writer.write_problem(str(tmp_path / "problem.pddl"))

    def lowered(facts):  # unified-planning writes every name in lower case
        return {k.lower(): tuple(str(x).lower() for x in v) for k, v in facts.items()}

    ours, theirs = domain_facts(out / "domain.pddl"), domain_facts(tmp_path / "domain.pddl")
    assert lowered(ours.predicates) == lowered(theirs.predicates)
    assert lowered(ours.functions) == lowered(theirs.functions)
    assert set(ours.actions) == set(theirs.actions)
    for name, (params, pre, eff) in ours.actions.items():
        t_params, t_pre, t_eff = theirs.actions[name]
        assert [(n, t.lower()) for n, t in params] == [(n, t.lower()) for n, t in t_params]
        assert {c.lower() for c in pre} == {c.lower() for c in t_pre}
        assert {e.lower() for e in eff} == {e.lower() for e in t_eff}
    mine, written = problem_facts(out / f"problem-{problem_name}.pddl"), problem_facts(tmp_path / "problem.pddl")
    assert {(o, t.lower()) for o, t in mine.objects} == {(o, t.lower()) for o, t in written.objects}
    assert mine.init == written.init and mine.goal == written.goal
    assert len(up_problem(tmp_path / "domain.pddl", tmp_path / "problem.pddl").actions) == len(problem.actions)
