"""The CRCL command tables of the kitting model, checked against NIST's own CRCL schema.

The oracle reads NIST's CRCLCommands.xsd and DataPrimitives.xsd with ElementTree, not with
kdsl's reader, and checks every row of ``crcl/commands.csv`` against it: the command is a
concrete MiddleCommand type, every element belongs to it in schema order, required elements
are there as often as the schema says, and each value fits the element's type. A second
oracle instantiates every row and validates the program with xmlschema.
"""

from __future__ import annotations

import csv
import hashlib
import io
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from decimal import Decimal
from pathlib import Path

import pytest
import xmlschema

from kdsl.build import compile_model
from kdsl.crcl.template import Field, format_fields, parse_fields
from tests.conftest import KITTING, NIST_2013, REFERENCE, ROOT, golden

CRCL_SCHEMAS = REFERENCE / "crcl" / "7f514974" / "schemas"
XS = "{http://www.w3.org/2001/XMLSchema}"
DATA = ROOT / "tests" / "data" / "crcl"


# ------------------------------------------------------------------ an independent XSD reader


def _read_xsd(paths: list[Path]):
    complex_types: dict[str, dict] = {}
    simple_types: dict[str, dict] = {}
    for path in paths:
        root = ET.parse(path).getroot()
        for ct in root.findall(f"{XS}complexType"):
            ext = ct.find(f"{XS}complexContent/{XS}extension")
            elements = []
            if ext is not None:
                for e in ext.iter(f"{XS}element"):
                    mx = e.get("maxOccurs", "1")
                    elements.append(
                        (e.get("name"), e.get("type"), int(e.get("minOccurs", "1")), None if mx == "unbounded" else int(mx))
                    )
            complex_types[ct.get("name")] = {
                "base": ext.get("base") if ext is not None else None,
                "abstract": ct.get("abstract") == "true",
                "elements": elements,
            }
        for st in root.findall(f"{XS}simpleType"):
            r = st.find(f"{XS}restriction")
            facets = {child.tag[len(XS):]: child.get("value") for child in r} if r is not None else {}
            simple_types[st.get("name")] = {
                "base": r.get("base") if r is not None else None,
                "facets": {k: v for k, v in facets.items() if k != "enumeration"},
                "enum": [c.get("value") for c in r.findall(f"{XS}enumeration")] if r is not None else [],
            }
    return complex_types, simple_types


@pytest.fixture(scope="module")
def nist(reference):
    return _read_xsd([CRCL_SCHEMAS / "CRCLCommands.xsd", CRCL_SCHEMAS / "DataPrimitives.xsd"])


def _chain(name: str, complex_types) -> list[str]:
    out = []
    while name in complex_types:
        out.append(name)
        name = complex_types[name]["base"]
    return out


def _middle_commands(complex_types) -> dict[str, list]:
    """Command name → its own elements (below MiddleCommandType), in schema order."""
    out = {}
    for name, t in complex_types.items():
        chain = _chain(name, complex_types)
        if "MiddleCommandType" in chain[1:] and not t["abstract"]:
            own = []
            for ancestor in reversed(chain[: chain.index("MiddleCommandType")]):
                own.extend(complex_types[ancestor]["elements"])
            out[name[: -len("Type")]] = own
    return out


# ------------------------------------------------------------------ the kitting model's tables


@pytest.fixture(scope="module")
def build():
    result = compile_model(KITTING, ["crcl"])
    assert result.ok, [d.message for d in result.diagnostics]
    return result


@pytest.fixture(scope="module")
def rows(build):
    return list(csv.DictReader(io.StringIO(build.files["crcl/commands.csv"])))


def _nist_actions() -> list[str]:
    text = (NIST_2013 / "PDDLplans" / "domain-fluents.pddl").read_text(encoding="utf-8")
    return re.findall(r"\(:action\s+([\w-]+)", text)


def test_all_ten_actions_of_nist_have_a_sequence(rows, reference):
    actions = _nist_actions()
    assert len(actions) == 10
    steps: dict[str, list[int]] = {}
    for r in rows:
        steps.setdefault(r["action"], []).append(int(r["step"]))
    assert sorted(steps) == sorted(actions)
    for action, numbers in steps.items():
        assert numbers == list(range(1, len(numbers) + 1)), action


def test_actions_that_move_objects_move_and_grasp(rows):
    """Every action with an object to move has a motion and a grasp or release (or tool change)."""
    by_action: dict[str, set[str]] = {}
    for r in rows:
        by_action.setdefault(r["action"], set()).add(r["command"])
    for action, commands in by_action.items():
        if action in ("look-for-part", "create-kit"):  # knowledge-only actions: no motion
            assert "MoveTo" not in commands
            continue
        assert "MoveTo" in commands, action
        assert commands & {"SetEndEffector", "OpenToolChanger", "CloseToolChanger"}, action


_POSE = re.compile(r"^(pose\([\w-]+\)|slot\([\w-]+, [\w-]+\)|above\(.+, [0-9]+(\.[0-9]+)?\))$")
_NUMBER = re.compile(r"^-?[0-9]+(\.[0-9]+)?$")


def _split(arguments: str) -> list[tuple[str, str]]:
    if not arguments:
        return []
    parts = re.split(r"; (?=[A-Z][A-Za-z]*=)", arguments)
    return [tuple(p.split("=", 1)) for p in parts]  # type: ignore[misc]


def _simple_ok(type_name: str, value: str, simple_types) -> bool:
    local = type_name.split(":")[-1]
    if type_name.startswith("xs:"):
        if local == "boolean":
            return value in ("true", "false")
        if local in ("double", "decimal", "float"):
            return bool(_NUMBER.match(value))
        if local in ("int", "long", "integer"):
            return bool(re.match(r"^-?[0-9]+$", value))
        if local == "string":
            return value.startswith('"') and value.endswith('"')
        if local in ("token", "NMTOKEN"):
            return bool(re.match(r"^[\w.-]+$|^name\([\w-]+\)$", value))
        return False
    st = simple_types[local]
    if st["enum"]:
        return value in st["enum"]
    if not _simple_ok(st["base"], value, simple_types):
        return False
    v = Decimal(value)
    f = st["facets"]
    return (
        ("minInclusive" not in f or v >= Decimal(f["minInclusive"]))
        and ("maxInclusive" not in f or v <= Decimal(f["maxInclusive"]))
        and ("minExclusive" not in f or v > Decimal(f["minExclusive"]))
        and ("maxExclusive" not in f or v < Decimal(f["maxExclusive"]))
    )


def _value_ok(type_name: str, value: str, nist) -> bool:
    complex_types, simple_types = nist
    local = type_name.split(":")[-1]
    if local in simple_types or type_name.startswith("xs:"):
        return _simple_ok(type_name, value, simple_types)
    if "PoseType" in _chain(local, complex_types):
        return bool(_POSE.match(value))
    if complex_types[local]["abstract"]:  # TransSpeed=TransSpeedRelativeType(Fraction=0.5)
        m = re.match(r"^(\w+)\((\w+)=(.*)\)$", value)
        if not m or local not in _chain(m.group(1), complex_types)[1:]:
            return False
        leaf = [e for e in complex_types[m.group(1)]["elements"] if e[0] == m.group(2)]
        return len(leaf) == 1 and _value_ok(leaf[0][1], m.group(3), nist)
    return False


def test_every_row_is_a_nist_command_with_valid_arguments(rows, nist):
    commands = _middle_commands(nist[0])
    assert {"MoveTo", "MoveThroughTo", "SetEndEffector", "Dwell", "Message", "SetTransSpeed"} <= set(commands)
    for r in rows:
        where = f"{r['action']} step {r['step']}"
        assert r["command"] in commands, where
        elements = commands[r["command"]]
        order = [e[0] for e in elements]
        given = _split(r["arguments"])
        names = [n for n, _ in given]
        assert [order.index(n) for n in names] == sorted(order.index(n) for n in names), where  # schema order
        for name, type_name, lo, hi in elements:
            count = names.count(name)
            assert count >= lo and (hi is None or count <= hi), f"{where}: {name} occurs {count} times"
        for name, value in given:
            type_name = next(e[1] for e in elements if e[0] == name)
            assert _value_ok(type_name, value, nist), f"{where}: {name}={value} does not fit {type_name}"
        if r["command"] == "MoveThroughTo":
            assert f"NumPositions={names.count('Waypoint')}" in r["arguments"], where


def test_every_row_instantiates_to_a_valid_crcl_program(build, reference):
    """All rows, with every pose bound, as one CRCLProgram: valid for NIST's CRCLProgramInstance.xsd."""
    from kdsl.crcl.program import Pose, instantiate, program
    from kdsl.emit.crcl import command_templates

    loaded_model = build.model
    down = (Decimal(0), Decimal(0), Decimal(-1))

    def resolver(term, bindings):  # any object: a pose that depends on its name, tool pointing down
        params = [getattr(term, f) for f in ("param", "kit", "part") if hasattr(term, f)]
        key = "/".join(bindings[p] for p in params)
        h = Decimal(int(hashlib.sha1(key.encode()).hexdigest()[:4], 16)) / 10000
        return Pose((h, -h, Decimal("0.5")), z_axis=down)

    commands = []
    for action in loaded_model.actions:
        bindings = {p.name: f"{p.name}_1" for p in action.params}
        templates = [t for t in command_templates(loaded_model) if t.action == action.name]
        commands.extend(instantiate(templates, bindings, resolver))
    text = program(commands, name="all-actions")
    schema = xmlschema.XMLSchema(str(CRCL_SCHEMAS / "CRCLProgramInstance.xsd"))
    schema.validate(text)
    assert text.count("<MiddleCommand ") == len(commands) == sum(len(a.commands) for a in loaded_model.actions)


def test_arguments_text_reads_back(rows):
    for r in rows:
        fields = parse_fields(r["arguments"])
        assert all(isinstance(f, Field) for f in fields)
        assert format_fields(fields) == r["arguments"]


def test_small_model_tables_are_golden(update_golden):
    result = compile_model(DATA / "good", ["crcl"])
    assert result.ok, [d.message for d in result.diagnostics]
    golden(DATA / "good.commands.csv", result.files["crcl/commands.csv"], update_golden)
    golden(DATA / "good.commands.md", result.files["docs/commands.md"], update_golden)


def test_docs_have_a_table_per_action(build):
    md = build.files["docs/commands.md"]
    for action in build.model.actions:
        section = md.split(f"\n## {action.name}\n", 1)[1].split("\n## ", 1)[0]
        table_rows = [line for line in section.splitlines() if re.match(r"^\| \d+ \|", line)]
        assert len(table_rows) == len(action.commands), action.name


_EMIT = """
import hashlib, sys
from pathlib import Path
from kdsl.build import compile_model
r = compile_model(Path(sys.argv[1]), ["crcl"])
for path, text in sorted(r.files.items()):
    print(path, hashlib.sha256(text.encode("utf-8")).hexdigest())
"""


def test_output_is_byte_deterministic(build):
    again = compile_model(KITTING, ["crcl"])
    assert again.files == build.files
    digests = set()
    for seed in ("1", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        out = subprocess.run(
            [sys.executable, "-c", _EMIT, str(KITTING)], cwd=ROOT, env=env, capture_output=True, text=True, check=True
        )
        digests.add(out.stdout)
    assert len(digests) == 1
    local = "".join(
        f"{p} {hashlib.sha256(t.encode('utf-8')).hexdigest()}\n" for p, t in sorted(build.files.items())
    )
    assert digests == {local}
    for text in build.files.values():
        assert "\r" not in text and text.endswith("\n") and not text.endswith("\n\n")


def _instances(values):
    from kdsl import ir

    for v in values:
        if isinstance(v, ir.Instance):
            yield v
            yield from _instances(s.value for s in v.slots)
        elif isinstance(v, ir.ListValue):
            yield from _instances(v.items)


def test_grasp_and_release_settings_fit_the_cells_end_effectors(build, rows):
    """CRCL: a positive Setting powers a two-state effector. The cell's effectors are vacuum cups,
    so an action that makes the robot hold something ends with suction on (1), one that makes
    it let go with suction off (0)."""
    model = build.model
    parents = {c.name: c.parent for c in model.classes}

    def lineage(name):
        while name:
            yield name
            name = parents.get(name)

    effectors = {
        i.cls for s in model.scenarios for i in _instances(s.world) if "EndEffector" in lineage(i.cls)
    }
    assert effectors and all("VacuumEffector" in lineage(c) for c in effectors), effectors
    settings = {}
    for r in rows:
        if r["command"] == "SetEndEffector":
            settings.setdefault(r["action"], []).append(r["arguments"])
    for action in model.actions:
        holds = [e for e in action.effects if getattr(e, "predicate", "").startswith("robot-holds-")]
        if not holds:
            continue
        expected = "Setting=0" if holds[0].negated else "Setting=1"
        assert settings.get(action.name, [])[-1:] == [expected], action.name
