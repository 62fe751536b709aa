"""Consistency stage, SQL expectations: the model through the relational lowering (``kdsl.lower.relational``).

In every dialect's ``schema.sql``: each class ``C`` the table ``C``, each many-valued attribute
its link table ``hasC_A``, kdsl's own tables and the tables other targets add (the CRCL
``CommandTemplate``), and the pose views when the model follows NIST's pose convention; in
SQLite, where the schema is run, each single-valued attribute also its column ``hasC_A``.
Each scenario has ``<s>-world.sql`` in every dialect; run in SQLite, every world instance is a
row of its hierarchy's root table with its class. SQLite and MySQL compare identifiers
without case, so tables (per dialect) and columns (per table) are one to one without case.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.consistency.expect import Element, Expectations
from kdsl.consistency.read_sql import COLUMN, OBJECT, SQLITE, TABLE, VIEW, WORLD
from kdsl.consistency.worlds import instances
from kdsl.lower.relational import CLASS_COLUMN, KEY, Relational, Table


def _pose_views(rel: Relational) -> tuple[str, ...]:
    from kdsl.emit.sql.views import VIEW_NAMES

    try:
        from kdsl.lower.pose_names import pose_names
    except ImportError:  # before the pose lowering had a module of its own
        from kdsl.lower.relational import pose_names  # type: ignore[attr-defined,no-redef]
    return tuple(VIEW_NAMES) if pose_names(rel) else ()


def expect_sql(model: ir.Model) -> Expectations:
    from kdsl.emit.sql.dialects import DIALECTS

    rel = Relational(model)
    ex = Expectations("sql")
    top = Element("model", model.ontology.name if model.ontology else "model", model.ontology.span if model.ontology else None)
    ex.default_element = top
    views = _pose_views(rel)
    for d in DIALECTS:
        schema = f"sql/{d}/schema.sql"
        ex.file_elements[schema] = top
        for t in rel.all_tables:
            element = _table_element(t, top)
            ex.expect(element, TABLE, f"{d}/{t.name}", f"a table of {schema}", file=schema, namespace=f"tables of {d}", fold=True)
            if d == SQLITE:
                owners = _column_elements(rel, t)  # built once a table: each column is a lookup
                for c in t.columns:
                    owner = owners.get(c.name, element)
                    ex.expect(owner, COLUMN, f"{d}/{t.name}.{c.name}", f"a column of table {t.name} in {schema}", file=schema, namespace=f"columns of {d}/{t.name}", fold=True)
        for v in views:
            ex.expect(top, VIEW, f"{d}/{v}", f"a view of {schema}", file=schema, namespace=f"tables of {d}", fold=True)
        for s in model.scenarios:
            path = f"sql/{d}/{s.name}-world.sql"
            scenario = Element("scenario", s.name, s.span)
            ex.file_elements[path] = scenario
            ex.expect(scenario, WORLD, f"{d}/{s.name}", f"a world script ({path})", file=path)
            if d != SQLITE:
                continue
            for inst in instances(s):
                if inst.cls in rel.classes:
                    ex.expect(
                        Element("instance", f"{s.name}/{inst.name}", inst.span), OBJECT, f"{s.name}/{inst.name}",
                        f"a row of {path} run in SQLite", file=path, detail=inst.cls, detail_what="class",
                        namespace=f"world of scenario {s.name}",
                    )  # fmt: skip
    ex.claim(TABLE, "table", show=_dialect_label)
    ex.claim(VIEW, "view", show=_dialect_label)
    ex.claim(COLUMN, "column", show=_column_label)
    ex.claim(WORLD, "world script", show=_dialect_label)
    ex.claim(OBJECT, "world row", show=_object_label)
    return ex


def _table_element(t: Table, top: Element) -> Element:
    if t.kind == "class" and t.cls:
        return Element("class", t.cls, t.span)
    if t.kind == "link" and t.cls and t.attribute:
        return Element("attribute", f"{t.cls}.{t.attribute}", t.span)
    return top


def _column_elements(rel: Relational, t: Table) -> dict[str, Element]:
    """The attribute each column of a class table comes from (the first declared, if several)."""
    if t.kind != "class" or t.cls is None:
        return {}
    out: dict[str, Element] = {}
    for a in rel.classes[t.cls].attributes:
        column = rel.slot(t.cls, a).column
        if column is not None and column not in (KEY, CLASS_COLUMN):
            out.setdefault(column, Element("attribute", f"{t.cls}.{a.name}", a.span))
    return out


def _dialect_label(key: str) -> str:
    dialect, _, name = key.partition("/")
    return f"'{name}' ({dialect})"


def _column_label(key: str) -> str:
    dialect, _, rest = key.partition("/")
    table, _, column = rest.rpartition(".")
    return f"'{column}' of table '{table}' ({dialect})"


def _object_label(key: str) -> str:
    scenario, _, name = key.partition("/")
    return f"'{name}' of the world of scenario '{scenario}'"
