"""Consistency stage: the readers run side by side, in forked worker processes where that helps.

Reading the targets back is CPU-bound Python (parsers), so threads would not help; on Linux
the readers run in a small pool of forked processes (forking shares the loaded modules and
the files to read at no cost, and only the inventories come back). ``KDSL_JOBS`` sets the
number of processes (default: two, or one on a machine with one CPU); ``KDSL_JOBS=1`` reads
everything in the calling process. The results are collected in job order, so the
diagnostics do not depend on which process finished first.

Each job runs with the cyclic garbage collector paused (kdsl/gcpause.py): the readers build
large parse structures (pyparsing's, lark's, owlready2's) that live until the job ends, and
collecting them over and over was a third of their time (unified-planning's reading of the
kitting model: 1.0 s → 0.53 s; about 25 MB more at the peak).
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Callable

from kdsl.gcpause import gc_paused

Job = tuple[Callable[[Any], Any], Any]  # a function and its one argument

_PENDING: dict[str, Job] = {}  # the jobs of the pool being run, inherited by the forked workers


def workers() -> int:
    wanted = os.environ.get("KDSL_JOBS", "")
    if wanted.isdigit() and int(wanted) >= 1:
        return int(wanted)
    return min(2, os.cpu_count() or 1)


def run_jobs(jobs: dict[str, Job], meanwhile: Callable[[], None] | None = None) -> dict[str, Any]:
    """``{name: fn(arg)}`` for every job, in parallel when it pays; in ``jobs``' order.

    ``meanwhile`` is work of the calling process that needs no job's result: it runs while
    the workers read, instead of after them (or first, without workers).
    """
    n = min(workers(), len(jobs))
    if n <= 1 or sys.platform != "linux" or "fork" not in multiprocessing.get_all_start_methods():
        if meanwhile is not None:
            meanwhile()
        return {name: _call(fn, arg) for name, (fn, arg) in jobs.items()}
    _PENDING.clear()
    _PENDING.update(jobs)
    try:
        with ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("fork")) as pool:
            futures = {name: pool.submit(_run, name) for name in jobs}
            if meanwhile is not None:
                meanwhile()
            return {name: future.result() for name, future in futures.items()}
    finally:
        _PENDING.clear()


def _run(name: str) -> Any:
    fn, arg = _PENDING[name]
    return _call(fn, arg)


def _call(fn: Callable[[Any], Any], arg: Any) -> Any:
    with gc_paused():
        return fn(arg)
