"""The catalogue of bad inputs (tests/data/bad/): each gives its findings at the right place.

Every case runs through the real command line (typer's CliRunner, in-process, from the
repository root so that paths in the output are stable); the rendered output is a golden
file (``pytest --update-golden`` rewrites them). A few cases also go through a fresh
``python -m kdsl`` process, as a user runs it. Cases too big or too random to commit (a 5 MB
model, binary junk) are made here in ``tmp_path``.
"""

from __future__ import annotations

import json
import random
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from kdsl.cli import app
from tests.conftest import KITTING, ROOT, golden

BAD = ROOT / "tests" / "data" / "bad"
CASES: dict[str, dict] = yaml.safe_load((BAD / "cases.yaml").read_text(encoding="utf-8"))
FINDING = re.compile(r"^(KD\d{3}) (\S+):(\d+):(\d+)( warning)?$")
LOCATION = re.compile(r"^(\S+):(\d+):(\d+): (error|warning)\[(KD\d{3})\]: ", re.MULTILINE)


def kdsl(*args: str) -> tuple[int, str, str]:
    """Run the kdsl command line in-process from the repository root."""
    result = CliRunner().invoke(app, list(args))
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"kdsl {' '.join(args)} raised {result.exception!r}") from result.exception
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture(autouse=True)
def _at_root(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)


def expected(case: str) -> list[tuple[str, str, int, int, str]]:
    out = []
    for entry in CASES[case]["expect"]:
        m = FINDING.match(entry)
        assert m, f"cases.yaml: {case}: cannot read {entry!r}"
        code, file, line, col, warn = m.groups()
        out.append((code, f"tests/data/bad/{case}/{file}", int(line), int(col), "warning" if warn else "error"))
    return out


def test_catalogue_is_complete() -> None:
    folders = {p.name for p in BAD.iterdir() if p.is_dir()}
    assert folders == set(CASES), f"folders without a case: {folders - set(CASES)}; cases without a folder: {set(CASES) - folders}"
    assert len(CASES) >= 40
    codes = {FINDING.match(e).group(1) for c in CASES.values() for e in c["expect"]}
    # every syntax and semantic code the rules can give has a case
    wanted = {f"KD{n:03d}" for n in (1, 2, 3, 4, 6, 7, 8, 9, 10, 13)} | {f"KD{n}" for n in range(101, 125)}
    assert wanted <= codes, f"codes without a case: {sorted(wanted - codes)}"


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input(case: str, update_golden: bool) -> None:
    status, stdout, stderr = kdsl("check", f"tests/data/bad/{case}")
    assert status == 1, stderr
    assert "Traceback" not in stdout + stderr
    found = {(f, int(ln), int(col), sev, code) for f, ln, col, sev, code in LOCATION.findall(stderr)}
    for code, file, line, col, severity in expected(case):
        assert (file, line, col, severity, code) in found, f"{code} {severity} at {file}:{line}:{col} not in:\n{stderr}"
    golden(BAD / case / "expected.txt", stderr, update_golden)


@pytest.mark.parametrize("case", ["world-value-kind", "syntax-missing-paren", "several-files"])
def test_json_format(case: str) -> None:
    status, stdout, stderr = kdsl("check", "--format", "json", f"tests/data/bad/{case}")
    assert status == 1
    assert stderr == ""
    items = json.loads(stdout)
    got = [(d["code"], d["file"], d["line"], d["column"], d["severity"]) for d in items]
    assert got == sorted(got, key=lambda g: (g[1], g[2], g[3], g[0])), "findings come sorted by place"
    assert set(got) == set(expected(case))
    for d in items:
        assert set(d) == {"code", "severity", "message", "file", "line", "column", "end_line", "end_column", "hint"}
        assert d["end_line"] >= d["line"] and d["message"]


def test_several_errors_in_one_run() -> None:
    """One run reports the errors of every file, syntax and semantic alike."""
    status, _, stderr = kdsl("check", "tests/data/bad/several-files")
    assert status == 1
    files = {f for f, *_ in LOCATION.findall(stderr)}
    assert files == {f"tests/data/bad/several-files/{n}" for n in ("model.kdsl", "objects.kdsl", "actions.kdsl")}
    assert stderr.rstrip().endswith("4 errors")
    status, _, stderr = kdsl("check", "tests/data/bad/syntax-errors-in-two-files")
    assert status == 1 and len(LOCATION.findall(stderr)) == 2


def test_nonexistent_model_is_a_usage_error() -> None:
    status, _, stderr = kdsl("check", "tests/data/bad/no-such-case")
    assert status == 2
    assert "error[KD005]" in stderr and "does not exist" in stderr
    status, _, stderr = kdsl("check", str(BAD))  # a folder without model.kdsl
    assert status == 2 and "error[KD013]" in stderr
    status, _, stderr = kdsl("check", "--format", "xml", "tests/data/bad/empty-file")
    assert status == 2  # click's usage error


@pytest.mark.parametrize("case", ["binary-import", "deep-nesting", "syntax-tabs"])
def test_console_script(case: str) -> None:
    """The same through a real process: exit status, output, and no traceback."""
    proc = subprocess.run(
        [sys.executable, "-m", "kdsl", "check", f"tests/data/bad/{case}"],
        cwd=ROOT, capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 1, proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    assert proc.stderr == (BAD / case / "expected.txt").read_text(encoding="utf-8")


def _big_model(path: Path, last_line: str) -> int:
    """A valid model of just over 5 MB (realistic: long documentation), then ``last_line``."""
    words = "kit tray part gripper robot table location pose shape volume sku vacuum cup".split()
    rng = random.Random(5)
    parts = [
        'ontology Big "A model of five megabytes."\n',
        "class Thing abstract\n    Next: Thing [0..1]\n    Weight: decimal\n",
    ]
    size, n = sum(map(len, parts)), 0
    while size < 5_000_000:
        doc = " ".join(rng.choice(words) for _ in range(150))
        block = f'class Thing{n} is Thing "{doc}."\n    Serial{n}: NMTOKEN [0..1] "The serial number."\n'
        parts.append(block)
        size += len(block)
        n += 1
    parts.append(last_line + "\n")
    path.write_text("".join(parts), encoding="utf-8")
    return sum(p.count("\n") for p in parts)


@pytest.mark.parametrize(
    "last_line, code, column",
    [("    Broken: Nothing", "KD101", 13), ("class Broken is", "KD002", 16)],
    ids=["semantic", "syntax"],
)
def test_five_megabyte_model(tmp_path: Path, last_line: str, code: str, column: int) -> None:
    model = tmp_path / "model.kdsl"
    lines = _big_model(model, last_line)
    assert model.stat().st_size > 5_000_000
    status, _, stderr = kdsl("check", str(model))
    assert status == 1
    assert f"{model}:{lines}:{column}: error[{code}]" in stderr.splitlines()[0]
    assert f"{lines} | {last_line}" in stderr
    assert len(LOCATION.findall(stderr)) == 1


@pytest.mark.parametrize("seed", range(4))
def test_binary_junk(tmp_path: Path, seed: int) -> None:
    rng = random.Random(seed)
    data = bytes(rng.randrange(256) for _ in range(4096))
    if seed % 2:  # junk without NUL bytes: caught as not UTF-8
        data = data.replace(b"\x00", b"\x01")
    (tmp_path / "model.kdsl").write_bytes(data)
    status, stdout, stderr = kdsl("check", str(tmp_path))
    assert status == 1
    assert "error[KD006]" in stderr and "Traceback" not in stdout + stderr
    assert not any(0 < ord(c) < 32 and c != "\n" for c in stderr), "no control characters reach the terminal"


def _mutants(text: str, rng: random.Random, n: int) -> list[str]:
    pieces = ["(", ")", "[", "]", ":", ",", '"', "\n", "    ", "\t", "not ", "is ", "-", "#", "0", "..", "\\"]
    out = []
    for _ in range(n):
        t = text
        for _ in range(rng.randrange(1, 4)):
            i = rng.randrange(len(t) + 1)
            op = rng.randrange(3)
            if op == 0:
                t = t[:i] + rng.choice(pieces) + t[i:]
            elif op == 1:
                t = t[:i] + t[i + rng.randrange(1, 12):]
            else:
                j = rng.randrange(len(t) + 1)
                t = t[:i] + t[j : j + rng.randrange(1, 40)] + t[i:]
        out.append(t)
    return out


def test_an_imported_symlink_loop_is_kd005_at_the_import(tmp_path: Path) -> None:
    """A symbolic link that leads back to itself cannot be read: KD005 at the import, exit 2."""
    (tmp_path / "model.kdsl").write_text('import "loop.kdsl"\nclass Thing\n', encoding="utf-8")
    (tmp_path / "loop.kdsl").symlink_to("loop.kdsl")
    status, _, stderr = kdsl("check", str(tmp_path))
    assert status == 2, stderr
    assert "internal error" not in stderr
    assert LOCATION.findall(stderr) == [(f"{tmp_path}/model.kdsl", "1", "8", "error", "KD005")]
    assert f"cannot read {tmp_path}/loop.kdsl: a symbolic link in a loop" in stderr


@pytest.mark.parametrize("where", ["model file", "model folder entry", "two links"])
def test_a_symlink_loop_as_the_model_is_kd005(tmp_path: Path, where: str) -> None:
    if where == "model file":
        target = tmp_path / "loop.kdsl"
        target.symlink_to("loop.kdsl")
        shown = target
    elif where == "model folder entry":
        (tmp_path / "model.kdsl").symlink_to("model.kdsl")
        target, shown = tmp_path, tmp_path / "model.kdsl"
    else:
        (tmp_path / "a.kdsl").symlink_to("b.kdsl")
        (tmp_path / "b.kdsl").symlink_to("a.kdsl")
        target = shown = tmp_path / "a.kdsl"
    status, _, stderr = kdsl("check", str(target))
    assert status == 2, stderr
    assert "internal error" not in stderr
    assert f"error[KD005]: cannot read {shown}: a symbolic link in a loop" in stderr


def test_mutated_models_never_crash(tmp_path: Path) -> None:
    """Random edits of the catalogue and of the kitting model's files: diagnostics, never an exception."""
    from kdsl.check import check_model
    from kdsl.frontend.loader import load_model

    rng = random.Random(2013)
    sources = [p for p in sorted(BAD.glob("*/*.kdsl")) if p.stat().st_size < 20_000]
    sources = [p for p in sources if p.read_bytes().isascii()]
    sources += [p for p in (KITTING / "actions.kdsl", KITTING / "relations.kdsl") if p.is_file()]
    for src in sources:
        for i, text in enumerate(_mutants(src.read_text(encoding="utf-8"), rng, 3)):
            model = tmp_path / f"{src.parent.name}-{src.stem}-{i}.kdsl"
            model.write_text(text, encoding="utf-8")
            loaded = load_model(model)
            if loaded.model is not None and not loaded.diagnostics.has_errors:
                check_model(loaded.model, loaded.diagnostics, loaded.sources)
            for d in loaded.diagnostics:
                assert d.span is None or d.span.line >= 1


def test_every_code_is_documented() -> None:
    from kdsl.diagnostics import CODES

    text = (ROOT / "docs" / "diagnostics.md").read_text(encoding="utf-8")
    documented = set(re.findall(r"\bKD\d{3}\b", text))
    for lo, hi in re.findall(r"\bKD(\d{3})–KD(\d{3})\b", text):  # a range such as KD601–KD608
        documented |= {f"KD{n:03d}" for n in range(int(lo), int(hi) + 1)}
    assert set(CODES) <= documented, f"codes missing from docs/diagnostics.md: {sorted(set(CODES) - documented)}"


def test_kitting_model_has_no_errors() -> None:
    from kdsl.check import check_model
    from kdsl.frontend.loader import load_model

    if not (KITTING / "model.kdsl").is_file():
        pytest.skip("the kitting model is not there yet")
    loaded = load_model(KITTING)
    assert loaded.model is not None
    if not loaded.diagnostics.has_errors:
        check_model(loaded.model, loaded.diagnostics, loaded.sources)
    errors = [f"{d.span}: {d.code} {d.message}" for d in loaded.diagnostics if d.is_error]
    assert not errors, "\n".join(errors)
