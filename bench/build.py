"""Benchmark: time of each build stage (parse, check, each emitter) for a model.

    python bench/build.py [MODEL_DIR] [--repeat N]

Stages: parse (reading, parsing and import resolution of every model file), check (the
semantic rules), then one row per emitter. Prints a table of the median wall time per stage
and the median wall and CPU time of the whole build over N runs
(the first, cold run — grammar compilation, template loading — is reported separately).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from kdsl.build import compile_model  # noqa: E402


def run_once(model: Path) -> tuple[dict[str, float], float, float]:
    wall0, cpu0 = time.perf_counter(), time.process_time()
    result = compile_model(model)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    if not result.ok:
        raise SystemExit(f"{model}: the model has errors; run 'kdsl check {model}'")
    return dict(result.timings), wall, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", nargs="?", default=str(ROOT / "models" / "kitting"))
    parser.add_argument("--repeat", type=int, default=10)
    args = parser.parse_args()
    model = Path(args.model)

    cold, cold_wall, cold_cpu = run_once(model)
    runs = [run_once(model) for _ in range(args.repeat)]
    stages = list(cold)
    print(f"model: {model}   runs: {args.repeat} (after one cold run)")
    print(f"{'stage':<24}{'cold ms':>10}{'median ms':>12}{'min ms':>10}")
    for stage in stages:
        values = [r[0].get(stage, 0.0) * 1000 for r in runs]
        print(f"{stage:<24}{cold[stage] * 1000:>10.1f}{statistics.median(values):>12.1f}{min(values):>10.1f}")
    walls = [r[1] * 1000 for r in runs]
    cpus = [r[2] * 1000 for r in runs]
    print(f"{'total (wall)':<24}{cold_wall * 1000:>10.1f}{statistics.median(walls):>12.1f}{min(walls):>10.1f}")
    print(f"{'total (CPU)':<24}{cold_cpu * 1000:>10.1f}{statistics.median(cpus):>12.1f}{min(cpus):>10.1f}")


if __name__ == "__main__":
    main()
