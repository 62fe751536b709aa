"""Shared helpers of the OWL tests: one build per model, files on disk, raw owlready2 access.

The tests read kdsl's OWL output with owlready2 directly (not with kdsl's own reader), so
these helpers stay at the level of IRIs and triples.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

import owlready2
from owlready2.base import rdf_first, rdf_nil, rdf_rest

from kdsl import ir
from kdsl.build import BuildResult, compile_model
from tests.conftest import ROOT

CELL = ROOT / "tests" / "data" / "owl" / "cell"
OWL_NS = "http://www.w3.org/2002/07/owl#"
RDFS_NS = "http://www.w3.org/2000/01/rdf-schema#"
KDSL_NS = "https://w3id.org/kdsl#"


@lru_cache(maxsize=None)
def build(model_dir: Path) -> BuildResult:
    result = compile_model(model_dir, ["pddl", "owl"])
    assert result.ok, [d.message for d in result.diagnostics.errors]
    return result


def owl_files(model_dir: Path) -> dict[str, str]:
    return {p: t for p, t in build(model_dir).files.items() if p.startswith("owl/")}


def write_files(model_dir: Path, folder: Path) -> Path:
    """The model's OWL files written to ``folder`` (as ``kdsl build`` would write them)."""
    for path, text in owl_files(model_dir).items():
        target = folder / Path(path).name
        target.write_text(text, encoding="utf-8", newline="\n")
    return folder


def model(model_dir: Path) -> ir.Model:
    m = build(model_dir).model
    assert m is not None
    return m


def load(folder: Path, names: list[str]) -> owlready2.World:
    """Load files from disk with plain owlready2: ``onto_path`` is the folder, IRIs are file IRIs."""
    world = owlready2.World()
    owlready2.onto_path.insert(0, str(folder))
    try:
        for n in names:
            world.get_ontology((folder / n).resolve().as_uri()).load()
    finally:
        owlready2.onto_path.remove(str(folder))
    return world


def values(world: owlready2.World, subject, prop_iri: str) -> list:
    p = world[prop_iri]
    assert p is not None, f"no property {prop_iri}"
    return list(dict.fromkeys(p[subject]))


def negatives(world: owlready2.World) -> set[tuple[str, str, str]]:
    """(source, property, target) IRIs of every owl:NegativePropertyAssertion."""
    query = """SELECT ?s ?p ?o { ?x a owl:NegativePropertyAssertion ; owl:sourceIndividual ?s ;
               owl:assertionProperty ?p ; owl:targetIndividual ?o }"""
    return {(s.iri, p.iri, o.iri) for s, p, o in world.sparql(query, error_on_undefined_entities=False)}


def rdf_list(world: owlready2.World, node: int) -> list[str]:
    """The IRIs of an rdf:List of named resources, given the storid of its first cell."""
    out = []
    while node != rdf_nil:
        out.append(world._unabbreviate(world._get_obj_triple_sp_o(node, rdf_first)))
        node = world._get_obj_triple_sp_o(node, rdf_rest)
    return out


def objects(world: owlready2.World, subject_iri: str, prop_iri: str) -> list[int]:
    """Raw object storids of (subject, prop, ?) triples — for blank nodes and class-valued properties."""
    return list(world._get_obj_triples_sp_o(world._abbreviate(subject_iri), world._abbreviate(prop_iri)))


def local(iri: str) -> str:
    return re.split(r"[#/]", iri)[-1]


def order(world: owlready2.World, ind) -> int:
    vs = set(world[KDSL_NS + "order"][ind])
    assert len(vs) == 1, f"{ind} has kdsl:order {vs}"
    return int(vs.pop())
