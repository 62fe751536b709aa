"""Lowering for OWL: the IRIs of the generated ontologies and NIST's xml2owl names.

NIST's xml2owl tool named the OWL side of its XML Schema like this (``Ontology/Kitting/
kittingClasses.owl``, 2013), and kdsl keeps it:

- class ``C`` → class ``C``; simple type ``PositiveDecimal`` → datatype ``positiveDecimal``;
- attribute ``A`` of class ``C`` → property ``hasC_A``; a contained (not ``ref``) class-typed
  attribute also gets the inverse ``hadByA_C``;
- a ``ref`` attribute (an XML IDREF) drops a trailing ``Name`` — ``RefObjectName`` →
  ``hasPhysicalLocation_RefObject``, ``DesignName`` → ``hasKit_Design`` — and has no inverse.

IRIs: the model's ``namespace`` N (``http://www.nist.gov/el/ontologies/kittingClasses.owl``)
is the namespace of the class model's terms (``N#Kit``, exactly NIST's IRIs); the ontologies
live beside it, at ``B/kitting.owl``, ``B/soap.owl``, ``B/<scenario>-init.owl`` where B is N's
parent. owlready2 finds an imported ontology in ``onto_path`` by the last segment of its IRI,
so those IRIs resolve to the generated files without any network access.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterator

from kdsl import ir
from kdsl.lower import classes

RDF = "http://www.w3.org/1999/02/22-rdf-syntax-ns#"
RDFS = "http://www.w3.org/2000/01/rdf-schema#"
OWL = "http://www.w3.org/2002/07/owl#"
XSD = "http://www.w3.org/2001/XMLSchema#"
# kdsl's own annotation properties (declaration order, units, a predicate's definition text).
KDSL = "https://w3id.org/kdsl#"

DEFAULT_BASE = "http://www.example.org"  # RFC 2606: a model without 'namespace' gets example IRIs

SOAP_FILE = "soap"
NCNAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.-]*\Z")
# Characters kept out of namespace IRIs: they would need escaping in XML entities and attributes.
_IRI_OK = re.compile(r"[A-Za-z][A-Za-z0-9+.-]*:[^\s<>\"{}|\\^`&%']*\Z")


@dataclass(frozen=True)
class Iris:
    """Ontology IRIs and term namespaces of one model's OWL output."""

    base: str  # the folder IRI of all generated ontologies, no trailing '/'
    stem: str  # file stem of the class model: the lower-case ontology name ("kitting")
    model_ns: str  # namespace of the class model's terms, ends with '#'

    @property
    def model(self) -> str:
        return f"{self.base}/{self.stem}.owl"

    @property
    def soap(self) -> str:
        return f"{self.base}/{SOAP_FILE}.owl"

    @property
    def soap_ns(self) -> str:
        return self.soap + "#"

    def scenario(self, name: str, part: str) -> str:
        """The ontology IRI of ``<name>-init.owl`` or ``<name>-goal.owl``."""
        return f"{self.base}/{name}-{part}.owl"

    def scenario_ns(self, name: str) -> str:
        """Namespace of a scenario's objects and world, shared by its init and goal ontologies."""
        return f"{self.base}/{name}#"


def model_stem(model: ir.Model) -> str:
    return (model.ontology.name if model.ontology else "model").lower()


def iris(model: ir.Model) -> Iris:
    stem = model_stem(model)
    namespace = model.ontology.namespace if model.ontology else None
    if not namespace:
        base = f"{DEFAULT_BASE}/{stem}"
        return Iris(base=base, stem=stem, model_ns=f"{base}/{stem}.owl#")
    ns = namespace.rstrip("#/")
    scheme_end = ns.find("//") + 2 if "//" in ns else 0
    base = ns.rsplit("/", 1)[0] if ns.rfind("/") >= scheme_end else ns
    return Iris(base=base, stem=stem, model_ns=ns + "#")


def namespace_ok(namespace: str) -> bool:
    return bool(_IRI_OK.match(namespace))


# ------------------------------------------------------------------ NIST's xml2owl names


def attribute_stem(attr: ir.Attribute) -> str:
    """``RefObjectName`` (ref) → ``RefObject``; any other attribute keeps its name."""
    if attr.ref and attr.name.endswith("Name") and len(attr.name) > len("Name"):
        return attr.name[: -len("Name")]
    return attr.name


def property_name(owner: str, attr: ir.Attribute) -> str:
    return f"has{owner}_{attribute_stem(attr)}"


def inverse_name(owner: str, attr: ir.Attribute) -> str:
    return f"hadBy{attribute_stem(attr)}_{owner}"


def datatype_name(type_name: str) -> str:
    """NIST's datatypes start lower-case: ``PositiveDecimal`` → ``positiveDecimal``."""
    return type_name[:1].lower() + type_name[1:]


def predicate_class(name: str) -> str:
    """NIST's class of a predicate: ``part-location-robot`` → ``Part-Location-Robot``.

    A name that is capitalised already (``On-Table``) gets ``-Predicate`` appended, so that the
    class and the predicate's declaration individual (``On-Table``) keep different IRIs.
    """
    cls = "-".join(part[:1].upper() + part[1:] for part in name.split("-"))
    return cls if cls != name else f"{cls}-Predicate"


# The per-axis RCC8 relations and the cardinal directions (paper §4.2.2) as the language
# names them, with the OWL class names of NIST's Ontology/Kitting/soap.owl.
RCC8 = ("DC", "EC", "PO", "EQ", "TPP", "NTPP", "TPPi", "NTPPi")
AXES = ("x", "y", "z")
# r(b, a) is converse(r)(a, b)
_CONVERSE = {"TPP": "TPPi", "TPPi": "TPP", "NTPP": "NTPPi", "NTPPi": "NTPP"}


def builtin_relations() -> Iterator[tuple[str, str]]:
    """(language name, OWL class) of the 24 RCC8 relations, then the 6 cardinal directions."""
    for axis in AXES:
        for r in RCC8:
            yield f"{axis}-{r}", f"{axis.upper()}-{r}"
    for word in ("greater", "smaller"):
        for axis in AXES:
            yield f"{word}-{axis}", f"{word.capitalize()}-{axis.upper()}"


BUILTIN_RELATIONS = dict(builtin_relations())


def converse(name: str) -> str:
    """The built-in relation r' with r(b, a) = r'(a, b)."""
    head, _, tail = name.partition("-")
    if head in ("greater", "smaller"):
        return f"{'smaller' if head == 'greater' else 'greater'}-{tail}"
    return f"{head}-{_CONVERSE.get(tail, tail)}"


# ------------------------------------------------------------------ datatypes

# XSD built-ins in the OWL 2 datatype map (OWL 2 Structural Specification §4), by model name.
OWL_DATATYPES = frozenset(
    """decimal integer nonNegativeInteger nonPositiveInteger positiveInteger negativeInteger long int
    short byte unsignedLong unsignedInt unsignedShort unsignedByte double float string
    normalizedString token language Name NCName NMTOKEN boolean hexBinary base64Binary anyURI
    dateTime dateTimeStamp""".split()
)
# XSD types outside the OWL 2 datatype map that have a same-valued one inside it.
OWL_SUBSTITUTES = {"ID": "NCName", "IDREF": "NCName"}


def xsd_datatype(name: str) -> str | None:
    """The XSD datatype of a built-in type name; None when OWL 2 has none for it."""
    if name in OWL_DATATYPES:
        return XSD + name
    if name in OWL_SUBSTITUTES:
        return XSD + OWL_SUBSTITUTES[name]
    return None


# ------------------------------------------------------------------ the class model as OWL sees it


@dataclass(frozen=True)
class Property:
    """One attribute of one class, as an OWL property."""

    owner: str
    attribute: ir.Attribute
    is_object: bool  # class-typed (object property) or value-typed (data property)

    @property
    def name(self) -> str:
        return property_name(self.owner, self.attribute)

    @property
    def inverse(self) -> str | None:
        """``hadByA_C`` for a contained class-typed attribute; None for references and values."""
        if self.is_object and not self.attribute.ref:
            return inverse_name(self.owner, self.attribute)
        return None


class ClassIndex(classes.ClassIndex):
    """The class model as OWL sees it: attributes as properties, simple types as datatypes."""

    def __init__(self, model: ir.Model) -> None:
        super().__init__(model)
        self._found: dict[tuple[str, str], Property | None] = {}

    def roots(self) -> list[str]:
        """The roots of the OWL class hierarchy: classes whose parent is no class of the model."""
        return self.hierarchy_roots()

    def properties(self, cls: ir.Class) -> list[Property]:
        return [Property(cls.name, a, a.type in self.classes) for a in cls.attributes]

    def find_attribute(self, cls: str, attribute: str) -> Property | None:
        """The attribute ``attribute`` of ``cls`` or of its nearest ancestor that declares it."""
        key = (cls, attribute)
        if key not in self._found:
            found = self.declaration(cls, attribute)
            self._found[key] = Property(found[0], found[1], found[1].type in self.classes) if found else None
        return self._found[key]

    def datatype(self, type_name: str, model_ns: str) -> str | None:
        """The IRI of the datatype of a value-typed attribute (a simple type or a built-in)."""
        if type_name in self.types:
            return model_ns + datatype_name(type_name)
        return xsd_datatype(type_name)

    def base_datatype(self, type_name: str) -> str | None:
        """The XSD datatype literals of ``type_name`` are written in (a simple type's base)."""
        return xsd_datatype(self.rests_on(type_name))
