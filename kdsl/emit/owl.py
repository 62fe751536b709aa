"""Emitter stage, OWL target: the class model, the SOAP ontology and two instance ontologies per scenario.

Files (RDF/XML, OWL 2 DL; docs/owl.md says why RDF/XML and gives every mapping rule):

- ``owl/<model>.owl`` — the class model (kdsl.emit.owl_classes), named after the ontology
- ``owl/soap.owl`` — planning, failure and spatial knowledge, importing it (kdsl.emit.owl_soap)
- ``owl/<scenario>-init.owl``, ``owl/<scenario>-goal.owl`` — a scenario's objects, initial
  state and world, and its goal, importing soap.owl (kdsl.emit.owl_scenarios)

kdsl.lower.owl2pddl reads these files back (with owlready2) and rebuilds the PDDL domain and
problems from them alone; ``check_owl_pddl`` compares that with the PDDL target's output.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.diagnostics import Diagnostics
from kdsl.emit.base import Emitter, register
from kdsl.emit.owl_classes import class_document
from kdsl.emit.owl_scenarios import scenario_documents
from kdsl.emit.owl_soap import soap_document
from kdsl.emit.rdf_xml import Document
from kdsl.lower.owl_names import SOAP_FILE, iris


@register
class OwlEmitter(Emitter):
    """OWL 2 in RDF/XML: ``<model>.owl`` ← ``soap.owl`` ← ``<scenario>-init.owl`` / ``-goal.owl`` (imports)."""

    name = "owl"
    description = "OWL 2 ontologies (RDF/XML): class model, SOAP, init and goal instances per scenario"
    xml = True

    def emit(self, model: ir.Model) -> dict[str, str]:
        names = iris(model)
        files = {
            f"owl/{names.stem}.owl": self._write(class_document(model, names)),
            f"owl/{SOAP_FILE}.owl": self._write(soap_document(model, names)),
        }
        for position, s in enumerate(model.scenarios, start=1):
            init, goal = scenario_documents(model, s, names, position)
            files[f"owl/{s.name}-init.owl"] = self._write(init)
            files[f"owl/{s.name}-goal.owl"] = self._write(goal)
        return files

    def check(self, model: ir.Model, diags: Diagnostics) -> None:
        from kdsl.emit.owl_check import check_owl

        check_owl(model, diags)

    def _write(self, doc: Document) -> str:
        return self.render("ontology.owl.j2", doc=doc.view())
