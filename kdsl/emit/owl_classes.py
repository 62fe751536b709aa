"""Emitter stage, OWL target: the class model as an OWL 2 ontology (``owl/<model>.owl``).

Mapping (docs/owl.md has the rules and the deviations from NIST's kittingClasses.owl):

- simple type ``T = decimal > 0`` → datatype ``t`` ≡ ``xsd:decimal[> 0]``; ``enum E {a, b}`` →
  datatype ``e`` ≡ ``{"a" "b"}`` (literals of the enumeration's base type, NMTOKEN)
- class ``C is P`` → ``C ⊑ P``; the classes without a parent are pairwise disjoint; an abstract
  class with subclasses is their disjoint union; the subclasses of a concrete class are
  pairwise disjoint (single inheritance: an object has one most specific class)
- attribute ``A: T [min..max]`` of ``C`` → property ``hasC_A`` with domain ``C`` and range ``T``
  (an object property for a class ``T``, else a data property); functional when ``max`` is 1;
  ``C ⊑ (=n hasC_A T)`` when ``min`` = ``max`` = n, else ``≥min`` and ``≤max`` restrictions
  where they say something; a contained class-typed attribute is inverse functional (a part
  has one owner) and has the inverse ``hadByA_C``; a ``ref`` attribute has neither
- documentation → ``rdfs:comment``; declaration order → ``kdsl:order`` (for the OWL → PDDL reader)
"""

from __future__ import annotations

from kdsl import ir
from kdsl.emit.rdf_xml import STANDARD, Document, El, Prefix, Vocabulary
from kdsl.lower.owl_names import KDSL, OWL, RDFS, XSD, ClassIndex, Iris, Property, datatype_name

NNI = XSD + "nonNegativeInteger"
_FACETS = {">": "minExclusive", ">=": "minInclusive", "<": "maxExclusive", "<=": "maxInclusive"}


def model_prefix(iris: Iris) -> Prefix:
    reserved = {p.name for p in STANDARD} | {"soap", "scenario", "xml"}
    name = iris.stem if iris.stem.isidentifier() and iris.stem.isascii() and iris.stem not in reserved else "model"
    return Prefix(name, iris.model_ns)


def annotation_declarations(v: Vocabulary, names: list[str]) -> list[El]:
    return [v.node("owl:AnnotationProperty", KDSL + n) for n in names]


def class_document(model: ir.Model, iris: Iris) -> Document:
    index = ClassIndex(model)
    prefixes = (*STANDARD, model_prefix(iris))
    v = Vocabulary(prefixes)
    onto = model.ontology
    doc = Document(iris.model, prefixes, f"The class model of {onto.name if onto else 'the model'} (OWL 2, RDF/XML)")
    if onto:
        doc.header.append(v.lit("rdfs:label", onto.name))
        if onto.doc:
            doc.header.append(v.lit("rdfs:comment", onto.doc))
        if onto.version:
            doc.header.append(v.lit("owl:versionInfo", onto.version))
        for unit in onto.units:
            doc.header.append(v.lit(KDSL + "unit", f"{unit.quantity} {unit.unit}"))
    names = ["order", "unit"] if onto and onto.units else ["order"]
    doc.section("Annotation properties").blocks.extend(annotation_declarations(v, names))
    doc.section("Datatypes").blocks.extend(datatype_node(v, t, index, iris) for t in index.types.values())
    classes = doc.section("Classes, each followed by its properties")
    for order, cls in enumerate(index.classes.values(), start=1):
        classes.blocks.append(class_node(v, cls, order, index, iris))
        for prop in index.properties(cls):
            classes.blocks.extend(property_nodes(v, prop, index, iris))
    doc.section("Disjoint classes").blocks.extend(disjointness(v, index, iris))
    return doc


def datatype_node(v: Vocabulary, t: ir.SimpleType, index: ClassIndex, iris: Iris) -> El:
    base = index.base_datatype(t.base) or RDFS + "Literal"
    if t.is_enum:
        definition = El("rdfs:Datatype", (), (v.literal_list("owl:oneOf", list(t.values), base),))
    else:
        facets = [
            El("rdf:Description", (), (v.lit(XSD + _FACETS[b.op], b.value, base),)) for b in t.bounds
        ]
        definition = El("rdfs:Datatype", (), (v.res("owl:onDatatype", base), v.node_collection("owl:withRestrictions", facets)))
    children = [v.sub("owl:equivalentClass", definition)]
    if t.doc:
        children.append(v.lit("rdfs:comment", t.doc))
    return v.node("rdfs:Datatype", iris.model_ns + datatype_name(t.name), *children)


def class_node(v: Vocabulary, cls: ir.Class, order: int, index: ClassIndex, iris: Iris) -> El:
    ns = iris.model_ns
    children: list[El] = []
    if cls.parent in index.classes:
        children.append(v.res("rdfs:subClassOf", ns + cls.parent))
    for prop in index.properties(cls):
        children.extend(v.sub("rdfs:subClassOf", r) for r in cardinality_restrictions(v, prop, index, iris))
    subclasses = index.children.get(cls.name, [])
    if cls.abstract and subclasses:
        children.append(v.collection("owl:disjointUnionOf", [ns + s for s in subclasses]))
    if cls.doc:
        children.append(v.lit("rdfs:comment", cls.doc))
    children.append(v.lit(KDSL + "order", order, XSD + "integer"))
    return v.node("owl:Class", ns + cls.name, *children)


def range_iri(prop: Property, index: ClassIndex, iris: Iris) -> str:
    t = prop.attribute.type
    if prop.is_object:
        return iris.model_ns + t
    return index.datatype(t, iris.model_ns) or RDFS + "Literal"


def cardinality_restrictions(v: Vocabulary, prop: Property, index: ClassIndex, iris: Iris) -> list[El]:
    """``=n``, or ``≥min`` / ``≤max``, qualified by the range; none for ``[0..1]`` and ``[0..*]``."""
    a = prop.attribute
    on = ("owl:onClass" if prop.is_object else "owl:onDataRange", range_iri(prop, index, iris))
    p = iris.model_ns + prop.name

    def restriction(kind: str, n: int) -> El:
        return El(
            "owl:Restriction",
            (),
            (v.res("owl:onProperty", p), v.lit(kind, n, NNI), v.res(*on)),
        )

    if a.max is not None and a.min == a.max:
        return [restriction("owl:qualifiedCardinality", a.min)]
    out = []
    if a.min > 0:
        out.append(restriction("owl:minQualifiedCardinality", a.min))
    if a.max is not None and a.max > 1:
        out.append(restriction("owl:maxQualifiedCardinality", a.max))
    return out


def property_nodes(v: Vocabulary, prop: Property, index: ClassIndex, iris: Iris) -> list[El]:
    ns = iris.model_ns
    a = prop.attribute
    rng = range_iri(prop, index, iris)
    children: list[El] = []
    if a.max == 1:
        children.append(v.res("rdf:type", OWL + "FunctionalProperty"))
    if prop.inverse:
        children.append(v.res("rdf:type", OWL + "InverseFunctionalProperty"))
    children += [v.res("rdfs:domain", ns + prop.owner), v.res("rdfs:range", rng)]
    if a.doc:
        children.append(v.lit("rdfs:comment", a.doc))
    tag = "owl:ObjectProperty" if prop.is_object else "owl:DatatypeProperty"
    nodes = [v.node(tag, ns + prop.name, *children)]
    if prop.inverse:
        nodes.append(
            v.node(
                "owl:ObjectProperty",
                ns + prop.inverse,
                v.res("owl:inverseOf", ns + prop.name),
                v.res("rdfs:domain", rng),
                v.res("rdfs:range", ns + prop.owner),
            )
        )
    return nodes


def disjointness(v: Vocabulary, index: ClassIndex, iris: Iris) -> list[El]:
    """The root classes, and the subclasses of each concrete class, pairwise disjoint."""
    groups = [index.roots()]
    groups += [kids for name, kids in index.children.items() if not index.classes[name].abstract]
    return [
        El("owl:AllDisjointClasses", (), (v.collection("owl:members", [iris.model_ns + c for c in g]),))
        for g in groups
        if len(g) >= 2
    ]
