"""Compiling generated C++ with g++ in a temporary folder, with a time limit.

`build_library(program)` gives a shared library of the model's C ABI (cached by content, so a
model compiles once per process and machine); `build_program(program)` the robot's main program.
The flags fix the arithmetic (docs/arithmetic.md): no fused multiply-add, and no built-in math
functions, so every libm call happens at run time in the same glibc that Python's math uses.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from codegen import ir
from codegen.targets import GeneratedFile
from codegen.targets.cpp import FLAGS, WARNINGS, model_files, render

COMPILER = os.environ.get("DD_CXX", "g++")
TIME_LIMIT = 120.0  # seconds for one g++ run


class CompileError(Exception):
    """g++ failed or took too long; the message carries its output."""


@dataclass(frozen=True)
class Build:
    path: Path  # the library or executable
    seconds: float  # compile time (0.0 when it came from the cache)


def _cache_dir() -> Path:
    base = os.environ.get("DD_CODEGEN_CACHE")
    path = Path(base) if base else Path(tempfile.gettempdir()) / f"dd-designer-{os.getuid()}"
    path = path / "cpp"
    path.mkdir(parents=True, exist_ok=True)
    return path


def _digest(files: list[GeneratedFile], flags: list[str]) -> str:
    h = hashlib.sha256(" ".join([COMPILER, *flags]).encode())
    for f in sorted(files, key=lambda f: f.path):
        h.update(f.path.encode() + b"\0" + f.content.encode() + b"\0")
    return h.hexdigest()[:24]


def run_compiler(args: list[str], cwd: Path, timeout: float = TIME_LIMIT) -> float:
    """Runs g++ in `cwd`; returns the seconds it took or raises CompileError."""
    import time

    start = time.perf_counter()
    try:
        proc = subprocess.run(
            [COMPILER, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, check=False
        )
    except subprocess.TimeoutExpired as exc:
        raise CompileError(f"{COMPILER} took longer than {timeout:.0f} s") from exc
    except FileNotFoundError as exc:
        raise CompileError(f"no C++ compiler: {COMPILER!r} not found") from exc
    if proc.returncode != 0:
        raise CompileError(f"{COMPILER} {' '.join(args)} failed:\n{proc.stdout}{proc.stderr}"[:20000])
    return time.perf_counter() - start


def _build(files: list[GeneratedFile], sources: list[str], output: str, extra: list[str]) -> Build:
    flags = [*FLAGS, *WARNINGS, *extra]
    key = _digest(files, [*flags, *sources, output])
    final = _cache_dir() / key / output
    if final.exists():
        return Build(final, 0.0)
    with tempfile.TemporaryDirectory(prefix="dd-cpp-") as tmp:
        folder = Path(tmp)
        for f in files:
            (folder / f.path).write_text(f.content)
        seconds = run_compiler([*flags, *sources, "-o", output], folder)
        final.parent.mkdir(parents=True, exist_ok=True)
        part = final.with_suffix(final.suffix + f".{os.getpid()}.part")
        shutil.copy2(folder / output, part)
        part.replace(final)  # atomic: concurrent builds of the same key agree
    return Build(final, seconds)


def build_library(program: ir.Program) -> Build:
    """The model's C ABI as a shared library (`ddc_*` functions, see <model>_capi.cpp).

    The sources compile as one translation unit (the headers are parsed once: half the time)."""
    files = model_files(program)
    unity = "".join(f'#include "{f.path}"\n' for f in files if f.path.endswith(".cpp"))
    files.append(GeneratedFile("_library.cpp", unity))
    return _build(files, ["_library.cpp"], "libmodel.so", ["-shared", "-fPIC"])


def build_program(program: ir.Program) -> Build:
    """The robot's main program (main.cpp, the model and the simulator platform)."""
    from codegen.targets import protocol

    files = render(program) + [f for f in protocol.render(program) if f.path.endswith(".hpp")]
    sources = [f.path for f in files if f.path.endswith(".cpp") and not f.path.endswith("_capi.cpp")]
    return _build(files, sources, "robot", [])
