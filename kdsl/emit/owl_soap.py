"""Emitter stage, OWL target: the SOAP ontology (``owl/soap.owl``, paper §4.2), importing the class model.

Mapping (docs/owl.md has the rules, the names and the deviations from NIST's soap.owl):

- the fixed vocabulary (``PDDL_Action``, ``Predicate``, ``FailureMode``, ...; kdsl.emit.owl_soap_vocab)
- the 24 per-axis RCC8 relations ``X-DC`` ... ``Z-NTPPi`` and the cardinal directions
  ``Greater-X`` ... ``Smaller-Z``, pairwise disjoint per axis
- relation ``R(a, b) = formula`` → class ``R`` ⊑ ``IntermediateStateRelation``, ≡ the formula
  (``and`` → intersection, ``or`` → union, ``not`` → complement within ``StateRelation``;
  ``x-TPP(b, a)`` is written as its converse ``X-TPPi``)
- predicate ``p(a: A, b: B)`` → class ``P`` ⊑ ``Predicate`` whose reference argument is an
  ``A`` and target argument a ``B``, ⊑ ∃``hasPredicate_StateRelation``.R for each relation its
  spatial definition uses; and the declaration individual ``p`` with its parameters
- function ``f(a: A)`` → the declaration individual ``f`` (a ``PDDL_Function``)
- action → a ``PDDL_Action`` with a ``PDDL_ParameterList`` (``hasParameter_Next`` chain), a
  ``PDDL_Precondition``, a ``PDDL_Effect`` and its ``FailureMode`` individuals
- a ``PDDL_Domain`` individual linking the predicates, functions and actions
- all individuals pairwise different (their names are unique, like xs:ID names)
"""

from __future__ import annotations

from kdsl import ir
from kdsl.emit.owl_classes import annotation_declarations, model_prefix
from kdsl.emit.owl_conditions import STRING, Context, condition_set, individual, negative, order
from kdsl.emit.owl_soap_vocab import vocabulary_nodes
from kdsl.emit.rdf_xml import STANDARD, Document, El, Prefix, Vocabulary
from kdsl.lower.owl_names import (
    AXES,
    BUILTIN_RELATIONS,
    KDSL,
    RCC8,
    XSD,
    ClassIndex,
    Iris,
    converse,
    predicate_class,
)


def soap_prefixes(iris: Iris) -> tuple[Prefix, ...]:
    return (*STANDARD, model_prefix(iris), Prefix("soap", iris.soap_ns))


def soap_document(model: ir.Model, iris: Iris) -> Document:
    index = ClassIndex(model)
    prefixes = soap_prefixes(iris)
    v = Vocabulary(prefixes)
    s = iris.soap_ns
    name = model.ontology.name if model.ontology else "the model"
    doc = Document(iris.soap, prefixes, f"The SOAP ontology of {name}: planning, failure and spatial knowledge (OWL 2, RDF/XML)")
    doc.header += [v.res("owl:imports", iris.model), v.lit("rdfs:label", f"SOAP of {name}")]
    doc.section("Annotation properties").blocks.extend(annotation_declarations(v, ["order", "definition"]))
    classes, props, disjoint = vocabulary_nodes(v, s)
    doc.section("SOAP classes").blocks.extend(classes)
    doc.section("SOAP properties").blocks.extend(props)
    doc.section("Disjoint SOAP classes").blocks.extend(disjoint)
    doc.section("RCC8 relations along each axis, and cardinal directions").blocks.extend(builtin_nodes(v, s))
    relations = {r.name: r for r in reversed(model.relations)}
    doc.section("Intermediate state relations").blocks.extend(relation_node(v, s, r, relations) for r in model.relations)
    predicates = doc.section("Predicates: a class and a declaration individual each")
    for position, p in enumerate(model.predicates, start=1):
        predicates.blocks += predicate_nodes(v, s, p, position, index, iris, relations)
    if len(model.predicates) >= 2:
        classes_of = list(dict.fromkeys(predicate_class(p.name) for p in model.predicates))
        predicates.blocks.append(El("owl:AllDisjointClasses", (), (v.collection("owl:members", [s + c for c in classes_of]),)))
    functions = doc.section("Functions")
    for position, f in enumerate(model.functions, start=1):
        functions.blocks += function_nodes(v, s, f, position, index, iris)
    doc.section("Domain").blocks.append(domain_node(v, s, model, iris))
    actions = doc.section("Actions")
    for position, a in enumerate(model.actions, start=1):
        actions.blocks += action_nodes(v, s, a, position, index, iris)
    doc.section("All individuals are different").blocks.extend(all_different(v, doc))
    return doc


def domain_iri(model: ir.Model, iris: Iris) -> str:
    return f"{iris.soap_ns}{iris.stem}.domain"


# ------------------------------------------------------------------ spatial relations


def builtin_nodes(v: Vocabulary, s: str) -> list[El]:
    nodes = []
    for lang, owl_name in BUILTIN_RELATIONS.items():
        parent = "RCC8Relation" if lang.split("-")[0] in AXES else "CardinalDirection"
        nodes.append(v.node("owl:Class", s + owl_name, v.res("rdfs:subClassOf", s + parent), v.lit("rdfs:label", lang)))
    for axis in AXES:
        members = [s + f"{axis.upper()}-{r}" for r in RCC8]
        nodes.append(El("owl:AllDisjointClasses", (), (v.collection("owl:members", members),)))
    return nodes


def relation_class(name: str, s: str) -> str:
    return s + BUILTIN_RELATIONS.get(name, name)


def class_expression(v: Vocabulary, s: str, f: ir.Formula, params: tuple[str, ...]) -> El:
    """The formula as an OWL class expression over relation classes; a named class is an rdf:Description."""
    if isinstance(f, ir.Atom):
        name = f.name
        args = tuple(p.base for p in f.args)
        if len(params) == 2 and args == (params[1], params[0]) and name in BUILTIN_RELATIONS:
            name = converse(name)
        return El("rdf:Description", (("rdf:about", v.ref(relation_class(name, s))),))
    if isinstance(f, ir.Not):
        inner = class_expression(v, s, f.arg, params)
        complement = El("owl:Class", (), (class_value(v, "owl:complementOf", inner),))
        return El("owl:Class", (), (v.node_collection("owl:intersectionOf", [named(v, s + "StateRelation"), complement]),))
    parts = [class_expression(v, s, a, params) for a in f.args]
    if len(parts) == 1:
        return parts[0]
    tag = "owl:intersectionOf" if isinstance(f, ir.And) else "owl:unionOf"
    return El("owl:Class", (), (v.node_collection(tag, parts),))


def named(v: Vocabulary, iri: str) -> El:
    return El("rdf:Description", (("rdf:about", v.ref(iri)),))


def class_value(v: Vocabulary, prop: str, expr: El) -> El:
    """``prop`` with the class expression as value: rdf:resource for a named class."""
    if expr.tag == "rdf:Description":
        return El(prop, (("rdf:resource", expr.attrs[0][1]),))
    return El(prop, (), (expr,))


def relation_node(v: Vocabulary, s: str, r: ir.Relation, relations: dict[str, ir.Relation]) -> El:
    children = [
        v.res("rdfs:subClassOf", s + "IntermediateStateRelation"),
        class_value(v, "owl:equivalentClass", class_expression(v, s, r.formula, r.params)),
        v.lit(KDSL + "definition", f"{r.name}({', '.join(r.params)}) = {formula_text(r.formula)}"),
    ]
    if r.doc:
        children.append(v.lit("rdfs:comment", r.doc))
    return v.node("owl:Class", relation_class(r.name, s), *children)


def formula_text(f: ir.Formula, parent: str = "") -> str:
    """The formula in the language's syntax (for ``kdsl:definition``)."""
    if isinstance(f, ir.Atom):
        return f"{f.name}({', '.join('.'.join((p.base, *p.steps)) for p in f.args)})"
    if isinstance(f, ir.Not):
        return f"not {formula_text(f.arg, 'not')}"
    word = "and" if isinstance(f, ir.And) else "or"
    if len(f.args) == 1:
        return formula_text(f.args[0], parent)
    text = f" {word} ".join(formula_text(a, word) for a in f.args)
    return f"({text})" if parent in ("and", "not") or (parent == "or" and word == "and") else text


def relations_used(f: ir.Formula, relations: dict[str, ir.Relation]) -> list[str]:
    """Relations and built-in relations named in ``f``, in order of first use."""
    found: list[str] = []

    def walk(g: ir.Formula) -> None:
        if isinstance(g, ir.Atom):
            if (g.name in relations or g.name in BUILTIN_RELATIONS) and g.name not in found:
                found.append(g.name)
        elif isinstance(g, ir.Not):
            walk(g.arg)
        else:
            for a in g.args:
                walk(a)

    walk(f)
    return found


# ------------------------------------------------------------------ predicates and functions


def parameter_node(v: Vocabulary, s: str, iri: str, p: ir.Param, index: ClassIndex, iris: Iris, *more: El) -> El:
    children = [v.res("rdf:type", s + "PDDL_Parameter")]
    if p.type in index.classes:
        children.append(v.res("rdf:type", iris.model_ns + p.type))
    children.append(v.lit(s + "hasParameter_Name", p.name, STRING))
    return v.node("owl:NamedIndividual", iri, *children, *more)


def param_iri(s: str, owner: str, param: str) -> str:
    return f"{s}{owner}.p.{param}"


def all_values(v: Vocabulary, prop: str, cls: str) -> El:
    return v.sub("rdfs:subClassOf", El("owl:Restriction", (), (v.res("owl:onProperty", prop), v.res("owl:allValuesFrom", cls))))


def predicate_nodes(
    v: Vocabulary, s: str, p: ir.Predicate, position: int, index: ClassIndex, iris: Iris, relations: dict[str, ir.Relation]
) -> list[El]:
    cls = s + predicate_class(p.name)
    axioms = [v.res("rdfs:subClassOf", s + "Predicate")]
    for role, param in zip(("Reference", "Target"), p.params):
        if param.type in index.classes:
            for kind in ("Parameter", "Object"):
                axioms.append(all_values(v, f"{s}hasPredicate_{role}{kind}", iris.model_ns + param.type))
    if p.definition is not None:
        for r in relations_used(p.definition, relations):
            restriction = El(
                "owl:Restriction",
                (),
                (v.res("owl:onProperty", s + "hasPredicate_StateRelation"), v.res("owl:someValuesFrom", relation_class(r, s))),
            )
            axioms.append(v.sub("rdfs:subClassOf", restriction))
    if p.doc:
        axioms.append(v.lit("rdfs:comment", p.doc))
    nodes = [v.node("owl:Class", cls, *axioms)]
    decl = [v.res("rdf:type", cls), v.lit(s + "hasPredicate_Name", p.name, STRING)]
    for role, param in zip(("Reference", "Target"), p.params):
        decl.append(v.res(f"{s}hasPredicate_{role}Parameter", param_iri(s, p.name, param.name)))
    if p.doc:
        decl.append(v.lit("rdfs:comment", p.doc))
    if p.definition is not None:
        decl.append(v.lit(KDSL + "definition", formula_text(p.definition)))
    decl.append(v.lit(KDSL + "order", position, XSD + "integer"))
    nodes.append(v.node("owl:NamedIndividual", s + p.name, *decl))
    nodes += [parameter_node(v, s, param_iri(s, p.name, q.name), q, index, iris) for q in p.params[:2]]
    return nodes


def function_nodes(v: Vocabulary, s: str, f: ir.Function, position: int, index: ClassIndex, iris: Iris) -> list[El]:
    decl = [v.res("rdf:type", s + "PDDL_Function"), v.lit(s + "hasFunction_Name", f.name, STRING)]
    for role, param in zip(("Ref", "Target"), f.params):
        decl.append(v.res(f"{s}hasFunction_{role}Param", param_iri(s, f.name, param.name)))
    if f.doc:
        decl.append(v.lit("rdfs:comment", f.doc))
    decl.append(v.lit(KDSL + "order", position, XSD + "integer"))
    nodes = [v.node("owl:NamedIndividual", s + f.name, *decl)]
    nodes += [parameter_node(v, s, param_iri(s, f.name, q.name), q, index, iris) for q in f.params[:2]]
    return nodes


def domain_node(v: Vocabulary, s: str, model: ir.Model, iris: Iris) -> El:
    children = [v.res("rdf:type", s + "PDDL_Domain")]
    if model.ontology:
        children.append(v.lit(s + "hasDomain_Name", model.ontology.name, STRING))
        if model.ontology.doc:
            children.append(v.lit("rdfs:comment", model.ontology.doc))
    children += [v.res(s + "hasDomain_Predicate", s + p.name) for p in model.predicates]
    children += [v.res(s + "hasDomain_Function", s + f.name) for f in model.functions]
    children += [v.res(s + "hasDomain_Action", s + a.name) for a in model.actions]
    return v.node("owl:NamedIndividual", domain_iri(model, iris), *children)


# ------------------------------------------------------------------ actions


def action_nodes(v: Vocabulary, s: str, a: ir.Action, position: int, index: ClassIndex, iris: Iris) -> list[El]:
    base = s + a.name
    ctx = Context(v, s, lambda name: param_iri(s, a.name, name), scenario=False)
    children = [
        v.res("rdf:type", s + "PDDL_Action"),
        v.lit(s + "hasAction_Name", a.name, STRING),
        v.res(s + "hasAction_ParameterList", f"{base}.parameters"),
        v.res(s + "hasAction_Precondition", f"{base}.precondition"),
        v.res(s + "hasAction_Effect", f"{base}.effect"),
    ]
    children += [v.res(s + "hasAction_FailureMode", f"{base}.failure.{i}") for i in range(1, len(a.failures) + 1)]
    if a.doc:
        children.append(v.lit("rdfs:comment", a.doc))
    children.append(v.lit(KDSL + "order", position, XSD + "integer"))
    nodes = [v.node("owl:NamedIndividual", base, *children)]
    params = [param_iri(s, a.name, p.name) for p in a.params]
    nodes.append(
        individual(
            ctx,
            f"{base}.parameters",
            v.res("rdf:type", s + "PDDL_ParameterList"),
            *(v.res(s + "hasParameterList_Parameter", p) for p in params),
        )
    )
    for i, p in enumerate(a.params):
        nxt = [v.res(s + "hasParameter_Next", params[i + 1])] if i + 1 < len(params) else []
        nodes.append(parameter_node(v, s, params[i], p, index, iris, *nxt))
    nodes += condition_set(ctx, f"{base}.precondition", "PDDL_Precondition", "Precondition", a.preconditions)
    nodes += condition_set(ctx, f"{base}.effect", "PDDL_Effect", "Effect", a.effects)
    for i, fm in enumerate(a.failures, start=1):
        nodes += failure_nodes(ctx, f"{base}.failure.{i}", fm, i)
    return nodes


def failure_nodes(ctx: Context, iri: str, fm: ir.FailureMode, position: int) -> list[El]:
    v, s = ctx.v, ctx.soap
    causes = [f"{iri}.cause.{j}" for j in range(1, len(fm.causes) + 1)]
    effects = [f"{iri}.effect.{k}" for k in range(1, len(fm.effects) + 1)]
    children = [v.res("rdf:type", s + "FailureMode"), v.lit(s + "hasFailureMode_Description", fm.description, STRING)]
    if fm.occurrence is not None:
        children.append(v.lit(s + "hasFailureMode_Occurrence", fm.occurrence, XSD + "decimal"))
    if fm.contingency:
        children.append(v.lit(s + "hasFailureMode_Contingency", fm.contingency, STRING))
    children += [v.res(s + "hasFailureMode_Cause", c) for c in causes]
    children += [v.res(s + "hasFailureMode_Effect", e) for e in effects]
    children += [v.res(s + "hasFailureMode_Predicate", s + d.predicate) for d in fm.detected_by if not d.negated]
    if fm.doc:
        children.append(v.lit("rdfs:comment", fm.doc))
    children.append(order(ctx, position))
    nodes = [individual(ctx, iri, *children)]
    for j, (c_iri, cause) in enumerate(zip(causes, fm.causes), start=1):
        nodes.append(
            individual(
                ctx,
                c_iri,
                v.res("rdf:type", s + "FailureCause"),
                v.lit(s + "hasFailureCause_Description", cause, STRING),
                *(v.res(s + "hasFailureCause_FailureEffect", e) for e in effects),
                order(ctx, j),
            )
        )
    for k, (e_iri, effect) in enumerate(zip(effects, fm.effects), start=1):
        nodes.append(
            individual(
                ctx,
                e_iri,
                v.res("rdf:type", s + "FailureEffect"),
                v.lit(s + "hasFailureEffect_Description", effect.description, STRING),
                v.lit(s + "hasFailureEffect_FailureSeverity", effect.severity, XSD + "int"),
                order(ctx, k),
            )
        )
    nodes += [negative(ctx, iri, s + "hasFailureMode_Predicate", s + d.predicate) for d in fm.detected_by if d.negated]
    return nodes


def all_different(v: Vocabulary, doc: Document) -> list[El]:
    """``owl:AllDifferent`` of every named individual of the document (the unique name assumption)."""
    members = [
        El("rdf:Description", (b.attrs[0],))
        for section in doc.sections
        for b in section.blocks
        if b.tag == "owl:NamedIndividual"
    ]
    members = list({m.attrs: m for m in members}.values())  # an individual may have two blocks
    if len(members) < 2:
        return []
    return [El("owl:AllDifferent", (), (El("owl:distinctMembers", (("rdf:parseType", "Collection"),), tuple(members)),))]
