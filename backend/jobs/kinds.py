"""The job functions, one per kind. `run_job(spec, progress)` is what every executor runs.

They call the compiler and the simulator and nothing of the service: no database, no app state,
so that a Dask worker on another machine runs them as they are. What they make comes back as a
`JobOutcome` (a JSON result and files); the service stores it. Each kind imports the compiler or
the simulator when it runs, so that the service, which imports this module, starts without them.
"""

from __future__ import annotations

import json
import mimetypes
import tempfile
from pathlib import Path
from typing import Any

from backend.jobs.spec import JobFailed, JobFile, JobOutcome, JobSpec, Progress


def run_job(spec: JobSpec, progress: Progress) -> JobOutcome:
    """Run one job to its outcome; raises JobFailed with the reason the user sees."""
    run = KIND_FUNCTIONS.get(spec.kind)
    if run is None:
        raise JobFailed(f"unknown job kind {spec.kind!r}")
    progress(0.0, f"{spec.kind} started")
    outcome = run(spec, progress)
    progress(1.0, f"{spec.kind} done")
    return outcome


def _json_file(name: str, value: Any) -> JobFile:
    text = json.dumps(value, indent=2, sort_keys=True, ensure_ascii=False, default=str)
    return JobFile(name, (text + "\n").encode(), "application/json")


def _checked(document: dict[str, Any], revision_hash: str, progress: Progress, base: float = 0.0):
    """The checker's result for `document`; JobFailed with its errors when it does not pass."""
    from codegen.check import Checker

    progress(base, "checking the model")
    result = Checker().check(document)
    if not result.ok:
        answer = result.to_json()
        errors = [d for d in answer["diagnostics"] if d["severity"] == "error"]
        first = errors[0]["message"] if errors else "errors"
        raise JobFailed(f"the model does not pass the checker ({len(errors)} errors; first: {first})", answer)
    return result


def _collect(folder: Path) -> list[JobFile]:
    files = []
    for path in sorted(p for p in folder.rglob("*") if p.is_file()):
        media = mimetypes.guess_type(path.name)[0] or "application/octet-stream"
        files.append(JobFile(path.relative_to(folder).as_posix(), path.read_bytes(), media))
    return files


def check(spec: JobSpec, progress: Progress) -> JobOutcome:
    """The checker on a stored revision: its answer as the result and as `check.json`."""
    from codegen.check import Checker

    progress(0.1, "checking the model")
    answer = Checker().check(spec.document).to_json()
    summary = {
        "ok": answer["ok"],
        "errors": sum(d["severity"] == "error" for d in answer["diagnostics"]),
        "warnings": sum(d["severity"] == "warning" for d in answer["diagnostics"]),
        "processors_scheduled": len(answer["schedule"]),
        "revision_hash": spec.revision_hash,
    }
    return JobOutcome(summary, [_json_file("check.json", answer)])


def generate(spec: JobSpec, progress: Progress) -> JobOutcome:
    """Code generation for the requested targets; every generated file becomes an artifact."""
    from codegen.project import generate as generate_project

    targets = list(spec.params.get("targets") or ["all"])
    result = _checked(spec.document, spec.revision_hash, progress)
    progress(0.3, f"generating {', '.join(targets)}")
    with tempfile.TemporaryDirectory(prefix="dd-generate-") as out:
        generate_project(result.program, targets, Path(out))
        progress(0.9, "collecting files")
        files = _collect(Path(out))
    return JobOutcome({"targets": targets, "files": [f.name for f in files]}, files)


def build(spec: JobSpec, progress: Progress) -> JobOutcome:
    """Compile the C++ robot program and the model's shared library (codegen.targets.cpp.build, g++ with
    a time limit); the binaries become artifacts, the compiler's refusal the failure reason."""
    from codegen.targets.cpp.build import CompileError, build_library, build_program

    result = _checked(spec.document, spec.revision_hash, progress)
    files, seconds = [], {}
    try:
        for fraction, label, build_one in (
            (0.1, "robot", build_program),
            (0.55, "libmodel.so", build_library),
        ):
            progress(fraction, f"compiling {label}")
            built = build_one(result.program)
            seconds[label] = built.seconds
            files.append(JobFile(label, built.path.read_bytes(), "application/octet-stream"))
    except CompileError as exc:
        raise JobFailed(f"the C++ build failed: {exc}") from None
    # The compile time is 0.0 when the same code was compiled before (codegen.targets.cpp.build's cache).
    return JobOutcome({"files": [f.name for f in files], "compile_s": seconds}, files)


def simulate(spec: JobSpec, progress: Progress) -> JobOutcome:
    """Run a shipped scenario with the model's generated controllers (sim/engine.py)."""
    from backend.jobs import simulation

    return simulation.simulate(spec, progress)


def benchmark(spec: JobSpec, progress: Progress) -> JobOutcome:
    """Two revisions over the same scenario and seeds."""
    from backend.jobs import simulation

    return simulation.benchmark(spec, progress)


KIND_FUNCTIONS = {
    "check": check,
    "generate": generate,
    "build": build,
    "simulate": simulate,
    "benchmark": benchmark,
}
