"""The kitting model's XML Schema against NIST's own (xml2owl/schema/kitting.xsd, 2013Jan10D).

Both schemas are read by xmlschema and compared component by component: the same global
element, the same 47 types (43 complex, 4 simple), each complex type with the same
abstractness, base type and content (element names, types and occurrences, in order), each
simple type with the same base, facets and enumeration. NIST's four instance documents then
validate against kdsl's schema as they are.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import xmlschema

from tests.conftest import KITTING, NIST_2013
from kdsl.build import compile_model

NIST_XSD = NIST_2013 / "xml2owl" / "schema" / "kitting.xsd"
NIST_DATA = NIST_2013 / "xml2owl" / "data"
INSTANCE_FILES = ("kittingInstancesInit1.xml", "kittingInstancesGoal1.xml", "kittingInstancesInit2.xml", "kittingInstancesGoal2.xml")
ANY_TYPE = "{http://www.w3.org/2001/XMLSchema}anyType"


@pytest.fixture(scope="module")
def nist(reference: Path) -> xmlschema.XMLSchema:
    return xmlschema.XMLSchema(str(NIST_XSD))


@pytest.fixture(scope="module")
def ours() -> xmlschema.XMLSchema:
    result = compile_model(KITTING, ["xsd"])
    assert result.ok, [d.message for d in result.diagnostics]
    return xmlschema.XMLSchema(result.files["xsd/kitting.xsd"])


def shape(t) -> tuple:
    """A type as the comparison sees it; names are local (neither schema has a namespace)."""
    if t.is_simple():
        facets = {f.rpartition("}")[2]: getattr(v, "value", None) for f, v in t.facets.items() if f is not None}
        return ("simple", t.base_type.local_name, sorted(facets.items()), list(t.enumeration or []))
    base = t.base_type.local_name if t.base_type is not None and t.base_type.name != ANY_TYPE else None
    elements = [
        (e.local_name, e.type.local_name, e.min_occurs, e.max_occurs, _appinfo(e)) for e in t.content.iter_elements()
    ]
    return ("complex", t.abstract, base, elements)


def _appinfo(e) -> str | None:
    """The referenced type NIST notes in xs:appinfo for an IDREF element."""
    if e.type.local_name != "IDREF" or e.annotation is None:
        return None
    return "".join("".join(a.itertext()).strip() for a in e.annotation.appinfo) or None


def test_same_root_element(ours, nist) -> None:
    assert {n: e.type.local_name for n, e in ours.elements.items()} == {"KittingWorkstation": "KittingWorkstationType"}
    assert {n: e.type.local_name for n, e in nist.elements.items()} == {"KittingWorkstation": "KittingWorkstationType"}


def test_same_types(ours, nist) -> None:
    assert len(nist.types) == 47
    assert sorted(ours.types) == sorted(nist.types)
    assert sum(1 for t in nist.types.values() if t.is_simple()) == 4


@pytest.mark.parametrize("name", sorted(xmlschema.XMLSchema(str(NIST_XSD)).types) if NIST_XSD.exists() else [])
def test_type_is_nists(ours, nist, name: str) -> None:
    assert shape(ours.types[name]) == shape(nist.types[name])


def test_the_one_deviation_is_nists_unique_keys(ours, nist) -> None:
    """NIST declares four xs:key constraints (SkuName, SerialNumber) on the KitTray, Part,
    LargeContainer and PartsTray elements; the kdsl language has no construct for them."""
    keys = sorted(k.rpartition("}")[2] for k in nist.identities)
    assert keys == ["KitTrayKey", "LargeContainerKey", "PartKey", "PartsTrayKey"]
    assert not ours.identities


@pytest.mark.parametrize("file", INSTANCE_FILES)
def test_nist_instance_document_validates(ours, reference: Path, file: str) -> None:
    errors = list(ours.iter_errors(str(NIST_DATA / file)))
    assert not errors, f"{file}: {errors[0].reason} at {errors[0].path}"
