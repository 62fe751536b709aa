"""Consistency stage (``kdsl check``): generated output in sync, and all artifacts agreeing.

Two families of findings, both diagnostics:

* **in sync** (KD302): the committed ``generated/`` folder equals a fresh build, file by file;
  a stale file is shown as a short unified diff, with the hint that ``kdsl build`` fixes it.
  Only outputs are compared — editing a comment in the model changes no output and so no
  finding (the manifest's model hashes are informative, not compared).
* **cross-artifact** (KD301, KD303, KD304): see ``kdsl/consistency/artifacts.py``.
"""

from __future__ import annotations

import difflib
import json
from pathlib import Path

from kdsl import __version__
from kdsl.build import MANIFEST, BuildResult, default_out, existing_files, manifest_text
from kdsl.diagnostics import Diagnostics
from kdsl.emit.base import finish
from kdsl.frontend.files import display_path
from kdsl.ir import Span

DIFF_LINES = 24  # per stale file
DIFF_WIDTH = 200  # characters of a diff line shown


def check_all(result: BuildResult, model_dir: Path, out: Path | None = None, reason: bool = False) -> None:
    """Everything ``kdsl check`` adds to the semantic rules; findings go to result.diagnostics."""
    from kdsl.consistency.artifacts import check_artifacts

    out = out or default_out(model_dir)
    check_artifacts(result, result.diagnostics, reason=reason, out=out)
    check_in_sync(result, out, result.diagnostics)


def check_in_sync(result: BuildResult, out: Path, diags: Diagnostics) -> list[str]:
    """Compare a fresh build with the files in ``out``; return the stale relative paths."""
    shown = display_path(out)
    if not out.is_dir():
        diags.error(
            "KD302",
            f"{shown} does not exist: the model has never been built there",
            hint=f"run 'kdsl build' to create it",
        )
        return ["."]
    on_disk = existing_files(out)
    fresh = dict(result.files)
    stale: list[str] = []
    for rel in sorted(set(fresh) | set(on_disk)):
        if rel == MANIFEST:
            continue
        path = out / rel
        if rel not in on_disk:
            diags.error("KD302", f"{display_path(path)} is missing from the generated output", hint="run 'kdsl build'")
            stale.append(rel)
            continue
        if rel not in fresh:
            diags.error(
                "KD302",
                f"{display_path(path)} is not produced by the model any more",
                Span(file=display_path(path), line=1, column=1),
                hint="run 'kdsl build' (it removes files the model no longer produces)",
            )
            stale.append(rel)
            continue
        old = on_disk[rel].decode("utf-8", errors="replace")
        new = fresh[rel]
        if old != new and old.replace("\r\n", "\n") == new:
            stale.append(rel)
            diags.error(
                "KD302",
                f"{display_path(path)} has Windows line endings (CRLF); kdsl writes \\n, so it differs from a fresh build",
                Span(file=display_path(path), line=1, column=1),
                hint="git converted it on checkout: add '**/generated/** -text' to .gitattributes, or run 'kdsl build'",
            )
        elif old != new:
            stale.append(rel)
            diags.error(
                "KD302",
                f"{display_path(path)} is out of date with the model:\n{short_diff(old, new, display_path(path))}",
                Span(file=display_path(path), line=first_difference(old, new), column=1),
                hint="run 'kdsl build' (or 'kdsl check --fix') to regenerate it",
            )
    _check_manifest(result, out, on_disk, diags)
    return stale


def _check_manifest(result: BuildResult, out: Path, on_disk: dict[str, bytes], diags: Diagnostics) -> None:
    """The manifest must be the one kdsl writes for these outputs (catches hand edits).

    Its output hashes and target names must equal the fresh build's; its kdsl version and
    model file hashes are informative (a comment-only change alters a model hash and no
    output), so they are taken as recorded — but the file must still be exactly what kdsl
    writes with them, so an edit anywhere in it shows.
    """
    path = display_path(out / MANIFEST)
    raw = on_disk.get(MANIFEST)
    if raw is None:
        diags.error("KD302", f"{path} is missing", hint="run 'kdsl build'")
        return
    text = raw.decode("utf-8", errors="replace")
    try:
        recorded = json.loads(text)
    except ValueError as e:
        diags.error("KD302", f"{path} is not JSON: {e}", Span(file=path, line=getattr(e, "lineno", 1), column=getattr(e, "colno", 1)), hint="run 'kdsl build'")
        return
    if not isinstance(recorded, dict) or set(recorded) != {"kdsl_version", "model_files", "outputs"}:
        diags.error("KD302", f"{path} is not a kdsl manifest", Span(file=path, line=1, column=1), hint="run 'kdsl build'")
        return
    fresh = json.loads(manifest_text(result, out.parent))
    version = recorded["kdsl_version"]
    hint = "run 'kdsl build'" + (f" (the manifest was written by kdsl {version}, this is kdsl {__version__})" if version != __version__ else "")
    if recorded["outputs"] != fresh["outputs"]:
        old, new = recorded["outputs"], fresh["outputs"]
        changed = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k)) if isinstance(old, dict) else ["outputs"]
        diags.error(
            "KD302",
            f"{path} does not match the outputs ({', '.join(changed[:5])}" + (", ..." if len(changed) > 5 else "") + ")",
            Span(file=path, line=1, column=1),
            hint=hint,
        )
        return
    expected = finish(json.dumps({**fresh, "kdsl_version": version, "model_files": recorded["model_files"]}, indent=2, sort_keys=True))
    if text != expected:  # the layout build.manifest_text writes
        diags.error(
            "KD302",
            f"{path} is not as kdsl writes it:\n{short_diff(text, expected, path)}",
            Span(file=path, line=first_difference(text, expected), column=1),
            hint=hint,
        )
    elif version != __version__:
        diags.warning(
            "KD302",
            f"{path} was written by kdsl {version}; this is kdsl {__version__}, whose outputs are the same",
            Span(file=path, line=2, column=1),
            hint="'kdsl build' records this version",
        )


def first_difference(old: str, new: str) -> int:
    for no, (a, b) in enumerate(zip(old.splitlines(), new.splitlines()), start=1):
        if a != b:
            return no
    return min(len(old.splitlines()), len(new.splitlines())) + 1


def short_diff(old: str, new: str, name: str) -> str:
    lines = list(
        difflib.unified_diff(
            old.splitlines(), new.splitlines(), fromfile=f"{name} (committed)", tofile=f"{name} (model)", lineterm="", n=1
        )
    )
    if len(lines) > DIFF_LINES:
        lines = lines[:DIFF_LINES] + [f"... ({len(lines) - DIFF_LINES} more diff lines)"]
    lines = [line if len(line) <= DIFF_WIDTH else line[:DIFF_WIDTH] + " ..." for line in lines]
    return "\n".join("    " + line for line in lines)
