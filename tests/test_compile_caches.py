"""What kdsl compiles once and keeps in its cache folder (the parser's LALR tables, the compiled
templates): used when sound, made again otherwise, never an error."""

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


RENDER = (
    "from kdsl.emit.base import environment\n"
    "print(environment(False).get_template('pddl/domain.pddl.j2').filename)\n"
)


def render_in_new_process(cache: Path) -> subprocess.CompletedProcess:
    env = dict(os.environ, KDSL_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-c", RENDER], env=env, capture_output=True, text=True, check=True)


def test_damaged_compiled_templates_are_compiled_again(tmp_path: Path) -> None:
    render_in_new_process(tmp_path)
    compiled = list((tmp_path / "jinja").rglob("*.cache"))
    assert compiled
    for path in compiled:
        path.write_bytes(path.read_bytes()[:20])  # cut short inside Jinja's header
    assert render_in_new_process(tmp_path).stderr == ""
    assert all(path.stat().st_size > 100 for path in compiled)  # written again, whole


def test_the_same_build_with_and_without_compiled_templates(tmp_path: Path) -> None:
    """Output from templates loaded from the cache is the output of templates compiled anew."""
    code = (
        "import hashlib, sys\n"
        "from pathlib import Path\n"
        "from kdsl.build import compile_model\n"
        "r = compile_model(Path(sys.argv[1]))\n"
        "print(hashlib.sha256(repr(sorted(r.files.items())).encode()).hexdigest())\n"
    )
    env = dict(os.environ, KDSL_CACHE_DIR=str(tmp_path), PYTHONPATH=str(ROOT))
    model = str(ROOT / "models" / "kitting")
    digests = {subprocess.run([sys.executable, "-c", code, model], env=env, capture_output=True, text=True, check=True).stdout for _ in range(2)}
    assert len(digests) == 1 and list((tmp_path / "jinja").rglob("*.cache"))
