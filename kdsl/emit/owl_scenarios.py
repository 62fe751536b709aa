"""Emitter stage, OWL target: a scenario's instance ontologies ``owl/<s>-init.owl`` and ``owl/<s>-goal.owl`` (paper §4.3.2).

Both import the SOAP ontology and share one namespace per scenario, so an object is the
same individual in both. Mapping:

- object ``o: C`` → individual ``o`` of class ``C``, with ``soap:hasObject_Type`` C (its PDDL type)
- the ``PDDL_Problem`` individual ``<s>.problem`` names the scenario, its domain and objects
- init: facts and function values as SOAP individuals (kdsl.emit.owl_conditions) of the
  ``PDDL_Init`` individual ``<s>.init``, and the world: each instance an individual of its
  class, each attribute value a property assertion (``hasPoint_X``), nested instances in turn
- goal: the literals and comparisons of the ``PDDL_Goal`` individual ``<s>.goal``
"""

from __future__ import annotations

from kdsl import ir
from kdsl.emit.owl_classes import annotation_declarations
from kdsl.emit.owl_conditions import STRING, Context, condition_set, individual, order
from kdsl.emit.owl_soap import all_different, domain_iri, soap_prefixes
from kdsl.emit.rdf_xml import Document, El, Prefix, Vocabulary
from kdsl.lower.owl_names import XSD, ClassIndex, Iris


def scenario_documents(model: ir.Model, s: ir.Scenario, iris: Iris, position: int = 1) -> tuple[Document, Document]:
    index = ClassIndex(model)
    ns = iris.scenario_ns(s.name)
    prefixes = (*soap_prefixes(iris), Prefix("scenario", ns))
    v = Vocabulary(prefixes)
    ctx = Context(v, iris.soap_ns, lambda name: ns + name, scenario=True)
    docs = []
    for part, title in (("init", "initial state and world"), ("goal", "goal")):
        doc = Document(iris.scenario(s.name, part), prefixes, f"Scenario {s.name}: its {title} (OWL 2, RDF/XML)")
        doc.header += [v.res("owl:imports", iris.soap), v.lit("rdfs:label", f"{s.name} {part}")]
        if s.doc:
            doc.header.append(v.lit("rdfs:comment", s.doc))
        doc.section("Annotation properties").blocks.extend(annotation_declarations(v, ["order"]))
        doc.section("Planning objects").blocks.extend(object_nodes(ctx, s, index, iris))
        doc.section("Problem").blocks.append(problem_node(ctx, model, s, iris, part, position))
        if part == "init":
            doc.section("Initial state").blocks.extend(condition_set(ctx, f"{ns}{s.name}.init", "PDDL_Init", "Init", s.init))
            world = doc.section("World")
            for inst in s.world:
                world.blocks.extend(instance_nodes(v, inst, index, iris, ns))
        else:
            doc.section("Goal").blocks.extend(condition_set(ctx, f"{ns}{s.name}.goal", "PDDL_Goal", "Goal", s.goal))
        doc.section("All individuals are different").blocks.extend(all_different(v, doc))
        docs.append(doc)
    return docs[0], docs[1]


def object_nodes(ctx: Context, s: ir.Scenario, index: ClassIndex, iris: Iris) -> list[El]:
    v, ns = ctx.v, iris.scenario_ns(s.name)
    nodes = []
    for position, o in enumerate(s.objects, start=1):
        children = []
        if o.type in index.classes:
            children.append(v.res("rdf:type", iris.model_ns + o.type))
        children += [v.res(ctx.soap + "hasObject_Type", iris.model_ns + o.type), order(ctx, position)]
        nodes.append(individual(ctx, ns + o.name, *children))
    return nodes


def problem_node(ctx: Context, model: ir.Model, s: ir.Scenario, iris: Iris, part: str, position: int) -> El:
    v, soap, ns = ctx.v, ctx.soap, iris.scenario_ns(s.name)
    children = [
        v.res("rdf:type", soap + "PDDL_Problem"),
        v.lit(soap + "hasProblem_Name", s.name, STRING),
        v.res(soap + "hasProblem_Domain", domain_iri(model, iris)),
    ]
    if s.doc:
        children.append(v.lit("rdfs:comment", s.doc))
    children += [v.res(soap + "hasProblem_Object", ns + o.name) for o in s.objects]
    kind = "Init" if part == "init" else "Goal"
    children += [v.res(f"{soap}hasProblem_{kind}", f"{ns}{s.name}.{part}"), order(ctx, position)]
    return individual(ctx, f"{ns}{s.name}.problem", *children)


def instance_nodes(v: Vocabulary, inst: ir.Instance, index: ClassIndex, iris: Iris, ns: str) -> list[El]:
    """The instance's individual with its attribute values, then its nested instances."""
    children: list[El] = []
    if inst.cls in index.classes:
        children.append(v.res("rdf:type", iris.model_ns + inst.cls))
    nested: list[El] = []
    for slot in inst.slots:
        prop = index.find_attribute(inst.cls, slot.attribute)
        if prop is None:  # the semantic rules report unknown attributes
            continue
        p = iris.model_ns + prop.name
        values = slot.value.items if isinstance(slot.value, ir.ListValue) else (slot.value,)
        for value in values:
            if prop.is_object:
                if isinstance(value, ir.Instance):
                    children.append(v.res(p, ns + value.name))
                    nested += instance_nodes(v, value, index, iris, ns)
                elif isinstance(value, ir.Ref):
                    children.append(v.res(p, ns + value.name))
            elif (literal := literal_value(v, p, value, index.base_datatype(prop.attribute.type))) is not None:
                children.append(literal)
    return [v.node("owl:NamedIndividual", ns + inst.name, *children), *nested]


def literal_value(v: Vocabulary, prop: str, value: ir.Value, datatype: str | None) -> El | None:
    if isinstance(value, ir.Bool):
        return v.lit(prop, value.value, XSD + "boolean")
    if isinstance(value, ir.Number):
        return v.lit(prop, value.value, datatype or XSD + "decimal")
    if isinstance(value, ir.String):
        return v.lit(prop, value.value, datatype or STRING)
    if isinstance(value, ir.Ref):  # an enumeration value
        return v.lit(prop, value.name, datatype or STRING)
    return None
