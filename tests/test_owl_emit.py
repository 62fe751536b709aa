"""OWL target: the files, loading from disk without network, NIST fidelity of the class model, determinism."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import urllib.request
from pathlib import Path

import owlready2
import pytest

from kdsl.emit.base import targets
from kdsl.lower.owl_names import iris
from tests.conftest import KITS, KITTING, NIST_2013, ROOT, golden
from tests.owl_support import CELL, OWL_NS, RDFS_NS, build, load, local, model, objects, owl_files, rdf_list, values, write_files

NIST_CLASSES = NIST_2013 / "Ontology" / "Kitting" / "kittingClasses.owl"
KITTING_NS = "http://www.nist.gov/el/ontologies/kittingClasses.owl#"
EXPECTED_FILES = {"owl/kitting.owl", "owl/soap.owl"} | {f"owl/{k}-{p}.owl" for k in KITS for p in ("init", "goal")}

# Where kdsl's class model deliberately differs from NIST's kittingClasses.owl (the names do
# not differ at all; test_class_model_matches_nist checks every other axiom kind below).
DELIBERATE_DIFFERENCES = {
    "required attributes": "NIST writes EquivalentClasses(C, some P.T and only P.T) per attribute, which "
    "makes anything with a P value a C and says nothing about how many values; kdsl writes "
    "SubClassOf(C, =n P T), or >=min / <=max restrictions, qualified by the range.",
    "only": "NIST's ObjectAllValuesFrom(P T) beside each attribute repeats the global range of P; kdsl leaves it out.",
    "keys": "NIST's HasKey(KitTray, Part, PartsTray, LargeContainer: Sku and SerialNumber) come from xs:key "
    "constraints the model does not state (they are comments in objects.kdsl); kdsl writes none.",
    "top classes": "kdsl adds AllDisjointClasses(DataThing, SolidObject): nothing is both data and a solid object.",
    "serialisation": "RDF/XML, not OWL functional syntax: owlready2 reads it natively, as it does NIST's Intention/ontology/soap.owl.",
    "annotations": "kdsl adds kdsl:order (declaration order, for the OWL to PDDL reader) and kdsl:unit.",
}


# ------------------------------------------------------------------ files and loading


def test_the_kitting_model_gives_the_class_model_soap_and_two_files_per_scenario():
    assert set(owl_files(KITTING)) == EXPECTED_FILES
    assert "owl/cell.owl" in owl_files(CELL)  # the file is named after the ontology, lower case


def test_every_file_loads_from_disk_with_imports_resolved_locally(tmp_path, monkeypatch):
    def no_network(*args, **kwargs):
        raise AssertionError(f"owlready2 tried the network: {args[:1]}")

    monkeypatch.setattr(urllib.request, "urlopen", no_network)
    folder = write_files(KITTING, tmp_path)
    names = iris(model(KITTING))
    for path in sorted(EXPECTED_FILES):
        world = load(folder, [Path(path).name])
        onto = world.get_ontology(names.model)
        assert onto.loaded and list(onto.classes()), f"{path}: the class model was not imported"
        if path != "owl/kitting.owl":
            assert world.get_ontology(names.soap).loaded, f"{path}: soap.owl was not imported"
    world = load(folder, ["a2b2c1-init.owl"])
    init = world.get_ontology(names.scenario("a2b2c1", "init"))
    assert [o.base_iri for o in init.imported_ontologies] == [names.soap + "#"]
    assert [o.base_iri for o in world.get_ontology(names.soap).imported_ontologies] == [names.model + "#"]


def test_ontology_iris_sit_beside_the_model_namespace():
    names = iris(model(KITTING))
    assert names.model_ns == KITTING_NS  # the terms are NIST's IRIs
    assert names.model == "http://www.nist.gov/el/ontologies/kitting.owl"
    assert names.soap == "http://www.nist.gov/el/ontologies/soap.owl"  # NIST's Ontology/Kitting/soap.owl
    texts = owl_files(KITTING)
    assert '<owl:Ontology rdf:about="http://www.nist.gov/el/ontologies/a2b2c1-goal.owl">' in texts["owl/a2b2c1-goal.owl"]


# ------------------------------------------------------------------ the class model against NIST


def _nist() -> str:
    return NIST_CLASSES.read_text(encoding="utf-8")


def _nist_declared(kind: str) -> set[str]:
    return set(re.findall(rf"Declaration\({kind}\(:([A-Za-z_]+)\)\)", _nist()))


@pytest.fixture(scope="module")
def kitting_world() -> owlready2.World:
    from kdsl.lower.owl_read import load_texts

    return load_texts(owl_files(KITTING)).world


def _onto(world):
    return world.get_ontology(iris(model(KITTING)).model)


def _range(world, prop) -> str:
    rng = objects(world, prop.iri, RDFS_NS + "range")
    assert len(rng) == 1
    return local(world._unabbreviate(rng[0]))


def test_class_model_matches_nist(reference, kitting_world):
    """The 43 classes, 88 object and 43 data properties and 4 datatypes of kittingClasses.owl, with their axioms."""
    w, onto = kitting_world, _onto(kitting_world)
    classes = {c.name for c in onto.classes()}
    obj = list(onto.object_properties())
    data = list(onto.data_properties())
    assert len(classes) == 43
    assert classes == _nist_declared("Class")
    assert {p.name for p in obj} == _nist_declared("ObjectProperty")
    assert {p.name for p in data} == _nist_declared("DataProperty")
    datatypes = {local(d.iri) for (d,) in w.sparql("SELECT ?d { ?d a rdfs:Datatype }") if hasattr(d, "iri")}
    assert datatypes == set(re.findall(r"DatatypeDefinition\(:([A-Za-z_]+)", _nist()))

    text = _nist()
    props = obj + data
    functional = set(re.findall(r"(?<!Inverse)Functional(?:Object|Data)Property\(:([A-Za-z_]+)\)", text))
    assert {p.name for p in props if owlready2.FunctionalProperty in p.is_a} == functional
    inverse_functional = set(re.findall(r"InverseFunctionalObjectProperty\(:([A-Za-z_]+)\)", text))
    assert {p.name for p in props if owlready2.InverseFunctionalProperty in p.is_a} == inverse_functional
    assert {p.name: p.domain[0].name for p in props} == dict(
        re.findall(r"(?:Object|Data)PropertyDomain\(:([A-Za-z_]+) :([A-Za-z_]+)\)", text)
    )
    assert {p.name: _range(w, p) for p in props} == dict(
        re.findall(r"(?:Object|Data)PropertyRange\(:([A-Za-z_]+) (?::|xsd:)([A-Za-z_]+)\)", text)
    )
    inverses = {(p.name, p.inverse_property.name) for p in obj if p.inverse_property and p.name.startswith("has")}
    assert inverses == set(re.findall(r"InverseObjectProperties\(:([A-Za-z_]+)\s+:([A-Za-z_]+)\)", text))
    subclass = {(c.name, p.name) for c in onto.classes() for p in c.is_a if isinstance(p, owlready2.ThingClass) and p is not owlready2.Thing}
    assert subclass == set(re.findall(r"SubClassOf\(:([A-Za-z_]+) :([A-Za-z_]+)\)", text))
    unions = {
        c.name: {local(i) for n in objects(w, c.iri, OWL_NS + "disjointUnionOf") for i in rdf_list(w, n)}
        for c in onto.classes()
        if objects(w, c.iri, OWL_NS + "disjointUnionOf")
    }
    nist_unions = {m[1]: set(re.findall(r":([A-Za-z_]+)", m[2])) for m in re.finditer(r"DisjointUnion\(:([A-Za-z_]+)([^)]*)\)", text)}
    assert unions == nist_unions


def test_deliberate_differences_from_nist_are_as_listed(kitting_world):
    w, text = kitting_world, _nist()
    assert "required attributes" in DELIBERATE_DIFFERENCES
    # NIST: EquivalentClasses per required attribute; kdsl: a qualified cardinality restriction instead
    assert "EquivalentClasses(:Point ObjectIntersectionOf(\n  DataSomeValuesFrom(:hasPoint_X" in text
    point = w[KITTING_NS + "Point"]
    assert point.equivalent_to == []
    restrictions = [r for r in point.is_a if isinstance(r, owlready2.Restriction)]
    assert {(r.property.name, r.type, r.cardinality) for r in restrictions} == {
        (f"hasPoint_{a}", owlready2.EXACTLY, 1) for a in "XYZ"
    }
    assert "HasKey(:KitTray" in text and "HasKey" not in owl_files(KITTING)["owl/kitting.owl"]
    top = w[KITTING_NS + "SolidObject"]
    assert any(w[KITTING_NS + "DataThing"] in d.entities for d in top.disjoints())


def test_cardinalities_become_qualified_restrictions(kitting_world):
    w = kitting_world

    def restrictions(cls: str) -> dict[str, tuple]:
        return {
            r.property.name: (r.type, r.cardinality, r.value.name)
            for r in w[KITTING_NS + cls].is_a
            if isinstance(r, owlready2.Restriction) and r.value is not None and hasattr(r.value, "name")
        }

    ws = restrictions("KittingWorkstation")
    assert ws["hasKittingWorkstation_KitDesign"] == (owlready2.MIN, 1, "KitDesign")  # [1..*]
    assert ws["hasKittingWorkstation_Robot"] == (owlready2.EXACTLY, 1, "Robot")  # required, single
    assert "hasKittingWorkstation_OtherObstacle" not in ws  # [0..*]: domain and range say it all
    assert "hasSlot_Part" not in restrictions("Slot")  # [0..1]: functional only
    assert w[KITTING_NS + "hasSlot_Part"].inverse_property is None  # a ref has no inverse
    cell = iris(model(CELL)).model_ns
    from kdsl.lower.owl_read import load_texts

    cw = load_texts(owl_files(CELL)).world
    tray = {r.property.name: (r.type, r.cardinality) for r in cw[cell + "Tray"].is_a if isinstance(r, owlready2.Restriction)}
    assert tray["hasTray_Holds"] == (owlready2.MAX, 4)


def test_datatypes_and_documentation(kitting_world):
    text = owl_files(KITTING)["owl/kitting.owl"]
    assert re.search(r'<owl:onDatatype rdf:resource="&xsd;decimal"/>\s*<owl:withRestrictions rdf:parseType="Collection">\s*'
                     r'<rdf:Description>\s*<xsd:minExclusive rdf:datatype="&xsd;decimal">0</xsd:minExclusive>', text)  # fmt: skip
    w = kitting_world
    kit = w[KITTING_NS + "Kit"]
    m = model(KITTING)
    doc = next(c.doc for c in m.classes if c.name == "Kit")
    assert owlready2.comment[kit] == [doc]
    assert w[KITTING_NS + "hasKit_Design"].comment == ["The design of the kit."]


# ------------------------------------------------------------------ instance ontologies


def test_world_instances_carry_their_attribute_values(tmp_path):
    folder = write_files(KITTING, tmp_path)
    w = load(folder, ["a2b2c1-init.owl"])
    ns = iris(model(KITTING)).scenario_ns("a2b2c1")
    gripper = w[ns + "part_gripper"]
    assert {c.name for c in gripper.is_a} == {"EndEffector", "VacuumEffectorSingleCup"}  # object type, world class
    point = w[ns + "part_gripper_holder_point"]
    assert (point.hasPoint_X, point.hasPoint_Z) == (0.25, 0.49991)
    ws = w[ns + "kitting_workstation_1"]
    assert values(w, ws, KITTING_NS + "hasKittingWorkstation_AngleUnit") == ["degree"]
    holders = values(w, w[ns + "changing_station_1"], KITTING_NS + "hasEndEffectorChangingStation_EndEffectorHolder")
    assert {h.name for h in holders} == {"part_gripper_holder", "tray_gripper_holder"}
    pose = w[ns + "changing_station_pose"]
    assert values(w, pose, KITTING_NS + "hasPhysicalLocation_RefObject") == [ws]  # a reference, by name

    (tmp_path / "cell").mkdir()
    cell_folder = write_files(CELL, tmp_path / "cell")
    cw = load(cell_folder, ["one-init.owl"])
    cns = iris(model(CELL))
    robot = cw[cns.scenario_ns("one") + "robot_1"]
    assert sorted(values(cw, robot, cns.model_ns + "hasThing_Tag")) == ["big", "blue & <shiny>"]  # a list, escaped
    gripper = values(cw, robot, cns.model_ns + "hasRobot_Gripper")[0]
    assert values(cw, gripper, cns.model_ns + "hasGripper_Open") == [True]
    nested = values(cw, gripper, cns.model_ns + "hasThing_Location")[0]
    assert nested.name == "gripper_1_Location"  # an unnamed nested instance gets <parent>_<Attribute>


# ------------------------------------------------------------------ determinism and golden files


def _build_owl(out: Path, seed: str) -> dict[str, bytes]:
    env = {**os.environ, "PYTHONHASHSEED": seed}
    cmd = [sys.executable, "-m", "kdsl", "build", str(KITTING), "--out", str(out), "--target", "owl"]
    subprocess.run(cmd, check=True, env=env, cwd=ROOT, capture_output=True)
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in sorted((out / "owl").rglob("*.owl"))}


def test_output_is_byte_deterministic(tmp_path):
    first = _build_owl(tmp_path / "a", "0")
    second = _build_owl(tmp_path / "b", "4242")
    assert first == second
    assert set(first) == {p for p in EXPECTED_FILES}
    emitter = targets()["owl"]
    assert emitter.emit(model(CELL)) == emitter.emit(model(CELL))
    for text in owl_files(KITTING).values():
        assert text.endswith("\n") and "\r" not in text and not text.endswith("\n\n")


@pytest.mark.parametrize("name", ["cell.owl", "soap.owl", "one-init.owl", "one-goal.owl", "two-init.owl", "two-goal.owl"])
def test_golden_output_of_the_test_cell(name, update_golden):
    golden(ROOT / "tests" / "data" / "owl" / "golden" / name, owl_files(CELL)[f"owl/{name}"], update_golden)


def test_emit_time_is_recorded_for_the_benchmark():
    assert "emit owl" in build(KITTING).timings


def test_an_enumeration_of_a_thousand_values_is_written_and_reads_back(tmp_path):
    """An rdf:List nests two elements a value: the writer must not recurse per level."""
    from owlready2 import rdf_first, rdf_nil, rdf_rest

    from kdsl.build import compile_model

    values_ = [f"v{i}" for i in range(1000)]
    (tmp_path / "model.kdsl").write_text(
        "enum Code { " + ", ".join(values_) + " }\nclass Thing\n    Code: Code [0..1]\n", encoding="utf-8"
    )
    result = compile_model(tmp_path, ["owl"])
    assert result.ok, [d.message for d in result.diagnostics.errors]
    out = tmp_path / "owl"
    out.mkdir()
    for path, text in result.files.items():
        (out / Path(path).name).write_text(text, encoding="utf-8", newline="\n")
    world = load(out, ["model.owl"])
    (node,) = [o for _, _, o in world._get_obj_triples_spo_spo(None, world._abbreviate(OWL_NS + "oneOf"), None)]
    found = []
    while node != rdf_nil:
        found.append(world._get_data_triple_sp_od(node, rdf_first)[0])
        node = world._get_obj_triple_sp_o(node, rdf_rest)
    assert found == values_
