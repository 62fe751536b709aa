"""SQL emitter, view models: the relational lowering with final quoted names and literals.

Everything a template shows is decided here — quoted identifiers, SQL types, CHECK
expressions, literals, statement order — per dialect; the templates in templates/sql/ only
lay the statements out.
"""

from __future__ import annotations

from dataclasses import dataclass

from kdsl.emit.sql.dialects import Dialect
from kdsl.lower.relational import (
    KEY,
    OBJECT_TABLE,
    SCHEMA_TABLE,
    WORLD_TABLE,
    Check,
    Relational,
    Table,
    constraint_name,
)
from kdsl.lower.pose_names import PoseNames
from kdsl.lower.world_rows import Row, World

DIRECT_POSE, COMPOSED_POSE = "DirectPose", "ComposedPose"
VIEW_NAMES = (DIRECT_POSE, COMPOSED_POSE)


@dataclass(frozen=True)
class ColumnView:
    name: str
    type: str
    not_null: bool


@dataclass(frozen=True)
class ConstraintView:
    name: str
    body: str  # "CHECK (...)" or "FOREIGN KEY (...) REFERENCES ..."


@dataclass(frozen=True)
class TableView:
    name: str
    comment: tuple[str, ...]
    columns: tuple[ColumnView, ...]
    primary_key: str
    constraints: tuple[ConstraintView, ...]


@dataclass(frozen=True)
class AlterView:
    table: str
    constraint: ConstraintView


@dataclass(frozen=True)
class InsertView:
    table: str
    columns: str
    values: str


def comment_lines(text: str | None) -> tuple[str, ...]:
    """A doc string as ``--`` comment lines: a line break in it cannot end the comment."""
    if not text:
        return ()
    return tuple(line.strip() for line in text.strip().splitlines())


def comment(text: str) -> str:
    """Text for the rest of one ``--`` comment line."""
    return " ".join(text.split())


def check_sql(d: Dialect, check: Check) -> str:
    col = d.ident(check.column)
    if check.values:
        return f"{col} IN ({', '.join(d.string(v) for v in check.values)})"
    return " AND ".join(f"{col} {op} {d.literal(v)}" for op, v in check.bounds)


def _foreign_key_sql(d: Dialect, column: str, target: str, target_column: str) -> str:
    return f"FOREIGN KEY ({d.ident(column)}) REFERENCES {d.ident(target)} ({d.ident(target_column)}){d.fk_suffix}"


def table_view(d: Dialect, table: Table) -> tuple[TableView, list[AlterView]]:
    columns = tuple(ColumnView(d.ident(c.name), d.types[c.type], not c.nullable) for c in table.columns)
    bodies = [(c.column, check_sql(d, c)) for c in table.checks]
    if d.boolean_check:
        bodies += [(c.name, f"{d.ident(c.name)} IN (0, 1)") for c in table.columns if c.type == "boolean"]
    constraints = [
        ConstraintView(d.ident(constraint_name("ck", table.name, column)), f"CHECK ({body})") for column, body in bodies
    ]
    alters: list[AlterView] = []
    for c in table.columns:
        if c.references is None:
            continue
        fk = ConstraintView(
            d.ident(constraint_name("fk", table.name, c.name)),
            _foreign_key_sql(d, c.name, c.references, c.target_column),
        )
        if d.inline_foreign_keys:
            constraints.append(fk)
        else:
            alters.append(AlterView(d.ident(table.name), fk))
    comment = comment_lines(table.doc)
    if table.kind == "link":
        comment = (f"{table.cls}.{table.attribute}: one row per value, in order.",) + comment
    view = TableView(
        d.ident(table.name),
        comment,
        columns,
        ", ".join(d.ident(k) for k in table.primary_key),
        tuple(constraints),
    )
    return view, alters


def insert_view(d: Dialect, table: str, columns: tuple[str, ...], values: tuple[object, ...]) -> InsertView:
    return InsertView(
        d.ident(table),
        ", ".join(d.ident(c) for c in columns),
        ", ".join(d.literal(v) for v in values),
    )


class RowInserts:
    """The INSERT views of a world's rows in one dialect, each quoted part written once.

    A world's thousands of rows have a few dozen shapes (a table and its columns) and repeat
    many values (names, coordinates, 0 and 1), so the quoted table and column list of each
    shape and the literal of each value are kept. Values are keyed with their type:
    ``True == 1`` but their literals differ; equal decimals have one literal
    (``format_number`` writes 1.50 and 1.5 alike).
    """

    def __init__(self, d: Dialect) -> None:
        self.d = d
        self._heads: dict[tuple[str, tuple[str, ...]], tuple[str, str]] = {}
        self._literals: dict[tuple[type, object], str] = {}

    def __call__(self, row: Row) -> InsertView:
        head = self._heads.get((row.table, row.columns))
        if head is None:
            head = self._heads[(row.table, row.columns)] = (
                self.d.ident(row.table),
                ", ".join(self.d.ident(c) for c in row.columns),
            )
        return InsertView(head[0], head[1], ", ".join([self._literal(v) for v in row.values]))

    def _literal(self, value: object) -> str:
        key = (type(value), value)
        text = self._literals.get(key)
        if text is None:
            text = self._literals[key] = self.d.literal(value)
        return text


def schema_view(rel: Relational, d: Dialect, poses: dict | None, model_name: str, schema_hash: str | None) -> dict:
    tables: list[TableView] = []
    alters: list[AlterView] = []
    for t in rel.all_tables:
        view, more = table_view(d, t)
        tables.append(view)
        alters.extend(more)
    static = [
        insert_view(d, t.name, tuple(c.name for c in t.columns), row) for t in rel.tables if t.kind == "extra" for row in t.rows
    ]
    objects = [(t.name, "table") for t in rel.all_tables] + ([(v, "view") for v in VIEW_NAMES] if poses else [])
    registry = [insert_view(d, OBJECT_TABLE, ("position", "name", "kind"), (i, n, k)) for i, (n, k) in enumerate(objects, 1)]
    marker = insert_view(d, SCHEMA_TABLE, ("schema_hash", "model"), (schema_hash, model_name)) if schema_hash else None
    return {
        "dialect": d,
        "model": comment(model_name),
        "tables": tables,
        "alters": alters,
        "poses": poses,
        "static": static,
        "objects": registry,
        "marker": marker,
    }


def world_view(rel: Relational, d: Dialect, world: World, schema_hash: str, insert: RowInserts | None = None) -> dict:
    """The view of a world script; ``insert`` may be shared by the worlds of one dialect."""
    clear = [d.ident(t.name) for t in reversed(rel.tables) if t.kind in ("class", "link")]
    insert = insert or RowInserts(d)
    groups = [
        {"objects": comment(", ".join(g.objects)), "cyclic": g.cyclic, "rows": [insert(r) for r in g.rows]}
        for g in world.groups
    ]
    return {
        "dialect": d,
        "scenario": comment(world.scenario),
        "world_table": d.ident(WORLD_TABLE),
        "stamp": insert_view(d, WORLD_TABLE, ("scenario", "schema_hash"), (world.scenario, schema_hash)),
        "clear": clear,
        "groups": groups,
        "links": [insert(r) for r in world.links],
        "counts": {"objects": world.objects, "rows": len(world.rows)},
    }


def pose_view(rel: Relational, d: Dialect, p: PoseNames) -> dict:
    """Quoted names for the pose views (templates/sql/poses.sql.j2)."""
    q = d.ident
    return {
        "direct": q(DIRECT_POSE),
        "composed": q(COMPOSED_POSE),
        "key": q(KEY),
        "f": d.float_cast,
        "solid": q(p.solid.table),
        "primary": q(p.solid.column),  # type: ignore[arg-type]
        "location": q(p.ref.table),
        "ref": q(p.ref.column),  # type: ignore[arg-type]
        "pose": q(p.point.table),
        "point": q(p.point.column),  # type: ignore[arg-type]
        "x_axis": q(p.x_axis.column),  # type: ignore[arg-type]
        "z_axis": q(p.z_axis.column),  # type: ignore[arg-type]
        "point_table": q(p.xyz[0].table),
        "xyz": [q(s.column) for s in p.xyz],  # type: ignore[arg-type]
        "x_table": q(p.x_ijk[0].table),
        "x_ijk": [q(s.column) for s in p.x_ijk],  # type: ignore[arg-type]
        "z_table": q(p.z_ijk[0].table),
        "z_ijk": [q(s.column) for s in p.z_ijk],  # type: ignore[arg-type]
        "c": {n: q(n) for n in "name ref root depth x y z vxx vxy vxz vyx vyy vyz vzx vzy vzz".split()},
    }
