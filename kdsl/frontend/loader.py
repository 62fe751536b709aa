"""Front-end stage entry: a model folder or file → Model IR plus diagnostics."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from kdsl import ir
from kdsl.diagnostics import Diagnostics, SourceCache
from kdsl.frontend.dsl import read_dsl
from kdsl.frontend.files import assemble, display_path, link_loop, load_tree

ENTRY_NAMES = ("model.kdsl", "model.yaml", "model.yml")


@dataclass
class Loaded:
    model: ir.Model | None
    diagnostics: Diagnostics
    sources: SourceCache
    entry: Path | None
    files: list[Path]


def find_entry(target: Path) -> Path | None:
    try:
        if target.is_file() or link_loop(target):  # a loop: reported as unreadable when read
            return target
        for name in ENTRY_NAMES:
            candidate = target / name
            if candidate.is_file() or link_loop(candidate):
                return candidate
    except (OSError, ValueError):  # a name the file system refuses: reported as not found
        return None
    return None


def _exists(path: Path) -> bool:
    try:
        return path.exists()
    except (OSError, ValueError):
        return False


def _reader_for(path: Path):
    if path.suffix in (".yaml", ".yml"):
        from kdsl.frontend.yaml_front import read_yaml

        return read_yaml
    return read_dsl


def load_model(target: Path) -> Loaded:
    """Load the model at ``target``: a folder holding ``model.kdsl`` (or ``model.yaml``), or a file."""
    diags = Diagnostics()
    sources = SourceCache()
    entry = find_entry(target)
    if entry is None:
        if not _exists(target):
            diags.error("KD005", f"{display_path(target)} does not exist")
        else:
            diags.error(
                "KD013",
                f"no model in {display_path(target)}",
                hint=f"a model folder holds one of: {', '.join(ENTRY_NAMES)}",
            )
        return Loaded(None, diags, sources, None, [])
    files: list[Path] = []

    def read_any(path: Path, text: str, d: Diagnostics):
        files.append(path)
        return _reader_for(path)(path, text, d)

    items = load_tree(entry, read_any, diags, sources)
    model = assemble(items, diags)
    if not items and not diags.has_errors:
        from kdsl.ir import Span

        diags.error(
            "KD013",
            f"{display_path(entry)} defines nothing",
            Span(file=display_path(entry), line=1, column=1),
            hint="start with an 'ontology Name \"description\"' header",
        )
    return Loaded(model, diags, sources, entry, files)
