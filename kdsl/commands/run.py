"""CLI: ``kdsl plan`` (solve a scenario, print NIST's plan format) and ``kdsl run`` (plan,
interpret into CRCL, execute under the system monitor on the simulated world).

Exit codes: 0 success (the plan, or a run that reached its goal); 1 the model has errors,
there is no plan, or the run failed (KD501, KD503, KD505); 2 usage, the machine (no Java, no
planning engine) or the database (KD502).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Optional

import typer

ModelDir = typer.Argument(..., metavar="MODEL_DIR", help="The model folder (holding model.kdsl or model.yaml), or a model file.")
ScenarioOpt = typer.Option(..., "--scenario", "-s", help="The scenario to plan for.")
PlannerOpt = typer.Option("enhsp", "--planner", help="The unified-planning engine (ENHSP needs Java).")
TimeoutOpt = typer.Option(60.0, "--timeout", help="Seconds the planner may take.")
FormatOpt = typer.Option("text", "--format", help="text: the result on stdout, a log on stderr; json: one JSON document on stdout.")


def _form(fmt: str):  # type: ignore[no-untyped-def]
    from kdsl.cli import Format, fail_usage

    try:
        return Format(fmt)
    except ValueError:
        fail_usage(f"--format must be text or json, not '{fmt}'")


def _compile(model_dir: Path, targets: list[str], form):  # type: ignore[no-untyped-def]
    from kdsl import build as b
    from kdsl.cli import failure_code, report

    result = b.compile_model(model_dir, targets)
    if not result.ok:
        report(result.diagnostics, result.sources, form)
        raise typer.Exit(failure_code(result.diagnostics, result.entry is not None))
    return result


def _scenario(model, name: str):  # type: ignore[no-untyped-def]
    from kdsl.cli import fail_usage

    found = next((s for s in model.scenarios if s.name == name), None)
    if found is None:
        names = ", ".join(s.name for s in model.scenarios) or "(none)"
        fail_usage(f"the model has no scenario '{name}'; its scenarios are: {names}")
    return found


def _fail(diag, result, form, code: int) -> None:  # type: ignore[no-untyped-def]
    from kdsl.cli import report
    from kdsl.diagnostics import Diagnostics

    diags = Diagnostics()
    diags.extend(result.diagnostics)  # warnings of the model, if any
    diags.add(diag)
    report(diags, result.sources, form)
    raise typer.Exit(code)


def _write(path: Path, text: str) -> None:
    from kdsl.cli import fail_usage

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.tmp")
        tmp.write_text(text, encoding="utf-8", newline="\n")
        tmp.replace(path)
    except OSError as e:
        fail_usage(f"cannot write {path}: {e}")


def plan(
    model_dir: Path = ModelDir,
    scenario: str = ScenarioOpt,
    planner: str = PlannerOpt,
    timeout: float = TimeoutOpt,
    out: Optional[Path] = typer.Option(None, "--out", help="Write the plan to this file instead of stdout."),
    fmt: str = FormatOpt,
) -> None:
    """Plan a scenario: solve its PDDL, validate the plan, print it in NIST's plan format.

    The engine is a unified-planning one-shot planner (ENHSP by default, which needs Java); the
    plan is checked by unified-planning's validator and printed one (action arg ...) per line."""
    from kdsl.cli import EXIT_MODEL, EXIT_USAGE, Format, report
    from kdsl.runtime.planner import PlanningError, solve

    form = _form(fmt)
    result = _compile(model_dir, ["pddl"], form)
    s = _scenario(result.model, scenario)
    try:
        p = solve(result.model, s, planner, timeout)
    except PlanningError as e:
        _fail(e.diagnostic(), result, form, EXIT_USAGE if e.environment else EXIT_MODEL)
        return
    if out is not None:
        _write(out, p.text())
    if form is Format.json:
        doc = {"diagnostics": [d.to_json() for d in result.diagnostics.sorted()], "plan": [st.text() for st in p.steps]}
        typer.echo(json.dumps(doc, indent=2, sort_keys=True))
        return
    report(result.diagnostics, result.sources, form)
    if out is None:
        sys.stdout.write(p.text())
    typer.echo(f"plan for {scenario}: {len(p.steps)} steps ({planner}), validated by unified-planning", err=True)


def run(
    model_dir: Path = ModelDir,
    scenario: str = ScenarioOpt,
    planner: str = PlannerOpt,
    timeout: float = TimeoutOpt,
    plan_file: Optional[Path] = typer.Option(None, "--plan", help="Execute this plan file (NIST's format) instead of planning."),
    db: Optional[str] = typer.Option(
        None, "--db", help="Read the initial poses from this world database (kdsl db load), not from the model."
    ),
    inject: Optional[list[str]] = typer.Option(
        None, "--inject", help="A fault for the simulator (repeatable): ACTION@N:drop, :stick or :miss on the N-th run of ACTION (@N may be left out), e.g. put-part@2:drop."
    ),
    max_replans: int = typer.Option(5, "--max-replans", help="Stop after this many replans."),
    out: Optional[Path] = typer.Option(None, "--out", help="Write the CRCL program to this file instead of stdout."),
    fmt: str = FormatOpt,
) -> None:
    """Plan, bind to the world, write the CRCL program, and execute it under the system monitor.

    Each step is bound to the world as it is then (late binding), carried out on the simulated
    cell, and checked by the predicates' spatial definitions; a failure is diagnosed by the
    model's failure modes and recovered by replanning."""
    from kdsl.cli import EXIT_MODEL, EXIT_USAGE, Format, fail_usage, report
    from kdsl.crcl.schema import program_schema
    from kdsl.db.connect import DbError
    from kdsl.diagnostics import Diagnostic, Diagnostics
    from kdsl.runtime.database import read_poses
    from kdsl.runtime.interpreter import InterpretError
    from kdsl.runtime.monitor import Fault, Monitor
    from kdsl.runtime.planner import Plan, PlanningError, read_plan, solve
    from kdsl.runtime.report import execution_json, execution_log
    from kdsl.runtime.world import World

    form = _form(fmt)
    try:
        faults = tuple(Fault.parse(f) for f in inject or ())
    except ValueError as e:
        fail_usage(str(e))
        return
    steps = None
    if plan_file is not None:
        try:
            steps = read_plan(plan_file.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError) as e:
            fail_usage(f"cannot read the plan {plan_file}: {e}")
        except ValueError as e:
            fail_usage(f"{plan_file}: {e}")
    result = _compile(model_dir, ["pddl", "crcl"], form)
    model = result.model
    s = _scenario(model, scenario)
    unknown = sorted({f.action for f in faults} - {a.name for a in model.actions})
    if unknown:
        fail_usage(f"--inject names no action of the model: {', '.join(unknown)}")
    try:
        poses = read_poses(db, scenario) if db is not None else None
    except DbError as e:
        _fail(e.diagnostic(), result, form, EXIT_USAGE)
        return
    world = World.from_scenario(model, s, poses=poses)
    try:
        p = Plan(scenario, tuple(steps), "plan file", "", "") if steps is not None else solve(model, s, planner, timeout)
    except PlanningError as e:
        _fail(e.diagnostic(), result, form, EXIT_USAGE if e.environment else EXIT_MODEL)
        return
    monitor = Monitor(model, s, world, planner=lambda m, sc: solve(m, sc, planner, timeout), max_replans=max_replans)
    try:
        ex = monitor.run(p, faults)
    except InterpretError as e:
        _fail(e.diagnostic(), result, form, EXIT_MODEL)
        return
    errors = program_schema().iter_errors(ex.program)
    first = next(iter(errors), None)
    if first is not None:  # kdsl's own output: a bug, but said plainly
        _fail(Diagnostic("KD503", f"the CRCL program does not validate against CRCLProgramInstance.xsd: {first.reason}",
                         hint="a bug in kdsl: report it with the model"), result, form, EXIT_MODEL)  # fmt: skip
    diags = Diagnostics()
    diags.extend(result.diagnostics)
    diags.extend(ex.warnings(model))
    if ex.stopped is not None:
        diags.add(ex.stopped)
    if out is not None:
        _write(out, ex.program)
    if form is Format.json:
        doc = {"diagnostics": [d.to_json() for d in diags.sorted()], **execution_json(ex)}
        typer.echo(json.dumps(doc, indent=2, sort_keys=True))
    else:
        report(diags, result.sources, form)
        sys.stderr.write(execution_log(ex))
        if out is None:
            sys.stdout.write(ex.program)
    if not ex.goal_reached:
        raise typer.Exit(EXIT_MODEL)


def register(app: typer.Typer) -> None:
    app.command("plan")(plan)
    app.command("run")(run)
