"""CLI: ``kdsl import xml FILE.xml --model MODEL_DIR`` — an XML world document → a scenario world.

Exit codes as everywhere: 0 written; 1 the document (or the model) has errors; 2 usage or I/O.
"""

from __future__ import annotations

import re
from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from kdsl.diagnostics import Diagnostics


class OutFormat(str, Enum):
    dsl = "dsl"
    yaml = "yaml"


import_app = typer.Typer(
    name="import",
    help="Bring documents written for other tools into a model (NIST XML instance files).",
    no_args_is_help=True,
)


def _scenario_name(path: Path) -> str:
    name = re.sub(r"[^A-Za-z0-9_]+", "_", path.stem).strip("_") or "imported"
    return name if not name[0].isdigit() else f"s_{name}"


@import_app.command("xml")
def import_xml_command(
    file: Path = typer.Argument(..., metavar="FILE", help="The XML instance document (NIST kittingInstances*.xml style)."),
    model_dir: Path = typer.Option(..., "--model", help="The model whose classes the document must fit."),
    fmt: OutFormat = typer.Option(OutFormat.dsl, "--format", help="Write the scenario in the DSL or in YAML."),
    scenario: Optional[str] = typer.Option(None, "--scenario", help="Name of the scenario (default: from the file name)."),
    out: Optional[Path] = typer.Option(None, "--out", help="Write to this file (default: standard output)."),
    diag_format: str = typer.Option("text", "--diagnostics", help="How to print diagnostics: text or json."),
) -> None:
    """Read an XML world document, check it against the model's XML Schema, write it as a scenario world."""
    from kdsl.cli import EXIT_MODEL, EXIT_USAGE, Format, fail_usage, report
    from kdsl.frontend.loader import load_model
    from kdsl.importer.writer import DSL_NAME, NotWritable
    from kdsl.importer.xml_import import XmlImporter, written

    if diag_format not in ("text", "json"):
        fail_usage("--diagnostics is text or json")
    shown_fmt = Format(diag_format)
    if not file.is_file():
        fail_usage(f"{file} is not a file")
    name = scenario or _scenario_name(file)
    if not DSL_NAME.match(name):
        fail_usage(f"'{name}' is not a scenario name (letters, digits, '_' and inner '-')")
    loaded = load_model(model_dir)
    if loaded.model is None or loaded.diagnostics.has_errors:
        report(loaded.diagnostics, loaded.sources, shown_fmt)
        raise typer.Exit(EXIT_MODEL if loaded.model is not None or model_dir.exists() else EXIT_USAGE)
    diags = Diagnostics()
    existing = next((s for s in loaded.model.scenarios if s.name == name), None)
    if existing is not None:
        diags.warning("KD102", f"the model already has a scenario {name}; the imported one would be a second definition",
                      existing.span, hint="give the import another name with --scenario, or merge its world into that scenario")
    importer = XmlImporter(loaded.model, file, diags)
    root = importer.run()
    text = None
    if root is not None:
        try:
            text = written(root, name, file, fmt.value, importer.xm, diags)
        except NotWritable as e:
            diags.error("KD606", e.message, e.span)
    if text is None or diags.has_errors:
        report(diags, loaded.sources, shown_fmt)
        raise typer.Exit(EXIT_MODEL)
    report(diags, loaded.sources, shown_fmt)  # warnings
    if out is None:
        typer.echo(text, nl=False)
    else:
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text(text, encoding="utf-8", newline="\n")
        except OSError as e:
            fail_usage(f"cannot write {out}: {e.strerror or e}")
        if shown_fmt is Format.text:
            typer.echo(f"wrote scenario {name} to {out}", err=True)


def register(app: typer.Typer) -> None:
    app.add_typer(import_app, name="import")
