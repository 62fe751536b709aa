"""Consistency stage, OWL expectations: the model through the OWL namer (``kdsl.lower.owl_names``).

In the class model ontology: each class ``C`` an OWL class ``N#C``, each attribute its property
``N#hasC_A`` (an object property for a class-typed one, with the inverse ``hadByA_C`` when it
is contained), each simple type a datatype. In ``soap.owl``: each action a ``PDDL_Action``,
each predicate and function a declaration of the ``PDDL_Domain`` (by name), each predicate
its class ``Part-Location-Robot`` and each relation its class. Each scenario: the ontologies
``<s>-init.owl`` and ``<s>-goal.owl`` importing soap.owl, its ``PDDL_Problem`` with its
objects, and each world instance an individual of its class. IRIs are case-sensitive; the
model namespace and the SOAP namespace must each be one to one, vocabulary terms included.
"""

from __future__ import annotations

from kdsl import ir
from kdsl.consistency.expect import Element, Expectations
from kdsl.consistency.read_owl import (
    CLASS,
    DATATYPE,
    INDIVIDUAL,
    ONTOLOGY,
    PROPERTY,
    SOAP_ACTION,
    SOAP_FUNCTION,
    SOAP_PREDICATE,
    SOAP_PROBLEM,
)
from kdsl.consistency.worlds import instances
from kdsl.lower.owl_names import BUILTIN_RELATIONS, SOAP_FILE, ClassIndex, datatype_name, iris, predicate_class

MODEL_NS, SOAP_NS = "model namespace", "SOAP namespace"


def expect_owl(model: ir.Model) -> Expectations:
    names = iris(model)
    index = ClassIndex(model)
    ex = Expectations("owl")
    model_file, soap_file = f"owl/{names.stem}.owl", f"owl/{SOAP_FILE}.owl"
    top = Element("model", model.ontology.name if model.ontology else "model", model.ontology.span if model.ontology else None)
    ex.default_element = top
    ex.file_elements[model_file] = ex.file_elements[soap_file] = top
    ns, soap = names.model_ns, names.soap_ns
    ex.expect(top, ONTOLOGY, names.model, f"an ontology ({model_file})", file=model_file, detail={"file": model_file, "imports": []}, detail_what="file and imports")
    ex.expect(top, ONTOLOGY, names.soap, f"an ontology ({soap_file})", file=soap_file, detail={"file": soap_file, "imports": [names.model]}, detail_what="file and imports")

    for t in index.types.values():
        ex.expect(Element("type", t.name, t.span), DATATYPE, ns + datatype_name(t.name), f"a datatype of {model_file}", file=model_file, namespace=MODEL_NS)
    for c in index.classes.values():
        ex.expect(Element("class", c.name, c.span), CLASS, ns + c.name, f"an OWL class of {model_file}", file=model_file, namespace=MODEL_NS)
        for prop in index.properties(c):
            element = Element("attribute", f"{c.name}.{prop.attribute.name}", prop.attribute.span)
            kind = "object" if prop.is_object else "data"
            ex.expect(element, PROPERTY, ns + prop.name, f"a property of {model_file}", file=model_file, detail=kind, detail_what="property kind", namespace=MODEL_NS)
            if prop.inverse:
                ex.expect(element, PROPERTY, ns + prop.inverse, f"a property of {model_file} (the inverse)", file=model_file, detail="object", detail_what="property kind", namespace=MODEL_NS)

    from kdsl.emit.owl_soap_vocab import VOCABULARY_NAMES

    for term in sorted(VOCABULARY_NAMES):
        ex.reserve(SOAP_NS, soap + term, f"the SOAP vocabulary term '{term}'")
    for lang, owl_name in BUILTIN_RELATIONS.items():
        ex.reserve(SOAP_NS, soap + owl_name, f"the built-in relation class '{owl_name}' ({lang})")
    for r in model.relations:
        ex.expect(Element("relation", r.name, r.span), CLASS, soap + BUILTIN_RELATIONS.get(r.name, r.name), f"a class of {soap_file}", file=soap_file, namespace=SOAP_NS)
    for p in model.predicates:
        element = Element("predicate", p.name, p.span)
        ex.expect(element, SOAP_PREDICATE, p.name, f"a predicate of the PDDL_Domain in {soap_file}", file=soap_file, detail=soap + p.name, detail_what="IRI")
        ex.expect(element, CLASS, soap + predicate_class(p.name), f"a class of {soap_file}", file=soap_file, namespace=SOAP_NS)
        ex.expect(element, INDIVIDUAL, soap + p.name, f"an individual of {soap_file}", file=soap_file, namespace=SOAP_NS)
    for f in model.functions:
        element = Element("function", f.name, f.span)
        ex.expect(element, SOAP_FUNCTION, f.name, f"a function of the PDDL_Domain in {soap_file}", file=soap_file, detail=soap + f.name, detail_what="IRI")
        ex.expect(element, INDIVIDUAL, soap + f.name, f"an individual of {soap_file}", file=soap_file, namespace=SOAP_NS)
    for a in model.actions:
        element = Element("action", a.name, a.span)
        ex.expect(element, SOAP_ACTION, a.name, f"a PDDL_Action of {soap_file}", file=soap_file, detail=soap + a.name, detail_what="IRI")
        ex.expect(element, INDIVIDUAL, soap + a.name, f"an individual of {soap_file}", file=soap_file, namespace=SOAP_NS)

    for s in model.scenarios:
        scenario = Element("scenario", s.name, s.span)
        scenario_ns = names.scenario_ns(s.name)
        init, goal = f"owl/{s.name}-init.owl", f"owl/{s.name}-goal.owl"
        ex.file_elements[init] = ex.file_elements[goal] = scenario
        for part, path in (("init", init), ("goal", goal)):
            ex.expect(
                scenario, ONTOLOGY, names.scenario(s.name, part), f"an ontology ({path})", file=path,
                detail={"file": path, "imports": [names.soap]}, detail_what="file and imports",
            )  # fmt: skip
        ex.expect(
            scenario, SOAP_PROBLEM, s.name, f"a PDDL_Problem of {init}", file=init,
            detail=sorted(scenario_ns + o.name for o in s.objects), detail_what="objects",
            project=lambda found: found["objects"],
        )  # fmt: skip
        for o in s.objects:
            if o.type in index.classes:
                ex.expect(
                    Element("object", f"{s.name}/{o.name}", o.span), INDIVIDUAL, scenario_ns + o.name,
                    f"an individual of {init}", file=init, detail=ns + o.type, detail_what="classes", contains=True,
                    namespace=f"objects of scenario {s.name}",
                )  # fmt: skip
        for inst in instances(s):
            if inst.cls in index.classes:
                ex.expect(
                    Element("instance", f"{s.name}/{inst.name}", inst.span), INDIVIDUAL, scenario_ns + inst.name,
                    f"an individual of {init}", file=init, detail=ns + inst.cls, detail_what="classes", contains=True,
                    namespace=f"world of scenario {s.name}",
                )  # fmt: skip

    ex.claim(CLASS, "OWL class", accepts=lambda iri: iri.startswith(ns))
    ex.claim(SOAP_ACTION, "PDDL_Action")
    ex.claim(SOAP_PREDICATE, "SOAP predicate")
    ex.claim(SOAP_FUNCTION, "SOAP function")
    ex.claim(SOAP_PROBLEM, "PDDL_Problem")
    ex.claim(ONTOLOGY, "ontology")
    return ex
