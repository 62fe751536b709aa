"""Lowering for SQL: a scenario's world instances as table rows, in foreign-key order.

Each instance (nested ones too, which have names of their own) gives one row in the table of
its class and in each ancestor's, root first; its many-valued attributes give link-table rows.
Rows are grouped by object and ordered so that every object comes after the objects its
foreign keys name (a topological order of the reference graph, found with Tarjan's algorithm
in declaration order, which keeps the order stable). Objects that name each other in a cycle —
the workstation located relative to itself, a gripper holding a part that is located relative
to the gripper — form one group, which the SQL emitter inserts with foreign-key checks
deferred to the group's end. Link rows come last, when every object exists.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from decimal import Decimal

from kdsl import ir
from kdsl.lower.relational import CLASS_COLUMN, KEY, OWNER, POSITION, VALUE, Relational, Slot

Cell = None | str | bool | int | Decimal


@dataclass(frozen=True)
class Row:
    table: str
    columns: tuple[str, ...]
    values: tuple[Cell, ...]


@dataclass(frozen=True)
class Group:
    objects: tuple[str, ...]
    rows: tuple[Row, ...]
    cyclic: bool


@dataclass(frozen=True)
class World:
    scenario: str
    groups: tuple[Group, ...]
    links: tuple[Row, ...]

    @property
    def objects(self) -> int:
        return sum(len(g.objects) for g in self.groups)

    @property
    def rows(self) -> list[Row]:
        return [r for g in self.groups for r in g.rows] + list(self.links)


@dataclass
class _Object:
    instance: ir.Instance
    cells: dict[tuple[str, str], Cell] = field(default_factory=dict)  # (table, column) → value
    refs: list[str] = field(default_factory=list)  # names its foreign-key columns hold
    links: list[Row] = field(default_factory=list)


def world_rows(rel: Relational, scenario: ir.Scenario) -> World:
    objects = _flatten(rel, scenario.world)
    by_name: dict[str, int] = {}
    for i, o in enumerate(objects):
        by_name.setdefault(o.instance.name, i)
    edges = [[by_name[r] for r in o.refs if r in by_name] for o in objects]
    groups = []
    for component in strongly_connected(edges):
        members = sorted(component)
        cyclic = len(members) > 1 or members[0] in edges[members[0]]
        rows = tuple(r for i in members for r in _rows(rel, objects[i]))
        groups.append(Group(tuple(objects[i].instance.name for i in members), rows, cyclic))
    links = tuple(r for o in objects for r in o.links)
    return World(scenario.name, tuple(groups), links)


def _rows(rel: Relational, o: _Object) -> list[Row]:
    inst = o.instance
    rows = []
    for depth, table_name in enumerate(rel.chain(inst.cls)):
        table = rel.table_map[table_name]
        columns: list[str] = [KEY]
        values: list[Cell] = [inst.name]
        if depth == 0:
            columns.append(CLASS_COLUMN)
            values.append(inst.cls)
        for c in table.columns:
            if (table_name, c.name) in o.cells:
                columns.append(c.name)
                values.append(o.cells[(table_name, c.name)])
        rows.append(Row(table_name, tuple(columns), tuple(values)))
    return rows


def _flatten(rel: Relational, world: tuple[ir.Instance, ...]) -> list[_Object]:
    """Every instance of the world, nested ones included, in depth-first declaration order."""
    out: list[_Object] = []
    stack: list[ir.Instance] = list(reversed(world))
    while stack:
        inst = stack.pop()
        if inst.cls not in rel.classes:  # an unknown class: the semantic rules report it
            continue
        o = _Object(inst)
        out.append(o)
        nested: list[ir.Instance] = []
        positions: dict[str, int] = {}  # a many-valued attribute may be given on several lines
        for s in inst.slots:
            slot = rel.find_slot(inst.cls, s.attribute)
            if slot is None:  # an unknown attribute: reported by the rules
                continue
            if slot.many:
                items = s.value.items if isinstance(s.value, ir.ListValue) else (s.value,)
                for item in items:
                    position = positions[slot.table] = positions.get(slot.table, 0) + 1
                    cell = _cell(slot, item, nested)
                    o.links.append(Row(slot.table, (OWNER, POSITION, VALUE), (inst.name, position, cell)))
                continue
            value = s.value
            if isinstance(value, ir.ListValue):
                if len(value.items) != 1:  # a list for a single value: reported by the rules
                    continue
                value = value.items[0]
            cell = _cell(slot, value, nested)
            o.cells[(slot.table, slot.column)] = cell  # type: ignore[index]
            if slot.target is not None and isinstance(cell, str):
                o.refs.append(cell)
        stack.extend(reversed(nested))
    return out


def _cell(slot: Slot, value: ir.Value, nested: list[ir.Instance]) -> Cell:
    if isinstance(value, ir.Instance):
        nested.append(value)
        return value.name
    if isinstance(value, ir.Ref):  # an object's name, or an enumeration value
        return value.name
    if isinstance(value, ir.String):
        return value.value
    if isinstance(value, ir.Bool):
        return value.value
    if isinstance(value, ir.Number):
        return value.value
    return None  # a call or a nested list: not a world value; reported by the rules


def strongly_connected(edges: list[list[int]]) -> list[list[int]]:
    """Tarjan's strongly connected components, iteratively, successors before predecessors.

    Nodes are visited in index order and successors in list order, so the result is
    deterministic; each component comes after every component it has an edge to.
    """
    index: dict[int, int] = {}
    low: dict[int, int] = {}
    on_stack: set[int] = set()
    stack: list[int] = []
    out: list[list[int]] = []
    counter = 0
    for root in range(len(edges)):
        if root in index:
            continue
        work = [(root, 0)]
        while work:
            v, i = work.pop()
            if i == 0:
                index[v] = low[v] = counter
                counter += 1
                stack.append(v)
                on_stack.add(v)
            recurse = False
            for j in range(i, len(edges[v])):
                w = edges[v][j]
                if w not in index:
                    work.append((v, j + 1))
                    work.append((w, 0))
                    recurse = True
                    break
                if w in on_stack:
                    low[v] = min(low[v], index[w])
            if recurse:
                continue
            if low[v] == index[v]:
                component = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    component.append(w)
                    if w == v:
                        break
                out.append(component)
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[v])
    return out
