"""`dd-designer sim SCENARIO [--seconds S] [--seed N] [--controller python|cpp] [--robot-process]
[--trace FILE] [--json] [--stream URL [--token T] [--speed X]]`.

Runs a scenario headless and prints its metrics; with `--stream` it also pushes its monitoring
stream to a service's ingest endpoint (`ws://HOST:PORT/ws/ingest/NAME`), so that the dashboard
shows a run the service did not start. With `--robot-process` every robot is the generated C++
robot program in its own process, in lock step with the simulator (`sim.robot_process`). Exit 0 after a complete run, 1 when a controller
faulted (the robot, the cycle and the state are named, the trace so far is saved), 2 when the
scenario or one of its models cannot be used (the file and the field are named).
"""

import json
import math
import os
import sys
from pathlib import Path

from sim.controllers import controller_factory
from sim.document import ScenarioError
from sim.engine import Engine
from sim.scenario import load_scenario, scenario_path


def register(subparsers) -> None:
    p = subparsers.add_parser("sim", help="run a simulator scenario headless and print its metrics")
    p.add_argument("scenario", help="a scenario file, or the name of a shipped one (penalty, match-4v4)")
    p.add_argument("--seconds", type=float, help="simulated time (overrides the scenario)")
    p.add_argument("--seed", type=int, help="random seed (overrides the scenario)")
    p.add_argument("--controller", choices=["python", "cpp"], help="controller target for every team")
    p.add_argument(
        "--robot-process",
        action="store_true",
        help="run every robot as the generated C++ robot program in its own process (TCP, lock step)",
    )
    p.add_argument("--trace", metavar="FILE", help="write the trace (.npz) to FILE")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.add_argument(
        "--stream", metavar="URL", help="push the monitoring stream to ws://HOST:PORT/ws/ingest/NAME"
    )
    p.add_argument("--token", help="API token for --stream (default: $DD_TOKEN)")
    p.add_argument(
        "--speed", type=float, default=0.0, help="with --stream: pace at SPEED x real time (0: flat out)"
    )
    p.set_defaults(func=run)


def prepare(name: str, seconds=None, seed=None, controller=None, trace=None, fleet=None) -> Engine:
    """The engine of a scenario file with command-line overrides; `ScenarioError` when unusable.

    With `fleet` (the class `sim.robot_process.RobotFleet`) the controllers are robot processes,
    which the caller ends with `close()` on each of `engine.controllers`."""
    path = scenario_path(name)
    overrides = {k: v for k, v in (("seconds", seconds), ("seed", seed)) if v is not None}
    scenario, field = load_scenario(path, overrides)
    if fleet is not None:
        robots = fleet(scenario, path)
        try:
            return robots.engine(field, trace_path=trace)
        except BaseException:
            robots.close()
            raise
    factory = controller_factory(scenario, path, controller)
    return Engine(scenario, field, factory, trace_path=trace)


def run(args) -> int:
    fleet = None
    if getattr(args, "robot_process", False):
        if args.controller == "python":
            print(
                "error: --robot-process runs the C++ robot program, not --controller python", file=sys.stderr
            )
            return 2
        from sim.robot_process import RobotFleet, RobotProcessError

        fleet = RobotFleet
    try:
        engine = prepare(args.scenario, args.seconds, args.seed, args.controller, args.trace, fleet)
    except ScenarioError as error:
        print(error, file=sys.stderr)
        return 2
    except RobotProcessError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    try:
        return _run(args, engine)
    finally:
        if fleet is not None:  # also on Ctrl-C: no robot process outlives the command
            _close_robots(engine)


def _close_robots(engine: Engine) -> None:
    """End the robot processes among the engine's controllers (all of them, with a fleet)."""
    from sim.robot_process import RobotProcess

    for robot in engine.controllers:
        if isinstance(robot, RobotProcess):
            robot.close()


def _run(args, engine: Engine) -> int:
    bar = progress_bar() if sys.stderr.isatty() else None
    if args.stream:
        result = stream(engine, args.stream, args.token or os.environ.get("DD_TOKEN"), args.speed, bar)
        if result is None:
            return 2
    else:
        result = engine.run(bar)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    fault = result.fault
    if fault is not None and result.trace_path is None:
        # A fault leaves its trace behind even when none was asked for.
        fault.trace_path = engine.save_trace(Path(f"{scenario_path(args.scenario).stem}-fault.npz"))
    if fault is not None:
        print(f"error: {fault}", file=sys.stderr)
        print(
            f"trace of the {engine.cycle} cycles before the fault saved to {fault.trace_path}",
            file=sys.stderr,
        )
    if args.json:
        metrics = dict(result.metrics)
        if not math.isfinite(metrics["realtime_factor"]):
            metrics["realtime_factor"] = None  # JSON has no infinity (a run of zero cycles)
        json.dump(metrics, sys.stdout, indent=2)
        print()
    else:
        print(summary(result.metrics))
        if result.trace_path is not None and fault is None:
            print(f"trace: {result.trace_path}")
    return 1 if fault is not None else 0


def stream(engine: Engine, url: str, token: str | None, speed: float, bar):
    """Runs the engine while pushing every cycle to the service; None when it cannot connect."""
    from backend.jobs.simulation import run_engine
    from backend.monitoring.source import MonitorSource

    try:
        source = MonitorSource(url, token=token)
    except Exception as exc:  # refused, a bad address, or the handshake's 401/403/404: say which
        print(f"error: cannot stream to {url}: {exc}", file=sys.stderr)
        return None
    total = max(engine.total_cycles, 1)
    try:
        return run_engine(
            engine, lambda done, _: bar(round(done * total), total) if bar else None, source, speed
        )
    finally:
        source.close()


def summary(m: dict) -> str:
    score = ", ".join(f"{team} {goals}" for team, goals in m["score"].items())
    lines = [
        f"simulated {m['seconds']:.2f} s in {m['cycles']} cycles, wall {m['wall_s']:.2f} s "
        f"({m['realtime_factor']:.1f} x real time)",
        f"score: {score}",
    ]
    s = m["shots"]
    if s["total"]:
        saved = f" ({s['saved'] / s['on_target']:.0%} of those on target)" if s["on_target"] else ""
        lines.append(
            f"shots: {s['total']}, on target {s['on_target']}, saved {s['saved']}{saved}, goals {s['goals']}"
        )
    return "\n".join(lines)


def progress_bar(width: int = 30):
    def show(cycle: int, total: int) -> None:
        done = cycle / total if total else 1.0
        filled = round(done * width)
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done:4.0%}  cycle {cycle}/{total}")
        sys.stderr.flush()

    return show
