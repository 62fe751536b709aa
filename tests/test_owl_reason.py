"""HermiT on the generated ontologies: consistent, every class satisfiable, and real faults found.

HermiT runs its consistency check (``-k``) once over the union of all of a model's files,
loaded from disk, plus one witness individual per named class. OWL is monotonic, so the
union being consistent means each file with its imports is consistent, and the witnesses
being consistent means no class is unsatisfiable (a class that no individual can belong to
is the usual symptom of a wrong axiom, e.g. a state relation defined as RCC8 and not RCC8).
The negative tests show the check can fail: a value outside its datatype, a fact about an
object of the wrong class, two values of a functional property.
"""

from __future__ import annotations

import owlready2
import pytest

from kdsl.lower.owl_names import iris
from kdsl.lower.owl_read import hermit_consistent, load_texts
from tests.conftest import KITTING
from tests.owl_support import CELL, load, model, owl_files, write_files

pytestmark = pytest.mark.java


def add_witnesses(world: owlready2.World, ontologies: list) -> int:
    """One individual of every named class of ``ontologies``; returns how many."""
    witness = world.get_ontology("http://kdsl.test/witness.owl")
    count = 0
    with witness:
        for onto in ontologies:
            for i, cls in enumerate(sorted(onto.classes(), key=lambda c: c.iri)):
                cls(f"witness_{onto.name}_{i}", namespace=witness)
                count += 1
    return count


@pytest.mark.parametrize("model_dir", [KITTING, CELL], ids=["kitting", "cell"])
def test_all_ontologies_are_consistent_and_every_class_is_satisfiable(model_dir, java, tmp_path):
    folder = write_files(model_dir, tmp_path)
    names = sorted(p.name for p in folder.glob("*.owl"))
    world = load(folder, names)
    n = iris(model(model_dir))
    classes = [world.get_ontology(n.model), world.get_ontology(n.soap)]
    assert add_witnesses(world, classes) > (150 if model_dir == KITTING else 60)
    consistent, output = hermit_consistent(world, java)
    assert consistent, output


def _cell_world(replace: dict[str, tuple[str, str]]) -> owlready2.World:
    files = dict(owl_files(CELL))
    for path, (old, new) in replace.items():
        assert old in files[path], old
        files[path] = files[path].replace(old, new, 1)
    return load_texts(files).world


PAYLOAD = '<cell:hasRobot_Payload rdf:datatype="&xsd;decimal">2.5</cell:hasRobot_Payload>'


@pytest.mark.parametrize(
    "fault, replace",
    [
        ("a PositiveDecimal of 0", {"owl/one-init.owl": (PAYLOAD, PAYLOAD.replace("2.5", "0"))}),
        ("a second value of a functional property", {"owl/one-init.owl": (PAYLOAD, PAYLOAD + PAYLOAD.replace("2.5", "3"))}),
        (
            "a fact whose reference object is a Tray where in-tray wants a Part",
            {"owl/one-init.owl": ('<soap:hasPredicate_ReferenceObject rdf:resource="&scenario;part_1"/>',
                                  '<soap:hasPredicate_ReferenceObject rdf:resource="&scenario;tray_b"/>')},
        ),  # fmt: skip
        ("an enumeration value outside the enumeration", {"owl/one-init.owl": (">red<", ">purple<")}),
    ],
)
def test_hermit_finds_the_fault(fault, replace, java):
    consistent, output = hermit_consistent(_cell_world(replace), java)
    assert not consistent, f"HermiT did not notice {fault}: {output}"


def test_the_unmodified_cell_is_consistent_without_witnesses(java):
    consistent, output = hermit_consistent(_cell_world({}), java)
    assert consistent, output
