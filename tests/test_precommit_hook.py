"""The pre-commit hook kdsl provides (.pre-commit-hooks.yaml): which commits it checks.

pre-commit runs a hook when a staged path, relative to the repository root with '/' between
folders, matches its ``files`` pattern by ``re.search`` (and not its ``exclude``); the test
applies the pattern the same way.
"""

from __future__ import annotations

import re

import pytest
import yaml

from tests.conftest import ROOT

HOOKS = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text(encoding="utf-8"))
(CHECK,) = [h for h in HOOKS if h["id"] == "kdsl-check"]


def _runs_for(path: str) -> bool:
    files = re.compile(CHECK.get("files", ""))
    exclude = re.compile(CHECK.get("exclude", "^$"))
    return bool(files.search(path)) and not exclude.search(path)


@pytest.mark.parametrize(
    "path",
    [
        "model.kdsl",  # a model at the repository root
        "model.yaml",
        "model.yml",
        "objects.kdsl",
        "generated/manifest.json",  # and its generated output, also at the root
        "generated/owl/kitting.owl",
        "generated/sql/mysql/schema.sql",
        "models/kitting/model.kdsl",  # a model in a folder of its own
        "models/kitting/scenarios/a2b1c1.kdsl",
        "models/cell/model.yml",
        "models/kitting/generated/crcl/commands.csv",
        "models/kitting/generated/manifest.json",
    ],
)
def test_the_hook_runs_for_model_files_and_generated_output(path: str) -> None:
    assert _runs_for(path)


@pytest.mark.parametrize(
    "path",
    [
        "README.md",
        "docs/generated.md",
        "src/generated.py",
        "regenerated/x.csv",
        "models/kitting/regenerated/x.csv",
        "models/kitting/notes.txt",
        "kdsl.py",
        "models/kitting/model.kdsl.orig",
        "generated",  # a file called generated, not the folder
    ],
)
def test_the_hook_skips_other_files(path: str) -> None:
    assert not _runs_for(path)


def test_the_hook_runs_kdsl_check_once_on_the_model() -> None:
    assert CHECK["entry"] == "kdsl check"
    assert CHECK["pass_filenames"] is False and CHECK["require_serial"] is True
