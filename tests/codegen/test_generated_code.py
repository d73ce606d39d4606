"""The generated code itself is checked as hand-written code is: the golden Python passes ruff and
`mypy --strict`, the golden C++ compiles with -Wall -Wextra -Wpedantic -Werror (as
openapi-python-client's end-to-end tests type-check the client they generate)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from codegen.targets.cpp import FLAGS
from tests.golden.regen import COMMAND, HERE, MODELS

REPO = Path(__file__).resolve().parents[2]
GXX = shutil.which("g++")

# The printer's choices, kept on purpose: every compound expression in parentheses, so precedence
# never depends on where it is pasted (UP034); clamps spelled `hi if hi < x else x`, the one
# comparison order the C++ target and the NaN rule of docs/arithmetic.md use (SIM300);
# __slots__ in trace order, the order of MONITOR (RUF023).
GENERATOR_STYLE = ["UP034", "SIM300", "RUF023"]


def _python_folders() -> list[Path]:
    return [HERE / name / "python" for name in MODELS if (HERE / name / "python").is_dir()]


def test_the_golden_python_passes_ruff():
    files = [str(p) for folder in _python_folders() for p in sorted(folder.glob("*.py"))]
    assert files, "no golden Python files"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "ruff",
            "check",
            "--no-cache",
            "--extend-ignore",
            ",".join(GENERATOR_STYLE),
            *files,
        ],
        cwd=REPO,
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, (
        f"ruff on the golden Python (fix the templates, then `{COMMAND}`):\n{proc.stdout}"
    )


@pytest.mark.slow
@pytest.mark.parametrize("name", MODELS)
def test_the_golden_python_passes_mypy_strict(name, tmp_path):
    pytest.importorskip("mypy", reason="mypy is in the test extra")
    folder = HERE / name / "python"
    # As a package, the way load_controller imports it (platform_ext comes in as `from . import`).
    package = tmp_path / name
    shutil.copytree(folder, package)
    (package / "__init__.py").write_text("")
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "mypy",
            "--strict",
            "--no-incremental",
            "--cache-dir",
            str(tmp_path / "cache"),
            "-p",
            name,
        ],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, f"mypy --strict on tests/golden/{name}/python:\n{proc.stdout}{proc.stderr}"


@pytest.mark.slow
@pytest.mark.skipif(GXX is None, reason="no g++")
@pytest.mark.parametrize("name", MODELS)
def test_the_golden_cpp_compiles_with_pedantic_warnings_as_errors(name, tmp_path):
    for target in ("cpp", "protocol"):
        for path in (HERE / name / target).iterdir():
            shutil.copy(path, tmp_path / path.name)
    units = sorted(p.name for p in tmp_path.glob("*.cpp"))
    assert units, f"no golden C++ of {name}"
    warnings = ["-Wall", "-Wextra", "-Wpedantic", "-Werror"]
    proc = subprocess.run(
        [GXX, *FLAGS, *warnings, "-fsyntax-only", *units],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr[:20000]
