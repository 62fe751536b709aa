"""Reading OWL back: kdsl's ontologies loaded into an owlready2 World, and HermiT's consistency check.

Used by the OWL → PDDL reader (kdsl.lower.owl2pddl) and by the tests; owlready2 is the
independent reader here — kdsl writes its RDF/XML itself (kdsl.emit.rdf_xml).

Loading never touches the network: from texts, the files are loaded in import order into
one World, so every import is already there when it is met; from a folder, the folder is put
first on owlready2's ``onto_path``, where it looks for an import by the last segment of its IRI.
"""

from __future__ import annotations

import contextlib
import io
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import owlready2
from owlready2.base import owl_imports

_ONTOLOGY = re.compile(r'<owl:Ontology rdf:about="([^"]+)"')
_IMPORT = re.compile(r'<owl:imports rdf:resource="([^"]+)"')


class OwlLoadError(Exception):
    """An OWL file that does not load (or whose imports are missing)."""

    def __init__(self, path: str, message: str) -> None:
        super().__init__(f"{path}: {message}")
        self.path = path
        self.message = message


@dataclass
class Loaded:
    world: owlready2.World
    ontologies: dict[str, owlready2.Ontology]  # file path → ontology


def ontology_iri(text: str) -> str | None:
    m = _ONTOLOGY.search(text)
    return m.group(1) if m else None


def import_order(files: dict[str, str]) -> list[str]:
    """The paths of ``files`` with every file after the files it imports."""
    by_iri = {}
    for path, text in files.items():
        iri = ontology_iri(text)
        if iri is None:
            raise OwlLoadError(path, "no owl:Ontology element")
        by_iri[iri] = path
    done: list[str] = []
    visiting: set[str] = set()

    def visit(path: str) -> None:
        if path in done:
            return
        if path in visiting:
            raise OwlLoadError(path, "import cycle")
        visiting.add(path)
        for imported in _IMPORT.findall(files[path]):
            if imported not in by_iri:
                raise OwlLoadError(path, f"imports {imported}, which is not among the files")
            visit(by_iri[imported])
        visiting.discard(path)
        done.append(path)

    for path in sorted(files):
        visit(path)
    return done


def load_texts(files: dict[str, str]) -> Loaded:
    """Load OWL texts (path → RDF/XML) into a fresh World, imports first."""
    world = owlready2.World()
    loaded: dict[str, owlready2.Ontology] = {}
    for path in import_order(files):
        text = files[path]
        try:
            with contextlib.redirect_stderr(io.StringIO()):  # owlready2 prints parse errors itself
                onto = world.get_ontology(ontology_iri(text)).load(fileobj=io.BytesIO(text.encode("utf-8")))
        except Exception as e:  # owlready2 raises many kinds; each means "does not load"
            raise OwlLoadError(path, _reason(e)) from e
        loaded[path] = onto
    return Loaded(world, loaded)


@contextlib.contextmanager
def _onto_path(folder: Path) -> Iterator[None]:
    owlready2.onto_path.insert(0, str(folder))
    try:
        yield
    finally:
        owlready2.onto_path.remove(str(folder))


def load_folder(folder: Path, names: list[str] | None = None) -> Loaded:
    """Load the ``*.owl`` files of ``folder`` (or just ``names``) from disk, imports from the same folder.

    Each file is loaded by the IRI it declares, which owlready2 resolves through ``onto_path``;
    loading it by its file IRI would give a second copy of it when another file imports it.
    """
    world = owlready2.World()
    loaded: dict[str, owlready2.Ontology] = {}
    paths = [folder / n for n in names] if names else sorted(folder.glob("*.owl"))
    with _onto_path(folder):
        for p in paths:
            try:
                iri = ontology_iri(p.read_text(encoding="utf-8"))
                if iri is None or iri.rsplit("/", 1)[-1] != p.name:
                    raise OwlLoadError(p.name, f"declares the ontology {iri}, which owlready2 would not find as {p.name}")
                loaded[p.name] = world.get_ontology(iri).load(only_local=True)
            except OwlLoadError:
                raise
            except Exception as e:
                raise OwlLoadError(p.name, _reason(e)) from e
    return Loaded(world, loaded)


def _reason(e: Exception) -> str:
    """The innermost message of an owlready2 error (its args nest tuples)."""
    arg: object = e
    while isinstance(arg, (Exception, tuple)) and getattr(arg, "args", arg):
        parts = arg.args if isinstance(arg, Exception) else arg
        arg = parts[-1]
    return str(arg) if str(arg) else type(e).__name__


# ------------------------------------------------------------------ HermiT


def hermit_classpath() -> str:
    from owlready2 import reasoning

    return reasoning._HERMIT_CLASSPATH


def hermit_consistent(world: owlready2.World, java: str | None = None, timeout: float = 600) -> tuple[bool, str]:
    """Run HermiT's consistency check (``-k``, not owlready2's full classification) on the World.

    Returns (consistent, HermiT's output). The World is saved as N-Triples without its
    ``owl:imports`` (they are all in the World already), so HermiT fetches nothing.
    """
    java = java or shutil.which("java") or "java"
    with tempfile.TemporaryDirectory(prefix="kdsl-hermit-") as tmp:
        nt = Path(tmp) / "world.nt"
        with open(nt, "wb") as fh:
            world.save(fh, format="ntriples", filter=lambda graph, s, p, o, d: p != owl_imports)
        command = [java, "-Xmx2000M", "-cp", hermit_classpath(), "org.semanticweb.HermiT.cli.CommandLine", "-k", nt.as_uri()]
        proc = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    output = (proc.stdout + proc.stderr).strip()
    if proc.returncode == 0 and "is satisfiable" in proc.stdout and "not satisfiable" not in proc.stdout:
        return True, output
    return False, output
