"""Run-time stage, reports: an execution in words (the run's log) and as JSON.

The log names each step with its plan line, what the simulated robot did, and for a failed
step what was observed, the failure modes considered (FMEA) and the recovery. Both forms are
deterministic: the same model, scenario and faults give the same bytes.
"""

from __future__ import annotations

from kdsl.emit.base import format_number
from kdsl.runtime.fmea import Failure
from kdsl.runtime.monitor import Execution


def _failure_lines(f: Failure) -> list[str]:
    lines = [f"      FAILED: {d.short()}" for d in f.discrepancies]
    for c in f.candidates:
        mark = "diagnosis" if c is f.diagnosis else "also possible"
        occurrence = f", occurrence {format_number(c.mode.occurrence)}%" if c.mode.occurrence is not None else ""
        lines.append(f'      {mark}: "{c.mode.description}"{occurrence}, contingency {c.mode.contingency or "none"}')
        for d in c.detectors:
            lines.append(f"        detected by {d.text()}: {d.status}")
    if f.recovery:
        lines.append(f"      {f.recovery}")
    return lines


def execution_log(ex: Execution) -> str:
    first = ex.plans[0] if ex.plans else None
    lines = [f"scenario {ex.scenario}: plan of {len(first.steps) if first else 0} steps ({first.planner if first else '-'})"]
    for name, why in sorted(ex.unobservable.items()):
        lines.append(f"  not observable: {name} ({why})")
    for f in ex.unused_faults:
        lines.append(f"  fault {f} did not happen: the action does not run that often")
    failures = {f.step: f for f in ex.failures}
    for s in ex.steps:
        events = "; ".join(s.run.events)
        lines.append(f"  {s.number:3d} {s.step.text()}" + (f"  — {events}" if events else ""))
        if s.number in failures:
            lines.extend(_failure_lines(failures[s.number]))
    n = len(ex.failures)
    recovered = sum(1 for f in ex.failures if f.recovery.startswith("replanned"))
    commands = ex.program.count("<MiddleCommand")
    if ex.goal_reached:
        lines.append(
            f"goal reached: {len(ex.steps)} steps, {commands} CRCL commands"
            + (f", {n} failure{'s' if n != 1 else ''} detected and {recovered} recovered by replanning" if n else "")
        )
    else:
        lines.append(f"goal NOT reached after {len(ex.steps)} steps" + (f": {ex.stopped.message}" if ex.stopped else ""))
    return "\n".join(lines) + "\n"


def execution_json(ex: Execution) -> dict:
    failures = []
    for f in ex.failures:
        failures.append({
            "step": f.step,
            "observed": [{"fact": d.fact[0], "args": list(d.fact[1]), "expected": d.expected, "observed": d.observed} for d in f.discrepancies],
            "candidates": [
                {"failure": c.mode.description, "diagnosis": c is f.diagnosis,
                 "detectors": [{"literal": d.text(), "status": d.status} for d in c.detectors]}
                for c in f.candidates
            ],
            "recovery": f.recovery,
        })  # fmt: skip
    return {
        "scenario": ex.scenario,
        "plans": [[s.text() for s in p.steps] for p in ex.plans],
        "steps": [{"number": s.number, "step": s.step.text(), "events": s.run.events} for s in ex.steps],
        "failures": failures,
        "unobservable": dict(sorted(ex.unobservable.items())),
        "unused_faults": list(ex.unused_faults),
        "goal_reached": ex.goal_reached,
        "commands": ex.program.count("<MiddleCommand"),
    }
