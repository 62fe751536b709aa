"""Build stage: load → check → emit every selected target → write ``generated/`` atomically.

The only stage that writes files. Output goes to a temporary folder beside the destination
and is swapped in with renames, so a failed build leaves the previous output untouched.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from kdsl import __version__, ir
from kdsl.diagnostics import Diagnostics, SourceCache
from kdsl.emit.base import Emitter, finish, targets
from kdsl.frontend.files import display_path
from kdsl.frontend.loader import load_model
from kdsl.gcpause import gc_paused

MANIFEST = "manifest.json"


@dataclass
class BuildResult:
    model: ir.Model | None
    diagnostics: Diagnostics
    sources: SourceCache
    files: dict[str, str] = field(default_factory=dict)  # relative path → text
    owners: dict[str, str] = field(default_factory=dict)  # relative path → target name
    model_files: list[Path] = field(default_factory=list)
    entry: Path | None = None
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.model is not None and not self.diagnostics.has_errors


def select_targets(names: list[str] | None) -> dict[str, Emitter]:
    all_targets = targets()
    if not names:
        return all_targets
    unknown = [n for n in names if n not in all_targets]
    if unknown:
        raise KeyError(", ".join(unknown))
    return {n: t for n, t in all_targets.items() if n in names}


@gc_paused()  # a build's objects live until it ends: collecting them is wasted time
def compile_model(model_dir: Path, target_names: list[str] | None = None) -> BuildResult:
    """Everything but writing: returns the files each target would write, or the diagnostics."""
    from kdsl.check import check_model

    t0 = time.perf_counter()
    loaded = load_model(model_dir)
    result = BuildResult(loaded.model, loaded.diagnostics, loaded.sources, model_files=loaded.files, entry=loaded.entry)
    result.timings["parse"] = time.perf_counter() - t0  # reading, parsing, imports, assembly
    if loaded.model is None or loaded.diagnostics.has_errors:
        return result
    t0 = time.perf_counter()
    check_model(loaded.model, result.diagnostics, loaded.sources)
    result.timings["check"] = time.perf_counter() - t0
    selected = select_targets(target_names)
    rules_failed = result.diagnostics.has_errors
    for emitter in selected.values():
        # most targets' checks assume a model the rules accept; those that cope with any model
        # run anyway, so that one run reports every error (robot commands with the rest)
        if not rules_failed or emitter.checks_refused_models:
            emitter.check(loaded.model, result.diagnostics)
    if result.diagnostics.has_errors:
        return result
    for name, emitter in selected.items():
        t0 = time.perf_counter()
        for path, text in emitter.emit(loaded.model).items():
            if path in result.files:
                raise RuntimeError(f"targets {result.owners[path]} and {name} both write {path}")
            result.files[path] = text
            result.owners[path] = name
        result.timings[f"emit {name}"] = time.perf_counter() - t0
    return result


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def manifest_text(result: BuildResult, model_dir: Path) -> str:
    """``generated/manifest.json``: kdsl version, model file hashes, output hashes by target."""
    root = model_dir if model_dir.is_dir() else model_dir.parent
    model_files = {}
    for p in sorted(set(result.model_files)):
        try:
            rel = p.resolve().relative_to(root.resolve()).as_posix()
        except ValueError:
            rel = p.as_posix()
        model_files[rel] = sha256(p.read_bytes())
    outputs = {
        path: {"sha256": sha256(text.encode("utf-8")), "target": result.owners[path]}
        for path, text in sorted(result.files.items())
    }
    doc = {"kdsl_version": __version__, "model_files": model_files, "outputs": outputs}
    return finish(json.dumps(doc, indent=2, sort_keys=True))


def default_out(model_dir: Path) -> Path:
    return (model_dir if model_dir.is_dir() else model_dir.parent) / "generated"


class OutputFolderError(Exception):
    """The output folder cannot be replaced without losing files that are not kdsl's."""


def ensure_replaceable(out: Path, model_files: list[Path]) -> None:
    """Refuse an output folder whose replacement would destroy anything but a previous build.

    The build replaces the whole folder, so it must be new, empty, or a folder kdsl wrote
    (it holds a manifest.json), and it must not hold any file of the model itself.
    """
    if out.exists() and not out.is_dir():
        raise OutputFolderError(f"{display_path(out)} is a file, not a folder")
    real = out.resolve()
    for f in model_files:
        try:
            f.resolve().relative_to(real)
        except ValueError:
            continue
        raise OutputFolderError(
            f"{display_path(out)} holds the model file {display_path(f)}; the output folder is replaced "
            "whole on every build, so it must be a folder of its own (the default is MODEL_DIR/generated)"
        )
    if out.is_dir() and any(out.iterdir()) and not (out / MANIFEST).is_file():
        raise OutputFolderError(
            f"{display_path(out)} is not empty and was not written by kdsl (it has no {MANIFEST}); "
            "choose a new or empty folder, since a build replaces the folder's whole content"
        )


def write_atomically(out: Path, files: dict[str, str], keep: dict[str, bytes] | None = None) -> None:
    """Write ``files`` (and ``keep``, bytes of files carried over) as the new content of ``out``.

    The new tree is written to a sibling temporary folder, then swapped in by two renames;
    on any error the temporary folder is removed and ``out`` is as it was.
    """
    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.new-", dir=out.parent))
    try:
        for rel, data in sorted((keep or {}).items()):
            target = tmp / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
        for rel, text in sorted(files.items()):
            target = tmp / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            with open(target, "w", encoding="utf-8", newline="\n") as fh:
                fh.write(text)
        old = None
        if out.exists():
            old = out.parent / f".{out.name}.old-{os.getpid()}"
            if old.exists():
                shutil.rmtree(old)
            out.rename(old)
        tmp.rename(out)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def existing_files(out: Path) -> dict[str, bytes]:
    if not out.is_dir():
        return {}
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


def build(model_dir: Path, out: Path | None = None, target_names: list[str] | None = None) -> BuildResult:
    """Compile and, when there are no errors, write the output folder atomically."""
    result = compile_model(model_dir, target_names)
    if result.ok:
        write_result(result, model_dir, out, target_names)
    return result


def write_result(
    result: BuildResult, model_dir: Path, out: Path | None = None, target_names: list[str] | None = None
) -> None:
    """Write a successful compilation (and its manifest) to the output folder atomically.

    Raises OutputFolderError, before writing anything, when the folder is not safe to replace.
    """
    out = out or default_out(model_dir)
    ensure_replaceable(out, result.model_files)
    keep: dict[str, bytes] = {}
    if target_names:  # a partial build keeps the other targets' files from the last build
        selected = set(target_names)
        old_manifest = existing_files(out).get(MANIFEST)
        owners = json.loads(old_manifest)["outputs"] if old_manifest else {}
        for rel, data in existing_files(out).items():
            owner = owners.get(rel, {}).get("target")
            if rel != MANIFEST and owner is not None and owner not in selected and rel not in result.files:
                keep[rel] = data
                result.owners[rel] = owner
        for rel, data in keep.items():
            result.files.setdefault(rel, data.decode("utf-8"))
        keep = {}
    files = dict(result.files)
    files[MANIFEST] = manifest_text(result, model_dir)
    write_atomically(out, files, keep)


def shown(path: Path) -> str:
    return display_path(path)
