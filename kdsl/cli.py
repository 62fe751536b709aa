"""Command line (typer): ``kdsl build``, ``kdsl check`` and the commands other stages add.

Exit codes: 0 success; 1 the model has errors (or a check found a problem); 2 usage or
I/O error. Bad input never produces a Python traceback: every failure is a diagnostic.
"""

from __future__ import annotations

import importlib
import sys
from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from kdsl import __version__
from kdsl.diagnostics import Diagnostics, SourceCache, render_all, to_json

EXIT_OK, EXIT_MODEL, EXIT_USAGE = 0, 1, 2

app = typer.Typer(
    name="kdsl",
    help="Knowledge-driven toolchain for robot work cells: compile a cell model to OWL, XSD, PDDL, SQL and CRCL.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


class Format(str, Enum):
    text = "text"
    json = "json"


def report(diags: Diagnostics, sources: SourceCache, fmt: Format) -> None:
    """Print diagnostics (errors and warnings) to stderr, or as JSON to stdout."""
    items = diags.sorted()
    if fmt is Format.json:
        typer.echo(to_json(items))
        return
    if items:
        typer.echo(render_all(items, sources), err=True)
        n_err = sum(1 for d in items if d.is_error)
        n_warn = len(items) - n_err
        parts = []
        if n_err:
            parts.append(f"{n_err} error{'s' if n_err != 1 else ''}")
        if n_warn:
            parts.append(f"{n_warn} warning{'s' if n_warn != 1 else ''}")
        typer.echo(", ".join(parts), err=True)


IO_CODES = frozenset({"KD005"})  # a file that cannot be read at all: I/O, not the model


def failure_code(diags: Diagnostics, model_found: bool) -> int:
    """2 when the model could not be found or read (usage or I/O), else 1 for model errors."""
    if not model_found or any(d.is_error and d.code in IO_CODES for d in diags):
        return EXIT_USAGE
    return EXIT_MODEL


def fail_usage(message: str) -> None:
    typer.echo(f"kdsl: error: {message}", err=True)
    raise typer.Exit(EXIT_USAGE)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"kdsl {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Show the version and exit."),
) -> None:
    """kdsl compiles the knowledge model of a robot work cell into every representation it needs."""


ModelDir = typer.Argument(..., metavar="MODEL_DIR", help="The model folder (holding model.kdsl or model.yaml), or a model file.")
FormatOpt = typer.Option(Format.text, "--format", help="How to print diagnostics: text or json.")


@app.command()
def build(
    model_dir: Path = ModelDir,
    out: Optional[Path] = typer.Option(None, "--out", help="Output folder (default: MODEL_DIR/generated)."),
    target: Optional[list[str]] = typer.Option(
        None, "--target", "-t", help="Build only this target (repeatable): pddl, owl, xsd, sql, crcl or docs; the other targets' files are kept."
    ),
    fmt: Format = FormatOpt,
) -> None:
    """Compile the model and write every target's files to the output folder, atomically."""
    from kdsl import build as b

    try:
        result = b.build(model_dir, out, target)
    except KeyError as e:
        names = ", ".join(b.targets())
        fail_usage(f"unknown target {e.args[0]}; the targets are: {names}")
        return
    except b.OutputFolderError as e:
        fail_usage(f"refusing to write the output: {e}")
        return
    except OSError as e:
        fail_usage(f"cannot write the output: {e}")
        return
    report(result.diagnostics, result.sources, fmt)
    if not result.ok:
        raise typer.Exit(failure_code(result.diagnostics, result.entry is not None))
    if fmt is Format.text:
        dest = out or b.default_out(model_dir)
        written = [p for p in result.files if not target or result.owners.get(p) in target]
        kept = len(result.files) - len(written)
        note = f" (kept {kept} files of the other targets)" if kept else ""
        typer.echo(f"wrote {len(written)} files and the manifest to {b.shown(dest)}{note}", err=True)


@app.command()
def check(
    model_dir: Path = ModelDir,
    fix: bool = typer.Option(False, "--fix", help="Rebuild the generated output when it is out of date."),
    reason: bool = typer.Option(False, "--reason", help="Also run the HermiT reasoner on every ontology (needs Java)."),
    out: Optional[Path] = typer.Option(None, "--out", help="The generated folder to compare (default: MODEL_DIR/generated)."),
    fmt: Format = FormatOpt,
) -> None:
    """Check the model: semantic rules, target limits, agreement between the artifacts, and that the generated output is in sync.

    Exits 1 when anything is wrong; 'kdsl build' (or --fix) brings the generated output up to date."""
    from kdsl import build as b

    result = b.compile_model(model_dir)
    if result.ok:
        from kdsl.consistency import check_all

        check_all(result, model_dir, out, reason=reason)
    if fix and result.model is not None and not any(
        d.is_error and d.code != "KD302" for d in result.diagnostics
    ):
        if any(d.code == "KD302" for d in result.diagnostics):
            try:
                b.write_result(result, model_dir, out)
            except b.OutputFolderError as e:
                fail_usage(f"refusing to write the output: {e}")
            except OSError as e:
                fail_usage(f"cannot write the output: {e}")
            result.diagnostics.items = [d for d in result.diagnostics if d.code != "KD302"]
            typer.echo(f"rebuilt {b.shown(out or b.default_out(model_dir))}", err=True)
    report(result.diagnostics, result.sources, fmt)
    if not result.ok or result.diagnostics.has_errors:
        raise typer.Exit(failure_code(result.diagnostics, result.entry is not None))
    if fmt is Format.text:
        typer.echo("ok: the model is consistent and its generated output is in sync", err=True)


def _extension(module: str, attr: str):
    """An optional stage function, when that stage's module is present."""
    try:
        mod = importlib.import_module(module)
    except ModuleNotFoundError as e:
        if e.name == module:
            return None
        raise
    return getattr(mod, attr)


# Commands added by later stages (import, db, plan, run, ...): each module has register(app).
COMMAND_MODULES = ("kdsl.commands.export", "kdsl.commands.importer", "kdsl.commands.db", "kdsl.commands.run")
for _module in COMMAND_MODULES:
    _register = _extension(_module, "register")
    if _register is not None:
        _register(app)


def main() -> None:
    """Entry point of the ``kdsl`` console script: no traceback ever reaches the user."""
    try:
        app(standalone_mode=True)
    except SystemExit:
        raise
    except KeyboardInterrupt:
        typer.echo("kdsl: interrupted", err=True)
        sys.exit(130)
    except Exception as e:  # an internal error: say so plainly, with how to report it
        typer.echo(f"kdsl: internal error: {type(e).__name__}: {e}", err=True)
        typer.echo("this is a bug in kdsl; please report it with the model that caused it", err=True)
        sys.exit(3)
