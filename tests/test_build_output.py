"""The build's output folder: replaced atomically, and never at the cost of files that are not kdsl's."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from kdsl.build import MANIFEST
from tests.conftest import ROOT

CELL = ROOT / "tests" / "data" / "pddl" / "cell"


def kdsl(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kdsl", *args], cwd=cwd, capture_output=True, text=True)


@pytest.fixture
def model(tmp_path: Path) -> Path:
    dest = tmp_path / "cell"
    shutil.copytree(CELL, dest, ignore=shutil.ignore_patterns("generated"))
    return dest


def model_files(folder: Path) -> dict[str, bytes]:
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in folder.rglob("*.kdsl")}


def test_out_equal_to_the_model_folder_is_refused_and_the_model_kept(model: Path) -> None:
    before = model_files(model)
    run = kdsl("build", str(model), "--out", str(model), cwd=model.parent)
    assert run.returncode == 2, run.stderr
    assert "holds the model file" in run.stderr and "Traceback" not in run.stderr
    assert model_files(model) == before


def test_out_inside_the_model_that_holds_model_files_is_refused(model: Path) -> None:
    sub = model / "parts"
    sub.mkdir()
    (sub / "more.kdsl").write_text("# nothing yet\n")
    (model / "model.kdsl").write_text((model / "model.kdsl").read_text() + '\nimport "parts/more.kdsl"\n')
    run = kdsl("build", str(model), "--out", str(sub), cwd=model.parent)
    assert run.returncode == 2, run.stderr
    assert (sub / "more.kdsl").read_text() == "# nothing yet\n"


def test_a_foreign_non_empty_folder_is_refused(model: Path, tmp_path: Path) -> None:
    precious = tmp_path / "precious"
    precious.mkdir()
    (precious / "notes.txt").write_text("keep me")
    run = kdsl("build", str(model), "--out", str(precious), cwd=tmp_path)
    assert run.returncode == 2
    assert "was not written by kdsl" in run.stderr
    assert (precious / "notes.txt").read_text() == "keep me"


def test_a_file_as_out_is_refused(model: Path, tmp_path: Path) -> None:
    target = tmp_path / "out.txt"
    target.write_text("keep me")
    run = kdsl("build", str(model), "--out", str(target), cwd=tmp_path)
    assert run.returncode == 2
    assert target.read_text() == "keep me"


def test_a_previous_build_is_replaced_and_stale_files_go(model: Path, tmp_path: Path) -> None:
    out = tmp_path / "gen"
    assert kdsl("build", str(model), "--out", str(out), cwd=tmp_path).returncode == 0
    assert (out / MANIFEST).is_file()
    (out / "pddl" / "stale.pddl").write_text("(old)")
    assert kdsl("build", str(model), "--out", str(out), cwd=tmp_path).returncode == 0
    assert not (out / "pddl" / "stale.pddl").exists()
    assert (out / "pddl" / "domain.pddl").is_file()


def test_a_failed_build_leaves_the_previous_output_untouched(model: Path, tmp_path: Path) -> None:
    out = tmp_path / "gen"
    assert kdsl("build", str(model), "--out", str(out), cwd=tmp_path).returncode == 0
    before = {p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    entry = model / "model.kdsl"
    entry.write_text(entry.read_text() + "\naction broken(x: NoSuchClass)\n    effects\n        nothing(x)\n")
    run = kdsl("build", str(model), "--out", str(out), cwd=tmp_path)
    assert run.returncode == 1
    after = {p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert after == before
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".gen.")], "temporary folders left behind"
