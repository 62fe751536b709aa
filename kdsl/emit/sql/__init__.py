"""SQL emitter: DDL and world data for SQLite, PostgreSQL and MySQL/MariaDB, from one lowering."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

from kdsl import ir
from kdsl.diagnostics import Diagnostic, Diagnostics
from kdsl.emit.base import Emitter, register
from kdsl.emit.sql.dialects import DIALECTS, Dialect
from kdsl.emit.sql.views import VIEW_NAMES, RowInserts, pose_view, schema_view, world_view
from kdsl.lower.pose_names import pose_names
from kdsl.lower.relational import Relational, lower
from kdsl.lower.sql_names import check_names
from kdsl.lower.world_rows import World, world_rows


@dataclass(frozen=True)
class Schema:
    text: str
    hash: str


@register
class SqlEmitter(Emitter):
    """Relational schema and world data, NIST's scheme (kittingInstances.owlCreateTable.sql).

    For each dialect D in sqlite, postgresql, mysql:

    * ``sql/D/schema.sql``: each class C becomes a table C keyed by ``_NAME`` (class-table
      inheritance: a subclass's ``_NAME`` is a foreign key to its parent's; the root table
      holds the concrete class in ``_CLASS``); each single-valued attribute a of C the
      column ``hasC_a`` — NOT NULL when required, a CHECK for restrictions and
      enumerations, a foreign key to the target's ``_NAME`` when class-typed; each
      many-valued attribute the link table ``hasC_a(_OWNER, _POSITION, _VALUE)``. The
      views ``DirectPose`` and ``ComposedPose`` give every object's pose relative to its
      reference object and composed along the RefObjectName chain (a recursive CTE). Last,
      the schema hash in ``_kdsl_schema``.
    * ``sql/D/<scenario>-world.sql``: one transaction that stamps ``_kdsl_world``, empties
      the tables and inserts every world instance (nested ones too), each object after
      the objects it names, cycles with foreign-key checks deferred, link rows last.
    """

    name = "sql"
    description = "SQL DDL and world data for SQLite, PostgreSQL and MySQL/MariaDB"

    def check(self, model: ir.Model, diags: Diagnostics) -> None:
        rel = lower(model)
        reserved = VIEW_NAMES if pose_names(rel) else ()
        for clash in check_names(rel, reserved):
            diags.add(Diagnostic(clash.code, clash.message, clash.span, hint=clash.hint))

    def emit(self, model: ir.Model) -> dict[str, str]:
        rel = lower(model)
        worlds = [world_rows(rel, scenario) for scenario in model.scenarios]
        out: dict[str, str] = {}
        for d in DIALECTS.values():
            schema = self.schema(rel, d)
            out[f"sql/{d.name}/schema.sql"] = schema.text
            insert = RowInserts(d)  # the worlds share most row shapes and values
            for world in worlds:
                out[f"sql/{d.name}/{world.scenario}-world.sql"] = self.world(rel, d, world, schema.hash, insert)
        return out

    def schema(self, rel: Relational, d: Dialect) -> Schema:
        """The schema script and its hash (of its statements, so comments do not count)."""
        p = pose_names(rel)
        poses = pose_view(rel, d, p) if p else None
        name = model_name(rel.model)
        body = self.render("schema.sql.j2", **schema_view(rel, d, poses, name, None))
        digest = schema_hash(body)
        return Schema(self.render("schema.sql.j2", **schema_view(rel, d, poses, name, digest)), digest)

    def world(self, rel: Relational, d: Dialect, world: World, digest: str, insert: RowInserts | None = None) -> str:
        return self.render("world.sql.j2", **world_view(rel, d, world, digest, insert))


def model_name(model: ir.Model) -> str:
    return model.ontology.name if model.ontology else "model"


def schema_hash(script: str) -> str:
    """SHA-256 of the script without its comment lines (the emitter writes only whole-line comments)."""
    lines = [line for line in script.splitlines() if line and not line.startswith("--")]
    return hashlib.sha256("\n".join(lines).encode("utf-8")).hexdigest()
