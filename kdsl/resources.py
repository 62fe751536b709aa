"""Resource lookup: the grammar and templates, from a wheel install or from a source checkout; kdsl's cache folder."""

from __future__ import annotations

import os
import sys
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


def cache_home() -> Path:
    """kdsl's cache folder: ``$KDSL_CACHE_DIR``, else ``$XDG_CACHE_HOME/kdsl``, else ``~/.cache/kdsl``."""
    explicit = os.environ.get("KDSL_CACHE_DIR")
    if explicit:
        return Path(explicit)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "kdsl"


def lark_cache(name: str) -> str | bool:
    """Where lark keeps the compiled tables of the parser ``name`` (its ``cache`` option), or False.

    Building LALR tables costs a tenth of a second at every start, for a result that depends
    only on the grammar, the options and lark's version, whose hash lark writes in the file
    and checks when it loads it (a mismatch, or a file it cannot read, is rebuilt). The
    tables are kept even with ``KDSL_NO_CACHE``, which switches off the cache of what was read
    from a model (kdsl/consistency/cache.py): they hold nothing of a model. In the user's own
    cache folder, not lark's default in the shared temporary folder: lark loads the file with
    pickle.
    """
    folder = cache_folder("lark")
    if folder is None:
        return False
    return str(folder / f"{name}-py{sys.version_info[0]}.{sys.version_info[1]}.tables")


def cache_folder(name: str) -> Path | None:
    """The folder ``name`` of kdsl's cache folder, made if need be; None when it cannot be."""
    try:
        folder = cache_home() / name
        folder.mkdir(parents=True, exist_ok=True)
    except (OSError, RuntimeError):  # no home folder, or one that cannot be written: no cache
        return None
    return folder
