"""`dd-designer bench sim`: two behavior systems against each other over seeds, and with `--speed`
how fast DDSim runs a 4 vs 4 match with every sensor.

The comparison (sim/benchmark.py) gives each system's mean, spread and 95 % interval of the metric
(the save rate on a shot suite, goals in a match) and of their paired difference; by default the
paper's goal keeper against the keeper that stands still, on sim/scenarios/penalty.yaml.

Targets (issue 4): on one core, at the 20 ms cycle, >= 30 x real time with the generated Python
controllers and >= 150 x with the compiled C++ ones. The time of a cycle is split into the world
(physics and referee), the sensors (ray casting, vision, odometry), the readings (the per-robot
dictionaries of the sensors, or the packed rows of the native stage), the controllers (their
cycles with their mates' and public values) and the rest of the engine (message delivery, fault
checks, trace recording); the split comes from a second, instrumented run, the headline from a
plain one.
"""

from __future__ import annotations

import json
import shutil
import sys
import time

from codegen.targets.cpp.build import COMPILER
from sim.benchmark import System, compare
from sim.controllers import controller_factory
from sim.document import ScenarioError
from sim.engine import Engine
from sim.frame import SensorFrame
from sim.scenario import load_scenario, scenario_path

TARGETS = {"python": 30.0, "cpp": 150.0}


def measure(controller: str, seconds: float = 20.0, scenario: str = "match-4v4") -> dict:
    """Microseconds per cycle of the match with `controller` ("python" or "cpp") for every team: the
    whole cycle from a plain run, and its split from a second, instrumented run (whose timers cost
    a little: `split_us_per_cycle` is that run's cycle)."""
    path = scenario_path(scenario)
    loaded, field = load_scenario(path, {"seconds": seconds})
    factory = controller_factory(loaded, path, controller)
    engine = Engine(loaded, field, factory)
    start, cpu_start = time.perf_counter(), time.process_time()
    while engine.step():
        pass
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    assert engine.fault is None, f"the benchmark match faulted: {engine.fault}"
    cycles = engine.cycle
    split = _split(Engine(loaded, field, factory))
    return {
        "controller": controller,
        "robots": engine.world.n,
        "laser_beams": engine.platform.laser_beams,
        "cycles": cycles,
        "simulated_s": cycles * engine.dt,
        "wall_s": wall,
        "realtime_factor": cycles * engine.dt / wall,
        "us_per_cycle": wall * 1e6 / cycles,
        # CPU time of this process: what one core gives when the machine is shared.
        "cpu_s": cpu,
        "realtime_factor_cpu": cycles * engine.dt / cpu if cpu > 0 else None,
        "native_teams": sum(team.layouts is not None for team in engine.teams),
        **split,
        "target_realtime_factor": TARGETS[controller],
    }


def _split(engine: Engine) -> dict:
    """Where a cycle's time goes: the world (physics and referee), the sensors, the readings (the
    per-robot dictionaries, or the packed rows of the native stage), the controllers (with their
    mates' values and their public values: for C++ teams one kernel call does both) and the rest
    of the engine (message delivery, fault checks, trace recording)."""
    clocks = {"world": [0.0], "sensors": [0.0], "readings": [0.0], "controllers": [0.0]}
    _time_method(engine.world, "step", clocks["world"])
    _time_method(engine.referee, "observe", clocks["world"])
    _time_method(engine, "_run_team", clocks["controllers"])
    if engine.native is not None:
        _time_method(engine.native, "run", clocks["controllers"])
        _time_method(engine.native, "pack", clocks["readings"])
    _time_method(engine.sensors, "read", clocks["sensors"])
    robots = SensorFrame.robots  # (frames are made per cycle: timed on the class, for this run)
    _time_method(SensorFrame, "robots", clocks["readings"])
    try:
        start = time.perf_counter()
        while engine.step():
            pass
        wall = time.perf_counter() - start
    finally:
        # Undoes _time_method's patch of the class, which mypy sees as assigning to a method.
        SensorFrame.robots = robots  # type: ignore[method-assign]
    per = 1e6 / engine.cycle
    parts = {f"{name}_us": clock[0] * per for name, clock in clocks.items()}
    parts["engine_us"] = wall * per - sum(parts.values())
    return {**parts, "split_us_per_cycle": wall * per}


def _time_method(obj, name: str, clock: list[float]) -> None:
    method = getattr(obj, name)

    def timed(*args, **kwargs):
        start = time.perf_counter()
        out = method(*args, **kwargs)
        clock[0] += time.perf_counter() - start
        return out

    setattr(obj, name, timed)


def cpp_available() -> bool:
    """Whether the C++ controllers can be built here: the compiler (DD_CXX, else g++) is on the path."""
    return shutil.which(COMPILER) is not None


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "sim", help="compare two behavior systems over seeds; --speed: simulator speed of a 4 vs 4 match"
    )
    p.add_argument("--speed", action="store_true", help="measure the speed of the 4 vs 4 match")
    p.add_argument("--scenario", default="penalty", help="scenario name or file (default penalty)")
    p.add_argument("--a", default="examples/goalkeeper.yaml", metavar="MODEL[@P=V,...]", help="system A")
    p.add_argument("--b", default="examples/standing_keeper.yaml", metavar="MODEL[@P=V,...]", help="system B")
    p.add_argument("--seeds", type=int, default=5, help="runs per system (default 5)")
    p.add_argument(
        "--replace", help="the scenario's model the systems stand in for (default: the first team's)"
    )
    p.add_argument("--seconds", type=float, help="simulated seconds per run (speed: default 20)")
    p.add_argument("--controller", choices=["python", "cpp"], action="append", help="only these targets")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    if not args.speed:
        return run_compare(args)
    args.seconds = args.seconds or 20.0
    kinds = args.controller or ["python", *(["cpp"] if cpp_available() else [])]
    rows = []
    for i, kind in enumerate(kinds, 1):
        print(
            f"[{i}/{len(kinds)}] 4 vs 4 for {args.seconds:g} s with {kind} controllers ...", file=sys.stderr
        )
        rows.append(measure(kind, args.seconds))
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print(
        f"{'controller':>10} {'x real time':>11} {'(cpu)':>8} {'us/cycle':>9} {'world':>7}"
        f" {'sensors':>8} {'readings':>9} {'ctrl':>7} {'engine':>7}"
    )
    for r in rows:
        missed = "!" if r["realtime_factor"] < r["target_realtime_factor"] else " "
        print(
            f"{r['controller']:>10} {r['realtime_factor']:>8.1f} x{missed} {r['realtime_factor_cpu']:>6.1f} x"
            f" {r['us_per_cycle']:>9.0f} {r['world_us']:>7.0f} {r['sensors_us']:>8.0f}"
            f" {r['readings_us']:>9.0f} {r['controllers_us']:>7.0f} {r['engine_us']:>7.0f}"
        )
    r0 = rows[0]
    print(f"{r0['robots']} robots, laser {r0['laser_beams']} beams, 20 ms cycle; '!' marks a missed target")
    print("the split (world .. engine) is from a second, instrumented run of", end=" ")
    print(", ".join(f"{r['split_us_per_cycle']:.0f} us/cycle ({r['controller']})" for r in rows))
    print("targets: python >= 30 x real time, cpp >= 150 x")
    return 0


def run_compare(args) -> int:
    try:
        a, b = System.parse(args.a), System.parse(args.b)
    except ValueError as exc:
        print(f"dd-designer bench sim: {exc}", file=sys.stderr)
        return 2
    if args.seeds < 1:
        print("dd-designer bench sim: --seeds must be at least 1", file=sys.stderr)
        return 2

    def progress(done: int, total: int, what: str) -> None:
        print(f"[{done}/{total}] {what}", file=sys.stderr)

    try:
        out = compare(
            scenario_path(args.scenario),
            a,
            b,
            args.seeds,
            replace=args.replace,
            seconds=args.seconds,
            progress=progress,
        )
    except ScenarioError as exc:
        print(exc, file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    unit = "%" if out["metric"] == "save rate" else " goals"
    scale = 100.0 if unit == "%" else 1.0
    print(f"{out['scenario']}: {out['metric']} over {out['seeds']} seeds")
    for key in ("a", "b", "difference"):
        r = out[key]
        name = r.get("system", "A - B")
        lo, hi = r["ci95"]
        print(
            f"  {key:>10}  {r['mean'] * scale:7.1f}{unit}  spread {r['spread'] * scale:5.1f}"
            f"  95% [{lo * scale:6.1f}, {hi * scale:6.1f}]  {name}"
        )
    print(f"  verdict: {out['verdict']}")
    return 0


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(prog="python -m backend.bench.sim")
    register(parser.add_subparsers(dest="bench", required=True))
    namespace = parser.parse_args(["sim", *sys.argv[1:]])
    sys.exit(namespace.func(namespace))
