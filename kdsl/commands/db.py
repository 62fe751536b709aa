"""CLI: ``kdsl db load`` — create the world database schema and load a scenario into it."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

DEFAULT_DB = Path(".kdsl") / "world.sqlite"  # under the model folder; not in generated/, which builds replace

db_app = typer.Typer(
    name="db",
    help="The world database: the model's classes as SQL tables, a scenario's world as rows.",
    no_args_is_help=True,
)


def default_url(model_dir: Path) -> str:
    root = model_dir if model_dir.is_dir() else model_dir.parent
    path = (root / DEFAULT_DB).resolve()
    path.parent.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{path.as_posix()}"


@db_app.command("load")
def load(
    model_dir: Path = typer.Argument(..., metavar="MODEL_DIR", help="The model folder (holding model.kdsl or model.yaml), or a model file."),
    scenario: str = typer.Option(..., "--scenario", "-s", help="The scenario whose world to load."),
    db: Optional[str] = typer.Option(
        None,
        "--db",
        help="SQLAlchemy URL of the database: sqlite:///FILE, postgresql://USER@HOST/DB, mysql://USER@HOST/DB "
        "(default: the SQLite file MODEL_DIR/.kdsl/world.sqlite).",
    ),
    replace: bool = typer.Option(
        False, "--replace", help="If the database holds kdsl tables of another model version, replace them "
        "(the old ones go only once the new schema and world have loaded)."
    ),
    fmt: str = typer.Option("text", "--format", help="How to print diagnostics: text or json."),
) -> None:
    """Create the schema (if the database has none) and load the scenario's world, replacing
    the world the tables held. One transaction: on any error the database is unchanged.
    Loading the same scenario twice leaves the same data."""
    from kdsl import build as b
    from kdsl.cli import EXIT_MODEL, EXIT_USAGE, Format, fail_usage, report
    from kdsl.db.connect import DbError
    from kdsl.db.load import load_world
    from kdsl.diagnostics import Diagnostics
    from kdsl.lower.relational import lower

    try:
        form = Format(fmt)
    except ValueError:
        fail_usage(f"--format must be text or json, not '{fmt}'")
        return
    result = b.compile_model(model_dir, ["sql"])
    if not result.ok:
        report(result.diagnostics, result.sources, form)
        raise typer.Exit(EXIT_MODEL)
    model = result.model
    assert model is not None
    names = [s.name for s in model.scenarios]
    if scenario not in names:
        fail_usage(
            f"the model has no scenario '{scenario}'; its scenarios are: {', '.join(names) or '(none)'}"
        )
    url = db if db is not None else default_url(model_dir)
    try:
        loaded = load_world(lower(model), result.files, scenario, url, replace=replace)
    except DbError as e:
        diags = Diagnostics()
        diags.add(e.diagnostic())
        report(diags, result.sources, form)
        raise typer.Exit(EXIT_USAGE)
    report(result.diagnostics, result.sources, form)  # warnings, if any
    if form is Format.text:
        what = "created the schema and loaded" if loaded.created else "loaded"
        typer.echo(
            f"{what} scenario {loaded.scenario} ({loaded.objects} objects, {loaded.rows} rows) into {loaded.url}",
            err=True,
        )
    for note in loaded.notes:
        typer.echo(f"note: {note}", err=True)


def register(app: typer.Typer) -> None:
    app.add_typer(db_app, name="db")
