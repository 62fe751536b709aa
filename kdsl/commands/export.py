"""CLI stage: ``kdsl export yaml|dsl MODEL_DIR --out DIR`` writes a model in the other spelling.

One output file per model file, in the same folder layout, imports rewritten to the new file
names, comments carried over; the output is deterministic, so a committed twin (such as
models/kitting-yaml/) can be checked for being in sync. The export only reads the model (the
semantic rules are not run): what it writes loads back to equal IR.
"""


import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import typer

from kdsl.diagnostics import Diagnostics, SourceCache
from kdsl.frontend.files import FileItems
from kdsl.frontend.loader import ENTRY_NAMES, load_model

MODEL_SUFFIXES = (".kdsl", ".yaml", ".yml")


@dataclass
class Export:
    files: dict[str, str] = field(default_factory=dict)  # relative path → text
    inputs: list[Path] = field(default_factory=list)  # the model files read
    diagnostics: Diagnostics = field(default_factory=Diagnostics)
    sources: SourceCache = field(default_factory=SourceCache)

    @property
    def ok(self) -> bool:
        return not self.diagnostics.has_errors and bool(self.files)


def _read(path: Path, text: str, diags: Diagnostics) -> FileItems:
    if path.suffix in (".yaml", ".yml"):
        from kdsl.frontend.yaml_front import read_yaml

        return read_yaml(path, text, diags)
    from kdsl.frontend.dsl import read_dsl

    return read_dsl(path, text, diags)


def _renamed(rel: str, suffix: str) -> str:
    root, ext = os.path.splitext(rel)
    return root + suffix if ext in MODEL_SUFFIXES else rel


def export_model(model_dir: Path, spelling: str) -> Export:
    """The files of ``model_dir`` in ``spelling`` ('yaml' or 'dsl'), or the diagnostics of reading it."""
    loaded = load_model(model_dir)
    result = Export(diagnostics=loaded.diagnostics, sources=loaded.sources)
    if loaded.model is None or loaded.diagnostics.has_errors:
        return result
    from kdsl.frontend.comments import Comments  # here, not at the top: it imports yaml, which other commands need not

    suffix = ".yaml" if spelling == "yaml" else ".kdsl"
    write: Callable = _writer(spelling)
    files = sorted({f.resolve() for f in loaded.files})
    result.inputs = files
    root = Path(os.path.commonpath([f.parent for f in files]))
    for path in files:
        text = path.read_text(encoding="utf-8")
        if text.startswith("\ufeff"):
            text = text[1:]
        read = _read(path, text, Diagnostics())
        imports = [(_renamed(rel, suffix), span) for rel, span in read.imports]
        comments = Comments.of(text, yaml_file=path.suffix in (".yaml", ".yml"))
        rel = _renamed(path.relative_to(root).as_posix(), suffix)
        result.files[rel] = write(read.items, imports, comments)
    return result


def _writer(spelling: str) -> Callable:
    if spelling == "yaml":
        from kdsl.frontend.yaml_writer import file_to_yaml

        return file_to_yaml
    from kdsl.syntax.printer import write_dsl

    return write_dsl


def _is_model_folder(out: Path) -> bool:
    return not out.exists() or not any(out.iterdir()) or any((out / n).is_file() for n in ENTRY_NAMES)


def write_export(result: Export, out: Path) -> None:
    """Replace the model files in ``out`` atomically; other files there (generated/, notes) are kept."""
    from kdsl.build import existing_files, write_atomically

    keep = {rel: data for rel, data in existing_files(out).items() if not rel.endswith(MODEL_SUFFIXES)}
    write_atomically(out, result.files, keep)


def register(app: typer.Typer) -> None:
    export_app = typer.Typer(
        name="export",
        help="Write a model in the other spelling: YAML (kdsl export yaml) or the DSL (kdsl export dsl).",
        no_args_is_help=True,
    )
    app.add_typer(export_app, name="export")

    def run(spelling: str, model_dir: Path, out: Path, fmt) -> None:
        from kdsl.cli import EXIT_MODEL, fail_usage, report
        from kdsl.frontend.files import display_path

        if out.exists() and not out.is_dir():
            fail_usage(f"{display_path(out)} is not a folder")
        if not _is_model_folder(out):
            fail_usage(f"refusing to write into {display_path(out)}: it is not empty and holds no model")
        result = export_model(model_dir, spelling)
        report(result.diagnostics, result.sources, fmt)
        if not result.ok:
            raise typer.Exit(EXIT_MODEL)
        target = out.resolve()
        if any(target == f.parent or target in f.parents for f in result.inputs):
            fail_usage(f"refusing to write into {display_path(out)}: it holds the model being exported")
        try:
            write_export(result, out)
        except OSError as e:
            fail_usage(f"cannot write the output: {e}")
        typer.echo(f"wrote {len(result.files)} files to {display_path(out)}", err=True)

    from kdsl.cli import Format, FormatOpt, ModelDir

    OutOpt = typer.Option(..., "--out", help="The folder to write the model files to (created if missing).")

    @export_app.command("yaml")
    def export_yaml(model_dir: Path = ModelDir, out: Path = OutOpt, fmt: Format = FormatOpt) -> None:
        """Write the model as YAML: one .yaml file per model file, imports and comments kept."""
        run("yaml", model_dir, out, fmt)

    @export_app.command("dsl")
    def export_dsl(model_dir: Path = ModelDir, out: Path = OutOpt, fmt: Format = FormatOpt) -> None:
        """Write the model in the DSL: one .kdsl file per model file, imports and comments kept."""
        run("dsl", model_dir, out, fmt)
