"""Benchmark: wall time of ``kdsl check`` on a built copy of a model, as a user runs it.

    python bench/check.py [MODEL_DIR] [--repeat N]

Copies the model to a temporary folder, builds it, then times ``python -m kdsl check`` (a
fresh process each time, imports included) in these situations, N times each, and prints a
Markdown table of the wall time (median and range) and the CPU time (median, the worker
processes included):

- cold: an empty cache of the readers (a first check on a machine, a CI job without a cache);
- warm: nothing changed since the last check;
- after an edit: an action's documentation edited and ``kdsl build`` run (the domain, the
  SOAP ontology and the command docs change: their readers run again, the others do not);
- the same three with one process (``KDSL_JOBS=1``) instead of the default pool;
- with ``--reason`` (HermiT), warm, once per repeat.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def kdsl(*args: str, env: dict[str, str]) -> tuple[float, float]:
    """(wall time, CPU time of the process and its workers) of one kdsl command."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "kdsl", *args], env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0 and args[0] == "check":
        raise SystemExit(f"kdsl {' '.join(args)} failed:\n{proc.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu


def toggle_doc(model: Path, edited: list[bool]) -> None:
    """Edit the documentation of the model's first action, or undo that edit."""
    for path in sorted(model.glob("*.kdsl")):
        lines = path.read_text(encoding="utf-8").split("\n")
        for i, line in enumerate(lines[:-1]):
            doc = lines[i + 1]
            if line.startswith("action ") and doc.strip().startswith('"'):
                end = doc.rindex('"')
                lines[i + 1] = doc.replace(' (edited)"', '"') if edited[0] else doc[:end] + ' (edited)"' + doc[end + 1 :]
                path.write_text("\n".join(lines), encoding="utf-8")
                edited[0] = not edited[0]
                return
    raise SystemExit(f"{model}: no documented action to edit")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", nargs="?", default=str(ROOT / "models" / "kitting"))
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--no-reason", action="store_true", help="skip the --reason runs (no Java)")
    args = parser.parse_args()

    work = Path(tempfile.mkdtemp(prefix="kdsl-bench-check-"))
    try:
        model = work / Path(args.model).name
        shutil.copytree(args.model, model, ignore=shutil.ignore_patterns("generated"))
        base = dict(os.environ, PYTHONPATH=str(ROOT))
        base.pop("KDSL_NO_CACHE", None)
        kdsl("build", str(model), env=base)
        rows: dict[str, list[tuple[float, float]]] = {}
        edited = [False]
        for jobs in ("", "1"):
            label = "" if not jobs else " (KDSL_JOBS=1)"
            for i in range(args.repeat):
                cache = work / f"cache-{jobs or 'pool'}-{i}"
                env = dict(base, KDSL_CACHE_DIR=str(cache))
                if jobs:
                    env["KDSL_JOBS"] = jobs
                rows.setdefault("cold" + label, []).append(kdsl("check", str(model), env=env))
                rows.setdefault("warm" + label, []).append(kdsl("check", str(model), env=env))
                toggle_doc(model, edited)
                kdsl("build", str(model), env=env)
                rows.setdefault("after an edit" + label, []).append(kdsl("check", str(model), env=env))
        if not args.no_reason:
            env = dict(base, KDSL_CACHE_DIR=str(work / "cache-pool-0"))
            rows["warm, --reason"] = [kdsl("check", str(model), "--reason", env=env) for _ in range(args.repeat)]
        build = [kdsl("build", str(model), env=base) for _ in range(args.repeat)]
    finally:
        shutil.rmtree(work, ignore_errors=True)

    load = os.getloadavg()[0]
    print(f"`kdsl check {Path(args.model).name}`, {args.repeat} runs each (a new process each run), seconds; "
          f"{os.cpu_count()} CPUs, load average {load:.1f} at the end\n")
    print("| situation | wall, median | wall, min | wall, max | CPU, median |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for label, times in [*rows.items(), ("for comparison: kdsl build", build)]:
        wall = [w for w, _ in times]
        cpu = [c for _, c in times]
        print(f"| {label} | {statistics.median(wall):.2f} | {min(wall):.2f} | {max(wall):.2f} | {statistics.median(cpu):.2f} |")


if __name__ == "__main__":
    main()
