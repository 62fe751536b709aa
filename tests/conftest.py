"""Shared test fixtures: repository paths, the golden-file flag and the service gates.

Tests that need Java, PostgreSQL or MariaDB skip with a clear reason on a developer's
machine without the service; in CI (``CI=true``) a missing service is a failure.
"""

from __future__ import annotations

import os
import shutil
import socket
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"
KITTING = MODELS / "kitting"
REFERENCE = ROOT.parent / "shared" / "reference"
NIST_2013 = REFERENCE / "el-robotics-core" / "2013-07_4c474353"
IN_CI = os.environ.get("CI", "").lower() in ("1", "true", "yes")

KITS = ("a2b1c1", "a2b2c1", "a2b3c3d1e1", "a2b3c5", "a4b3c2d1", "a4b3c3", "a4b4c2")

POSTGRES_URL = os.environ.get("KDSL_TEST_POSTGRES", "postgresql+psycopg://postgres@127.0.0.1:5432/test")
MYSQL_URL = os.environ.get("KDSL_TEST_MYSQL", "mysql+pymysql://root@127.0.0.1:3306/test")


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--update-golden", action="store_true", help="rewrite golden files from the current output")


@pytest.fixture
def update_golden(request: pytest.FixtureRequest) -> bool:
    return bool(request.config.getoption("--update-golden"))


def golden(path: Path, actual: str, update: bool) -> None:
    """Compare ``actual`` with the golden file, or rewrite it under ``--update-golden``."""
    if update or not path.exists():
        if not update and IN_CI:
            pytest.fail(f"golden file {path.relative_to(ROOT)} is missing; run pytest --update-golden")
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(actual, encoding="utf-8")
        return
    expected = path.read_text(encoding="utf-8")
    assert actual == expected, f"output differs from {path.relative_to(ROOT)} (pytest --update-golden rewrites it)"


def _unavailable(what: str, reason: str) -> None:
    if IN_CI:
        pytest.fail(f"{what} is required in CI but {reason}")
    pytest.skip(f"{what} is not available: {reason}")


def _port_open(host: str, port: int) -> bool:
    try:
        with socket.create_connection((host, port), timeout=2):
            return True
    except OSError:
        return False


@pytest.fixture(scope="session")
def java() -> str:
    exe = shutil.which("java")
    if exe is None:
        _unavailable("Java", "no 'java' on PATH")
    return exe


@pytest.fixture(scope="session")
def reference() -> Path:
    if not REFERENCE.is_dir():
        _unavailable("NIST reference data", f"{REFERENCE} is missing")
    return REFERENCE


@pytest.fixture(scope="session")
def postgres_url() -> str:
    if not _port_open("127.0.0.1", 5432):
        _unavailable("PostgreSQL", "nothing listens on 127.0.0.1:5432")
    return POSTGRES_URL


@pytest.fixture(scope="session")
def mysql_url() -> str:
    if not _port_open("127.0.0.1", 3306):
        _unavailable("MariaDB", "nothing listens on 127.0.0.1:3306")
    return MYSQL_URL
