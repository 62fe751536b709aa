"""Consistency stage, OWL reader: ``owl/*.owl`` loaded by owlready2, imports resolved from the same files.

The files are written to a temporary folder, which goes first on owlready2's ``onto_path``;
each ontology is loaded by its IRI, imports first, with ``only_local`` — owlready2 finds an
import by the last segment of its IRI, so nothing is fetched from the network. The inventory
is what owlready2 then holds, by IRI: each ontology (its file and imports), the classes,
properties and individuals each one declares (individuals with their asserted classes), the
datatypes, and from the SOAP vocabulary the actions, predicates and functions of the
``PDDL_Domain`` and the ``PDDL_Problem`` of each scenario, with their names.

With ``--reason`` the loaded World is also given to HermiT, whose verdict is a failure when
the ontologies are inconsistent; that reading is never cached.
"""

from __future__ import annotations

import re
import shutil
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any

from kdsl.consistency.cache import cached
from kdsl.consistency.inventory import Failure, Inventory

ONTOLOGY, CLASS, PROPERTY, DATATYPE, INDIVIDUAL = "ontology", "owl-class", "owl-property", "owl-datatype", "owl-individual"
SOAP_ACTION, SOAP_PREDICATE, SOAP_FUNCTION, SOAP_PROBLEM = "soap-action", "soap-predicate", "soap-function", "soap-problem"

_ONTOLOGY = re.compile(r'<owl:Ontology\s+rdf:about="([^"]+)"')
_IMPORT = re.compile(r'<owl:imports\s+rdf:resource="([^"]+)"')
_LINE = re.compile(r"line (\d+)")


def read_owl(files: dict[str, str], reason: bool = False, java: str | None = None) -> Inventory:
    owl = {rel: files[rel] for rel in sorted(files) if rel.startswith("owl/") and rel.endswith(".owl")}
    if not owl:
        return Inventory("owl")
    if reason:
        return _read(owl, reason=True, java=java)
    texts = [part for rel, text in owl.items() for part in (rel, text)]
    return cached("owlready2:ontologies", _version(), texts, lambda: _read(owl))


@lru_cache(maxsize=1)
def _version() -> str:
    from importlib.metadata import version

    return version("owlready2")


def import_order(owl: dict[str, str], inv: Inventory) -> list[tuple[str, str, list[str]]]:
    """(file, ontology IRI, files it imports) with every file after the files it imports; a file
    that names no ontology, or imports one that is not among the files, is a failure."""
    iri_of: dict[str, str] = {}
    for rel, text in owl.items():
        m = _ONTOLOGY.search(text)
        if m is None:
            inv.fail(Failure(rel, "no owl:Ontology element: not an OWL ontology in RDF/XML", "owlready2", 1))
        else:
            iri_of[rel] = m.group(1)
    file_of = {iri: rel for rel, iri in iri_of.items()}
    order: list[str] = []
    imports: dict[str, list[str]] = {}
    bad: set[str] = set()

    def visit(rel: str, path: tuple[str, ...]) -> bool:
        if rel in order:
            return True
        if rel in bad:
            return False
        if rel in path:
            inv.fail(Failure(rel, "import cycle", "owlready2"))
            bad.add(rel)
            return False
        ok = True
        imports[rel] = []
        for imported in _IMPORT.findall(owl[rel]):
            if imported not in file_of:
                inv.fail(Failure(rel, f"imports {imported}, which is none of the generated ontologies", "owlready2"))
                ok = False
            elif not visit(file_of[imported], path + (rel,)):
                ok = False
            else:
                imports[rel].append(file_of[imported])
        if ok:
            order.append(rel)
        else:
            bad.add(rel)
        return ok

    for rel in iri_of:
        visit(rel, ())
    return [(rel, iri_of[rel], imports[rel]) for rel in order]


def load(owl: dict[str, str], inv: Inventory) -> tuple[Any, dict[str, Any]]:
    """A fresh owlready2 World with every file that loads, and its ontologies by file.

    A file whose import failed is not loaded (owlready2 would try the import again); the
    import's own failure says why.
    """
    import contextlib
    import io

    import owlready2

    world = owlready2.World()
    loaded: dict[str, Any] = {}
    folder = Path(tempfile.mkdtemp(prefix="kdsl-check-owl-"))
    try:
        for rel, text in owl.items():
            (folder / Path(rel).name).write_text(text, encoding="utf-8")
        owlready2.onto_path.insert(0, str(folder))
        try:
            for rel, iri, imported in import_order(owl, inv):
                if any(i not in loaded for i in imported):
                    continue
                try:
                    with contextlib.redirect_stderr(io.StringIO()):  # owlready2 prints its parser's traceback
                        loaded[rel] = world.get_ontology(iri).load(only_local=True)
                except Exception as e:  # owlready2 raises many kinds; each means "does not load"
                    inv.fail(_load_failure(rel, e, folder))
        finally:
            owlready2.onto_path.remove(str(folder))
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    return world, loaded


def _load_failure(rel: str, e: BaseException, folder: Path) -> Failure:
    cause = e.__cause__ or e.__context__ or e
    message = " ".join(str(cause).split()) or type(cause).__name__
    message = message.replace(str(folder) + "/", "")
    m = _LINE.search(message) or _LINE.search(str(e))
    line = int(m.group(1)) if m else getattr(cause, "lineno", None)
    return Failure(rel, message, "owlready2", line if isinstance(line, int) else None)


def _read(owl: dict[str, str], reason: bool = False, java: str | None = None) -> Inventory:
    inv = Inventory("owl")
    world, loaded = load(owl, inv)
    for rel, onto in loaded.items():
        inv.add(ONTOLOGY, onto.base_iri.rstrip("#"), {"file": rel, "imports": sorted({o.base_iri.rstrip("#") for o in onto.imported_ontologies})}, rel)
        for c in onto.classes():
            inv.add(CLASS, c.iri, None, rel)
        for p in onto.properties():
            inv.add(PROPERTY, p.iri, _property_kind(p), rel)
        for i in onto.individuals():
            inv.add(INDIVIDUAL, i.iri, sorted({c.iri for c in i.is_a if hasattr(c, "iri")}), rel)
    for row in _rows(world, "SELECT DISTINCT ?d WHERE { ?d a rdfs:Datatype . FILTER(isIRI(?d)) }"):
        inv.add(DATATYPE, row[0].iri if hasattr(row[0], "iri") else str(row[0]))
    _soap(world, inv)
    if reason and loaded and not inv.failures:
        _hermit(world, inv, java)
    return inv


def _property_kind(p: Any) -> str:
    import owlready2

    if isinstance(p, owlready2.ObjectPropertyClass):
        return "object"
    if isinstance(p, owlready2.DataPropertyClass):
        return "data"
    return "annotation"


def _rows(world: Any, query: str) -> list[list[Any]]:
    try:
        return [list(r) for r in world.sparql(query)]
    except Exception:  # a World without the terms a query names
        return []


def _soap(world: Any, inv: Inventory) -> None:
    """The SOAP individuals: actions, the domain's predicates and functions, the problems."""
    soap = next((iri[: -len("PDDL_Action")] for iri in inv.of(CLASS) if iri.endswith("#PDDL_Action")), None)
    if soap is None:
        return
    queries = (
        (SOAP_ACTION, f"SELECT DISTINCT ?x ?n WHERE {{ ?x a <{soap}PDDL_Action> . ?x <{soap}hasAction_Name> ?n }}"),
        (SOAP_PREDICATE, f"SELECT DISTINCT ?x ?n WHERE {{ ?d a <{soap}PDDL_Domain> . ?d <{soap}hasDomain_Predicate> ?x . ?x <{soap}hasPredicate_Name> ?n }}"),
        (SOAP_FUNCTION, f"SELECT DISTINCT ?x ?n WHERE {{ ?d a <{soap}PDDL_Domain> . ?d <{soap}hasDomain_Function> ?x . ?x <{soap}hasFunction_Name> ?n }}"),
    )
    for kind, query in queries:
        for x, name in _rows(world, query):
            inv.add(kind, str(name), x.iri, inv.file_of(INDIVIDUAL, x.iri))
    problems: dict[str, dict[str, Any]] = {}
    query = f"SELECT DISTINCT ?x ?n WHERE {{ ?x a <{soap}PDDL_Problem> . ?x <{soap}hasProblem_Name> ?n }}"
    for x, name in _rows(world, query):
        entry = problems.setdefault(str(name), {"iri": x.iri, "objects": set()})
        for (o,) in _rows(world, f"SELECT DISTINCT ?o WHERE {{ <{x.iri}> <{soap}hasProblem_Object> ?o }}"):
            entry["objects"].add(o.iri)
    for name, entry in problems.items():
        inv.add(SOAP_PROBLEM, name, {"iri": entry["iri"], "objects": sorted(entry["objects"])}, inv.file_of(INDIVIDUAL, entry["iri"]))


def _hermit(world: Any, inv: Inventory, java: str | None) -> None:
    """HermiT's consistency verdict on the whole World (kdsl.lower.owl_read when present)."""
    first = next(iter(inv.of(ONTOLOGY).values()))["file"]
    try:
        from kdsl.lower.owl_read import hermit_consistent
    except ImportError:
        hermit_consistent = None
    try:
        if hermit_consistent is not None:
            consistent, output = hermit_consistent(world, java)
        else:
            import owlready2

            try:
                owlready2.sync_reasoner_hermit(world, infer_property_values=False, debug=0)
                consistent, output = True, ""
            except owlready2.OwlReadyInconsistentOntologyError as e:
                consistent, output = False, str(e)
    except (OSError, Exception) as e:  # no Java, a timeout, a crash: the reasoning did not happen
        inv.fail(Failure(first, f"HermiT could not run: {type(e).__name__}: {e}", "HermiT"))
        return
    if not consistent:
        lines = [line for line in output.splitlines() if line.strip()][-3:]
        inv.fail(Failure(first, "HermiT finds the ontologies inconsistent" + (": " + " ".join(lines) if lines else ""), "HermiT"))
