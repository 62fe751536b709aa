"""Resource lookup: the grammar and templates, from a wheel install or from a source checkout."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


@lru_cache(maxsize=None)
def data_dir(name: str) -> Path:
    """``grammar`` or ``templates``: packaged copy first (wheel), else the checkout's top level."""
    for candidate in (_PACKAGE / "_data" / name, _PACKAGE.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"kdsl installation is incomplete: no '{name}' folder found")


def grammar_path() -> Path:
    return data_dir("grammar") / "kdsl.lark"


def templates_dir() -> Path:
    return data_dir("templates")
