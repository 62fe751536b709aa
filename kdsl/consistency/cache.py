"""Consistency stage: a content-addressed cache of what the independent readers found.

Reading generated files back is the slow part of ``kdsl check`` (unified-planning's and
xmlschema's parsers, owlready2); the readers are deterministic, so what one found for given
bytes it finds again. Each reading is stored under the SHA-256 of the reader's name, the
versions of kdsl, of the readers' code and of the tool, and the texts it read, as JSON of an
:class:`~kdsl.consistency.inventory.Inventory` (names and reload failures, no model spans —
those come from the model at every run). A file that changed is read again; one that did not
costs a hash.

The folder is ``$KDSL_CACHE_DIR``, else ``$XDG_CACHE_HOME/kdsl``, else ``~/.cache/kdsl``;
``KDSL_NO_CACHE=1`` switches the cache off. A cache that cannot be written is no error.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable, Sequence, TypeVar

from kdsl import __version__
from kdsl.consistency.inventory import Inventory
from kdsl.resources import cache_home

KEEP = 512  # entries kept; the oldest are removed beyond this
FORMAT = "1"  # bump when the Inventory's JSON changes


def cache_dir() -> Path | None:
    if os.environ.get("KDSL_NO_CACHE", "").lower() in ("1", "true", "yes"):
        return None
    return cache_home() / "consistency"


@lru_cache(maxsize=1)
def code_version() -> str:
    """A hash of kdsl's own code, so that a changed reader never meets an old reading.

    The whole package is hashed (a few milliseconds), not only the readers: a reading such as
    the OWL → PDDL comparison depends on code in other stages too.
    """
    package = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for p in sorted(package.rglob("*.py")):
        h.update(p.relative_to(package).as_posix().encode("utf-8") + b"\0" + p.read_bytes())
    return h.hexdigest()[:16]


def key(reader: str, version: str, texts: Sequence[str]) -> str:
    h = hashlib.sha256()
    for part in (FORMAT, __version__, code_version(), reader, version):
        h.update(part.encode("utf-8") + b"\0")
    for text in texts:
        h.update(hashlib.sha256(text.encode("utf-8")).digest())
    return h.hexdigest()


T = TypeVar("T")


def cached(reader: str, version: str, texts: Sequence[str], read: Callable[[], Inventory]) -> Inventory:
    """``read()``'s inventory, from the cache when these texts were read before by this reader."""
    return cached_value(reader, version, texts, read, Inventory.to_json, Inventory.from_json)


def cached_value(
    reader: str,
    version: str,
    texts: Sequence[str],
    compute: Callable[[], T],
    encode: Callable[[T], Any],
    decode: Callable[[Any], T],
) -> T:
    """``compute()``, or what it gave before for the same reader, version and texts."""
    folder = cache_dir()
    if folder is None:
        return compute()
    path = folder / f"{key(reader, version, texts)}.json"
    try:
        value = decode(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, KeyError, TypeError):
        pass
    else:
        try:
            os.utime(path)  # recently used: pruned last
        except OSError:
            pass
        return value
    value = compute()
    _store(folder, path, encode(value))
    return value


def _store(folder: Path, path: Path, data: Any) -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".json")
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(data, fh, sort_keys=True)
        os.replace(tmp, path)
        _prune(folder)
    except OSError:
        pass


def _prune(folder: Path) -> None:
    entries = list(folder.glob("*.json"))
    if len(entries) <= KEEP:
        return
    entries.sort(key=lambda p: p.stat().st_mtime)
    for p in entries[: len(entries) - KEEP]:
        try:
            p.unlink()
        except OSError:
            pass
