"""OWL → PDDL: the PDDL rebuilt from the ontologies alone equals the PDDL target's, and check_owl_pddl locates differences."""

from __future__ import annotations

import re

import pytest
from pddl import parse_domain, parse_problem

from kdsl.diagnostics import render
from kdsl.lower.owl2pddl import owl_to_pddl, read_model
from kdsl.lower.owl_compare import check_owl_pddl
from kdsl.lower.owl_read import load_folder, load_texts
from tests.conftest import KITS, KITTING, ROOT, golden
from tests.owl_support import CELL, build, owl_files, write_files


def _pddl(model_dir) -> dict[str, str]:
    return {p: t for p, t in build(model_dir).files.items() if p.startswith("pddl/")}


def test_pddl_rebuilt_from_the_kitting_ontologies_equals_the_direct_pddl(tmp_path):
    """The domain and all 7 problems, text for text, from the files on disk (no model, no IR of the build)."""
    folder = write_files(KITTING, tmp_path)
    again = owl_to_pddl(load_folder(folder))
    direct = _pddl(KITTING)
    assert set(again) == {"pddl/domain.pddl"} | {f"pddl/problem-{k}.pddl" for k in KITS}
    assert again == direct


def test_rebuilt_pddl_parses_to_the_same_objects(tmp_path):
    folder = write_files(KITTING, tmp_path)
    again = owl_to_pddl(load_folder(folder))
    direct = _pddl(KITTING)
    for name in ("domain.pddl", "problem-a2b3c3d1e1.pddl"):
        (tmp_path / f"direct-{name}").write_text(direct[f"pddl/{name}"])
        (tmp_path / f"owl-{name}").write_text(again[f"pddl/{name}"])
    parse = parse_domain
    assert parse(tmp_path / "owl-domain.pddl") == parse(tmp_path / "direct-domain.pddl")
    a, b = (parse_problem(tmp_path / f"{w}-problem-a2b3c3d1e1.pddl") for w in ("owl", "direct"))
    assert (a.objects, a.init, a.goal) == (b.objects, b.init, b.goal)


def test_the_test_cell_round_trips_expressions_negations_and_assignments():
    assert owl_to_pddl(load_texts(owl_files(CELL))) == _pddl(CELL)
    rebuilt = read_model(load_texts(owl_files(CELL)))
    pick = next(a for a in rebuilt.actions if a.name == "pick")
    original = next(a for a in build(CELL).model.actions if a.name == "pick")
    assert (pick.params, pick.preconditions, pick.effects) == (original.params, original.preconditions, original.effects)


@pytest.mark.parametrize("model_dir", [KITTING, CELL], ids=["kitting", "cell"])
def test_check_owl_pddl_finds_nothing_in_a_fresh_build(model_dir):
    result = build(model_dir)
    assert check_owl_pddl(result.files, result.model) == []


TYPE = '<soap:hasObject_Type rdf:resource="&kitting;KitTray"/>'
NPA = """    <owl:NegativePropertyAssertion>
        <owl:sourceIndividual rdf:resource="&soap;take-kit.precondition"/>
        <owl:assertionProperty rdf:resource="&soap;hasPrecondition_Predicate"/>
        <owl:targetIndividual rdf:resource="&soap;take-kit.precondition.2"/>
    </owl:NegativePropertyAssertion>
</rdf:RDF>"""
# Edits of the OWL files of a fresh build: (file, old text, new text), applied once each.
MUTATIONS = {
    "dropped effect": [("owl/soap.owl", '<soap:hasEffect_Predicate rdf:resource="&soap;put-part.effect.3"/>', "")],
    "flipped polarity": [
        ("owl/soap.owl", '        <soap:hasPrecondition_Predicate rdf:resource="&soap;take-kit.precondition.2"/>\n', ""),
        ("owl/soap.owl", "</rdf:RDF>", NPA),
    ],
    "renamed parameter": [
        ("owl/soap.owl", re.compile(r'(rdf:about="&soap;put-kit\.p\.kit">(?:\n.*?)*?string">)kit<'), r"\1box<"),
    ],
    "object type": [("owl/a2b2c1-init.owl", TYPE, TYPE.replace("KitTray", "Kit")), ("owl/a2b2c1-goal.owl", TYPE, TYPE.replace("KitTray", "Kit"))],
    "goal moved": [("owl/a4b4c2-goal.owl", "<soap:hasGoal_Predicate ", "<soap:hasInit_Predicate ")],
    "not loadable": [("owl/soap.owl", "</rdf:RDF>", "")],
}


def test_differences_are_reported_at_the_model_source(update_golden):
    result = build(KITTING)
    rendered = []
    for name, edits in MUTATIONS.items():
        files = dict(result.files)
        for path, old, new in edits:
            if isinstance(old, str):
                assert old in files[path], (name, old)
                files[path] = files[path].replace(old, new, 1)
            else:
                files[path], n = old.subn(new, files[path], count=1)
                assert n == 1, (name, old.pattern)
        diags = check_owl_pddl(files, result.model)
        assert diags, f"{name}: no difference found"
        assert {d.code for d in diags} == ({"KD303"} if name == "not loadable" else {"KD301"}), name
        rendered.append(f"== {name}\n" + "\n".join(render(d, result.sources) for d in diags))
    golden(ROOT / "tests" / "data" / "owl" / "mismatches.txt", "\n".join(rendered) + "\n", update_golden)


def test_edited_files_give_diagnostics_never_a_traceback():
    """Delete, duplicate or swap lines of the test cell's OWL files at random (fixed seed)."""
    import random

    result = build(CELL)
    rng = random.Random(20130724)
    paths = sorted(p for p in result.files if p.startswith("owl/"))
    seen = set()
    for _ in range(40):
        files = dict(result.files)
        path = rng.choice(paths)
        lines = files[path].split("\n")
        k, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        edit = rng.choice(("delete", "duplicate", "swap"))
        if edit == "delete":
            del lines[k]
        elif edit == "duplicate":
            lines.insert(k, lines[k])
        else:
            lines[k], lines[j] = lines[j], lines[k]
        files[path] = "\n".join(lines)
        codes = {d.code for d in check_owl_pddl(files, result.model)}
        assert codes <= {"KD301", "KD303"}, (path, edit, k)
        seen |= codes
    assert seen == {"KD301", "KD303"}
