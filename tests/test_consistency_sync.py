"""``kdsl check``, in sync: the committed ``generated/`` must equal a fresh build, output by output.

Each test edits its own built copy of the kitting model (tests/consistency_support.py) and
runs the real command line. The oracle is the byte content of the files and the manifest's
hashes, recomputed here with hashlib, not kdsl's own comparison.
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
from pathlib import Path

import pytest

from kdsl.build import compile_model
from tests.consistency_support import _own_cache, built_kitting, cell, check_cache, edit, kdsl  # noqa: F401

PUT_PART_DOC = "which comes from the PartsTray partstray, in the Kit kit"


def generated(root: Path) -> dict[str, bytes]:
    out = root / "generated"
    return {p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


def test_a_fresh_build_is_in_sync(cell: Path) -> None:
    code, output = kdsl("check", cell)
    assert code == 0, output
    assert "in sync" in output
    assert "KD30" not in output


def test_editing_the_model_without_rebuilding_fails_with_a_diff(cell: Path) -> None:
    edit(cell / "actions.kdsl", PUT_PART_DOC, "which comes from the PartsTray partstray, into the Kit kit")
    code, output = kdsl("check", cell)
    assert code == 1, output
    assert re.search(r"error\[KD302\]: \S*generated/pddl/domain\.pddl is out of date with the model", output)
    # a unified diff: both sides named, the old line removed, the new one added
    assert "domain.pddl (committed)" in output and "domain.pddl (model)" in output
    assert re.search(r"^ +-  ; The Robot robot puts the Part part, which comes from the PartsTray partstray, in the Kit", output, re.M)
    assert re.search(r"^ +\+  ; The Robot robot puts the Part part, which comes from the PartsTray partstray, into the", output, re.M)
    assert "run 'kdsl build'" in output
    # the documentation is in the OWL and the command docs too; nothing else changed
    stale = set(re.findall(r"generated/(\S+) is out of date", output))
    assert stale == {"pddl/domain.pddl", "owl/soap.owl", "docs/commands.md"} | ({"docs/model.md"} & set(generated(cell)))

    code, output = kdsl("build", cell)
    assert code == 0, output
    code, output = kdsl("check", cell)
    assert code == 0, output


def test_a_comment_only_change_does_not_fail(cell: Path) -> None:
    actions = cell / "actions.kdsl"
    text = actions.read_text(encoding="utf-8")
    text = "# a new comment at the top\n" + text.replace("    requires\n", "    requires\n        # why this holds\n", 1)
    actions.write_text(text, encoding="utf-8")
    before = generated(cell)
    code, output = kdsl("check", cell)
    assert code == 0, output
    # the model file did change (its manifest hash is stale), the outputs did not
    manifest = json.loads(before["manifest.json"])
    assert manifest["model_files"]["actions.kdsl"] != hashlib.sha256(actions.read_bytes()).hexdigest()
    assert generated(cell) == before


# One hand edit per target (and the manifest): (file, text in it, replacement).
HAND_EDITS = [
    ("pddl/domain.pddl", "(:action put-part", "(:action put-parts"),
    ("pddl/problem-a2b1c1.pddl", "(:goal", "(:goal (robot-empty robot_1)"),
    ("owl/soap.owl", "<rdfs:label>", "<rdfs:label>edited "),
    ("owl/a2b1c1-init.owl", "</rdf:RDF>", "<!-- edited -->\n</rdf:RDF>"),
    ("xsd/kitting.xsd", 'minOccurs="0"', 'minOccurs="1"'),
    ("xml/a2b1c1-world.xml", "<X>", "<X>1"),
    ("sql/sqlite/schema.sql", " NOT NULL,", ","),
    ("sql/postgresql/a2b1c1-world.sql", "COMMIT;", "ROLLBACK;"),
    ("sql/mysql/schema.sql", "ENGINE=InnoDB", "ENGINE=MyISAM"),
    ("crcl/commands.csv", "MoveStraight=true", "MoveStraight=false"),
    ("docs/commands.md", "|", "||"),
]


@pytest.mark.parametrize(("rel", "old", "new"), HAND_EDITS, ids=[e[0] for e in HAND_EDITS])
def test_a_hand_edit_of_a_generated_file_is_caught(cell: Path, rel: str, old: str, new: str) -> None:
    edit(cell / "generated" / rel, old, new)
    code, output = kdsl("check", cell)
    assert code == 1, output
    assert re.search(rf"error\[KD302\]: \S*generated/{re.escape(rel)} is out of date with the model", output), output
    assert f"{rel} (committed)" in output
    # only that file: the manifest still describes the fresh outputs
    assert len(re.findall(r"error\[KD302\]", output)) == 1, output


@pytest.mark.parametrize(
    ("old", "new"),
    [
        (None, "hash"),  # an output hash changed
        ('"target": "pddl"', '"target": "owl"'),  # an output claimed by another target
        ("{\n", "{\n  \n"),  # layout only
        (None, "version"),  # the kdsl version recorded (informative, but the file was hand-edited)
    ],
    ids=["hash", "target", "layout", "version"],
)
def test_a_hand_edit_of_the_manifest_is_caught(cell: Path, old: str | None, new: str) -> None:
    path = cell / "generated" / "manifest.json"
    text = path.read_text(encoding="utf-8")
    if new == "hash":
        digest = json.loads(text)["outputs"]["pddl/domain.pddl"]["sha256"]
        text = text.replace(digest, digest[::-1])
    elif new == "version":
        text = re.sub(r'"kdsl_version": "[^"]*"', '"kdsl_version": "0.0.0-edited"', text)
    else:
        text = text.replace(old, new, 1)
    path.write_text(text, encoding="utf-8")
    code, output = kdsl("check", cell)
    if new == "version":
        # the version is informative: outputs equal to a fresh build are in sync whichever
        # kdsl wrote them; the difference is a warning
        assert code == 0, output
        assert re.search(r"warning\[KD302\]: \S*generated/manifest\.json was written by kdsl 0\.0\.0-edited", output), output
        return
    assert code == 1, output
    assert re.search(r"error\[KD302\]: \S*generated/manifest\.json (does not match the outputs|is not as kdsl writes it)", output), output


def test_missing_and_leftover_files_are_caught(cell: Path) -> None:
    (cell / "generated" / "xml" / "a2b2c1-world.xml").unlink()
    (cell / "generated" / "pddl" / "problem-old.pddl").write_text("(define (problem old))\n", encoding="utf-8")
    code, output = kdsl("check", cell)
    assert code == 1, output
    assert re.search(r"generated/xml/a2b2c1-world\.xml is missing from the generated output", output)
    assert re.search(r"generated/pddl/problem-old\.pddl is not produced by the model any more", output)


def test_a_model_never_built_fails(cell: Path) -> None:
    shutil.rmtree(cell / "generated")
    code, output = kdsl("check", cell)
    assert code == 1, output
    assert "does not exist: the model has never been built there" in output


def test_check_fix_rebuilds_and_then_passes(cell: Path) -> None:
    edit(cell / "actions.kdsl", PUT_PART_DOC, "which comes from the PartsTray partstray, into the Kit kit")
    edit(cell / "generated" / "crcl" / "commands.csv", "MoveStraight=true", "MoveStraight=false")
    (cell / "generated" / "sql" / "sqlite" / "a2b1c1-world.sql").unlink()
    (cell / "generated" / "stray.txt").write_text("left over\n", encoding="utf-8")
    code, output = kdsl("check", cell, "--fix")
    assert code == 0, output
    assert "rebuilt" in output
    fresh = compile_model(cell)
    on_disk = generated(cell)
    assert set(on_disk) == set(fresh.files) | {"manifest.json"}
    for rel, text in fresh.files.items():
        assert on_disk[rel] == text.encode("utf-8"), rel
    manifest = json.loads(on_disk["manifest.json"])
    assert manifest["outputs"]["crcl/commands.csv"]["sha256"] == hashlib.sha256(on_disk["crcl/commands.csv"]).hexdigest()
    code, output = kdsl("check", cell)
    assert code == 0, output


def test_check_fix_does_not_rebuild_a_model_with_errors(cell: Path) -> None:
    edit(cell / "actions.kdsl", "robot-empty(robot)", "robot-empty(robot, robot)")
    before = generated(cell)
    code, output = kdsl("check", cell, "--fix")
    assert code == 1, output
    assert "KD104" in output
    assert generated(cell) == before


def test_check_out_compares_another_folder(cell: Path, tmp_path: Path) -> None:
    other = tmp_path / "elsewhere"
    shutil.copytree(cell / "generated", other)
    shutil.rmtree(cell / "generated")
    code, output = kdsl("check", cell, "--out", other)
    assert code == 0, output


def test_json_output_lists_the_findings(cell: Path) -> None:
    edit(cell / "generated" / "xsd" / "kitting.xsd", 'minOccurs="0"', 'minOccurs="1"')
    code, output = kdsl("check", cell, "--format", "json")
    assert code == 1
    items = json.loads(output[output.index("[") :])
    stale = [d for d in items if d["code"] == "KD302"]
    assert len(stale) == 1 and stale[0]["file"].endswith("generated/xsd/kitting.xsd") and stale[0]["line"] > 1


def test_windows_line_endings_are_named_as_such(cell: Path) -> None:
    path = cell / "generated" / "pddl" / "domain.pddl"
    path.write_bytes(path.read_bytes().replace(b"\n", b"\r\n"))
    code, output = kdsl("check", cell)
    assert code == 1, output
    assert re.search(r"error\[KD302\]: \S*generated/pddl/domain\.pddl has Windows line endings \(CRLF\)", output), output
    assert ".gitattributes" in output


def test_a_long_line_is_cut_in_the_diff(cell: Path) -> None:
    path = cell / "generated" / "crcl" / "commands.csv"
    edit(path, "take-kittray,1,", "take-kittray,1," + "x" * 5000)
    code, output = kdsl("check", cell)
    assert code == 1, output
    assert "x" * 150 in output and "x" * 1000 not in output
