"""The parser's compiled tables, kept in kdsl's cache folder: used when sound, rebuilt otherwise."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT

PARSE = (
    "from kdsl.syntax.parser import parse_text\n"
    "tree, error = parse_text('class A\\n    x: decimal\\n', 'm.kdsl')\n"
    "assert error is None and tree is not None\n"
)


def parse_in_new_process(cache: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, KDSL_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-c", PARSE], env=env, capture_output=True, text=True, check=True)


def test_the_tables_are_written_once_and_then_read(tmp_path: Path) -> None:
    parse_in_new_process(tmp_path)
    (tables,) = (tmp_path / "lark").glob("kdsl-*.tables")
    written = tables.stat().st_mtime_ns
    parse_in_new_process(tmp_path)
    assert tables.stat().st_mtime_ns == written


def test_damaged_tables_are_rebuilt_silently(tmp_path: Path) -> None:
    parse_in_new_process(tmp_path)
    (tables,) = (tmp_path / "lark").glob("kdsl-*.tables")
    tables.write_bytes(tables.read_bytes()[:100])  # cut short, as by a crash while writing
    assert parse_in_new_process(tmp_path).stderr == ""
    assert tables.stat().st_size > 10_000  # written again, whole
    rebuilt = tables.stat().st_mtime_ns
    parse_in_new_process(tmp_path)
    assert tables.stat().st_mtime_ns == rebuilt  # and read from then on


def test_a_cache_folder_that_cannot_be_made_is_no_error(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder", encoding="utf-8")
    assert parse_in_new_process(blocker).stderr == ""
