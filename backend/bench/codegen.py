"""`dd-designer bench codegen`: generation time per target, C++ compile time, cost of one cycle.

Targets (issue 3): the goalkeeper's cycle under 2 us in C++ and under 100 us in Python (medians
over 100,000 cycles), every target of a synthetic 1,000-processor model generated in under 2 s.
The C++ cycle is timed inside C++ (the step alone); the ctypes call of the simulator's wrapper,
with its sensor copying, is reported separately.
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import yaml

from codegen.check import check_document
from codegen.model.synthetic import synthetic_model
from codegen.project import TARGETS, renderer

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
TARGET_US = {"python": 100.0, "cpp": 2.0}
TARGET_ALL_1000_S = 2.0


def _program(name: str):
    path = EXAMPLES / f"{name}.yaml"
    result = check_document(yaml.safe_load(path.read_text()), source=str(path), base_dir=EXAMPLES)
    assert result.ok, f"{path} does not check"
    return result.program


def generation_times(program, repeats: int) -> dict[str, float]:
    out = {}
    for target in TARGETS:
        render = renderer(target)
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            render(program)
            times.append(time.perf_counter() - t)
        out[target] = statistics.median(times) * 1e3
    return out


def compile_times(program) -> dict[str, float]:
    """Seconds for g++ to build, from scratch (no cache), the model's shared library (the model and
    its C ABI as one translation unit, as codegen.targets.cpp.build does) and the robot program."""
    from codegen.targets import protocol
    from codegen.targets.cpp import render
    from codegen.targets.cpp.build import FLAGS, WARNINGS, run_compiler

    files = render(program) + protocol.render(program)
    name = next(f.path for f in files if f.path.endswith("_capi.cpp")).removesuffix("_capi.cpp")
    with tempfile.TemporaryDirectory(prefix="dd-bench-") as tmp:
        for f in files:
            (Path(tmp) / f.path).write_text(f.content)
        (Path(tmp) / "_library.cpp").write_text(f'#include "{name}.cpp"\n#include "{name}_capi.cpp"\n')
        library = run_compiler(
            [*FLAGS, *WARNINGS, "-shared", "-fPIC", "_library.cpp", "-o", "lib.so"], Path(tmp)
        )
        robot = run_compiler(
            [*FLAGS, *WARNINGS, "main.cpp", f"{name}.cpp", "platform_sim.cpp", "-o", "robot"], Path(tmp)
        )
    return {"library": library, "program": robot}


def cycle_costs(program, cycles: int) -> dict[str, float]:
    from codegen.targets.cpp.controller import load_cpp_controller
    from codegen.targets.cpp.verify import Stimulus
    from codegen.targets.python import load_controller

    stim = Stimulus(program, seed=1, special_rate=0.0)
    inputs = [stim.sensors() for _ in range(256)]
    python = load_controller(program)()
    cpp = load_cpp_controller(program)()
    clock = time.perf_counter_ns
    py, ct = [], []
    for i in range(cycles):
        s = inputs[i & 255]
        t = clock()
        python.step(s)
        py.append(clock() - t)
    for i in range(cycles):
        s = inputs[i & 255]
        t = clock()
        cpp.step(s)
        ct.append(clock() - t)
    inner = cpp.time_steps(cycles)
    t = clock()
    cpp.step_n(cycles)
    batch = (clock() - t) / cycles
    out = {
        "python_us": statistics.median(py) / 1e3,
        "cpp_us": statistics.median(inner) / 1e3,
        "cpp_batch_mean_us": batch / 1e3,
        "cpp_ctypes_us": statistics.median(ct) / 1e3,
    }
    out["ratio"] = out["python_us"] / out["cpp_us"] if out["cpp_us"] else float("inf")
    out["ctypes_overhead_us"] = out["cpp_ctypes_us"] - out["cpp_us"]
    return out


def measure(cycles: int, synthetic: int) -> dict:
    models = {
        name: _program(name)
        for name in ("goalkeeper", "field_player")
        if (EXAMPLES / f"{name}.yaml").exists()
    }
    doc = synthetic_model(synthetic)
    result = check_document(doc)
    assert result.ok, "the synthetic model must check clean"
    generation = {name: generation_times(p, 5) for name, p in models.items()}
    generation[f"synthetic{synthetic}"] = generation_times(result.program, 1)
    return {
        "generation_ms": generation,
        "all_targets_synthetic_s": sum(generation[f"synthetic{synthetic}"].values()) / 1e3,
        "compile_s": compile_times(models["goalkeeper"]),
        "cycle": cycle_costs(models["goalkeeper"], cycles),
        "cycles": cycles,
    }


def register(subparsers) -> None:
    p = subparsers.add_parser("codegen", help="code generation speed, C++ compile time, cost of one cycle")
    p.add_argument("--cycles", type=int, default=100_000, help="cycles timed per target (default 100,000)")
    p.add_argument("--synthetic", type=int, default=1000, help="processors of the synthetic model")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    print("generating, compiling and timing ...", file=sys.stderr)
    r = measure(args.cycles, args.synthetic)
    if args.json:
        print(json.dumps(r, indent=2))
        return 0
    targets = list(TARGETS)
    print("generation time (ms)")
    print(f"  {'model':<18}" + "".join(f"{t:>10}" for t in targets))
    for name, row in r["generation_ms"].items():
        print(f"  {name:<18}" + "".join(f"{row.get(t, float('nan')):>10.1f}" for t in targets))
    print(
        f"  all targets, synthetic model: {r['all_targets_synthetic_s']:.2f} s (target < {TARGET_ALL_1000_S:g} s)"
    )
    comp = r["compile_s"]
    print(
        f"C++ compile time, goalkeeper: library {comp['library']:.2f} s, robot program {comp['program']:.2f} s"
    )
    c = r["cycle"]
    print(f"goalkeeper cycle, median of {r['cycles']:,}:")
    print(f"  python {c['python_us']:8.2f} us   (target < {TARGET_US['python']:g} us)")
    print(
        f"  c++    {c['cpp_us']:8.3f} us   (target < {TARGET_US['cpp']:g} us; batch mean {c['cpp_batch_mean_us']:.3f} us)"
    )
    print(f"  ratio  {c['ratio']:8.1f} x")
    print(f"  c++ through ctypes (sensors in, step, actuators out): {c['cpp_ctypes_us']:.2f} us")
    return 0
