"""Support for the consistency tests: the kdsl command line in-process, built copies of the
kitting model, and a cache folder of the tests' own.

Every test works on its own copy of ``models/kitting`` in ``tmp_path``, built by ``kdsl build``
(the committed ``models/kitting/generated/`` is never used or touched). The readers' cache
lives in a folder of the test session, so the tests neither read nor fill the user's cache.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from kdsl.cli import app
from tests.conftest import KITTING


def kdsl(*args: str) -> tuple[int, str]:
    """Run the kdsl command line in-process; (exit code, stdout and stderr together)."""
    result = CliRunner().invoke(app, [str(a) for a in args])
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"kdsl {' '.join(map(str, args))} raised {result.exception!r}") from result.exception
    return result.exit_code, result.output


@pytest.fixture(scope="session")
def check_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("kdsl-cache")


@pytest.fixture(autouse=True)
def _own_cache(check_cache: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("KDSL_CACHE_DIR", str(check_cache))
    monkeypatch.delenv("KDSL_NO_CACHE", raising=False)


@pytest.fixture(scope="session")
def built_kitting(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of models/kitting with a fresh ``generated/`` (do not modify: copy it)."""
    root = tmp_path_factory.mktemp("built") / "kitting"
    shutil.copytree(KITTING, root, ignore=shutil.ignore_patterns("generated", ".*"))
    code, output = kdsl("build", root)
    assert code == 0, output
    return root


@pytest.fixture
def cell(built_kitting: Path, tmp_path: Path) -> Path:
    """This test's own built copy of the kitting model."""
    dest = tmp_path / "kitting"
    shutil.copytree(built_kitting, dest)
    return dest


def edit(path: Path, old: str, new: str, count: int = 1) -> None:
    text = path.read_text(encoding="utf-8")
    assert old in text, f"{old!r} is not in {path}"
    path.write_text(text.replace(old, new, count), encoding="utf-8")
