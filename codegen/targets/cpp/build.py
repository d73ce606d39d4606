"""Compiling C++ with g++ in a temporary folder, with a time limit, cached by content hash.

`cpp_build(sources, flags, output)` is the one build routine: the generated model's library and
robot program (`build_library`, `build_program`) and the simulator's native kernel
(sim/native) go through it. The model's flags fix the arithmetic (docs/arithmetic.md): no fused
multiply-add, and no built-in math functions, so every libm call happens at run time in the same
glibc that Python's math uses.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from codegen import ir
from codegen.targets import GeneratedFile
from codegen.targets.cpp import FLAGS, WARNINGS, model_files, render

__all__ = [
    "COMPILER",
    "FLAGS",
    "WARNINGS",
    "Build",
    "CompileError",
    "CompilerMissing",
    "build_library",
    "build_program",
    "cpp_build",
    "run_compiler",
]

COMPILER = os.environ.get("DD_CXX", "g++")
TIME_LIMIT = 120.0  # seconds for one g++ run


class CompileError(Exception):
    """g++ failed or took too long; the message carries its output."""


class CompilerMissing(CompileError):
    """There is no compiler of that name."""


@dataclass(frozen=True)
class Build:
    path: Path  # the library or executable
    seconds: float  # compile time (0.0 when it came from the cache)


def _cache_dir() -> Path:
    base = os.environ.get("DD_CODEGEN_CACHE")
    path = Path(base) if base else Path(tempfile.gettempdir()) / f"dd-designer-{os.getuid()}"
    return path / "cpp"


def run_compiler(
    args: list[str], cwd: Path, timeout: float = TIME_LIMIT, compiler: str | None = None
) -> float:
    """Runs g++ (`compiler`, else COMPILER) in `cwd`; returns the seconds it took or raises CompileError."""
    compiler = compiler or COMPILER
    start = time.perf_counter()
    try:
        proc = subprocess.run(
            [compiler, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, check=False
        )
    except subprocess.TimeoutExpired as exc:
        raise CompileError(f"{compiler} took longer than {timeout:.0f} s") from exc
    except FileNotFoundError as exc:
        raise CompilerMissing(f"no C++ compiler: {compiler!r} not found") from exc
    if proc.returncode != 0:
        raise CompileError(f"{compiler} {' '.join(args)} failed:\n{proc.stdout}{proc.stderr}"[:20000])
    return time.perf_counter() - start


def cpp_build(
    sources: Mapping[str, str | bytes],
    flags: Sequence[str],
    output: str,
    *,
    units: Sequence[str] | None = None,
    cache: Path | None = None,
    compiler: str | None = None,
) -> Build:
    """Compiles the files `sources` (name -> text) into `output`, once: the result is cached under
    `cache` (DD_CODEGEN_CACHE/cpp by default) by the hash of the compiler, flags and contents.

    The translation units are `units`, by default every `.cpp` among the sources."""
    compiler = compiler or COMPILER
    units = [n for n in sources if n.endswith(".cpp")] if units is None else list(units)
    h = hashlib.sha256("\0".join([compiler, *flags, *units, output]).encode())
    for name in sorted(sources):
        content = sources[name]
        h.update(name.encode() + b"\0" + (content.encode() if isinstance(content, str) else content) + b"\0")
    final = (cache or _cache_dir()) / h.hexdigest()[:24] / output
    if final.exists():
        return Build(final, 0.0)
    with tempfile.TemporaryDirectory(prefix="dd-cpp-") as tmp:
        folder = Path(tmp)
        for name, content in sources.items():
            if isinstance(content, str):
                (folder / name).write_text(content)
            else:
                (folder / name).write_bytes(content)
        seconds = run_compiler([*flags, *units, "-o", output], folder, compiler=compiler)
        final.parent.mkdir(parents=True, exist_ok=True)
        part = final.with_suffix(final.suffix + f".{os.getpid()}.part")
        shutil.copy2(folder / output, part)
        part.replace(final)  # atomic: concurrent builds of the same key agree
    return Build(final, seconds)


def _generated(files: list[GeneratedFile]) -> dict[str, str]:
    return {f.path: f.content for f in files}


def build_library(program: ir.Program) -> Build:
    """The model's C ABI as a shared library (`ddc_*` functions, see <model>_capi.cpp).

    The sources compile as one translation unit (the headers are parsed once: half the time)."""
    files = model_files(program)
    unity = "".join(f'#include "{f.path}"\n' for f in files if f.path.endswith(".cpp"))
    sources = {**_generated(files), "_library.cpp": unity}
    return cpp_build(sources, [*FLAGS, *WARNINGS, "-shared", "-fPIC"], "libmodel.so", units=["_library.cpp"])


def build_program(program: ir.Program) -> Build:
    """The robot's main program (main.cpp, the model and the simulator platform)."""
    from codegen.targets import protocol

    files = render(program) + [f for f in protocol.render(program) if f.path.endswith(".hpp")]
    units = [f.path for f in files if f.path.endswith(".cpp") and not f.path.endswith("_capi.cpp")]
    return cpp_build(_generated(files), [*FLAGS, *WARNINGS], "robot", units=units)
