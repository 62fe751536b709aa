"""Run-time support: pause Python's cyclic garbage collector while a stage builds long-lived data.

A compilation allocates a few hundred thousand objects (tokens, IR nodes, view models, text)
that nearly all live until it ends. With the collector on, each of its full collections walks
every one of them again and finds almost nothing to free: on the kitting model that was a
fifth of the build's CPU time (0.85 s → 0.66 s with the collector paused). Reference counting
still frees everything that is not in a cycle while the collector is paused; the few cycles
made meanwhile are collected once it runs again.
"""

from __future__ import annotations

import gc
from contextlib import contextmanager
from typing import Iterator


@contextmanager
def gc_paused() -> Iterator[None]:
    """Pause the cyclic collector for the ``with`` block (or a decorated function); nests."""
    if not gc.isenabled():  # an outer pause (or the program) has it off already
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        gc.enable()
