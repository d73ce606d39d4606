"""Simulation jobs: a shipped scenario run by sim/engine.py with the model's generated controllers,
optionally streamed live to the service's monitoring hub while it runs.

The engine takes a controller factory; making controllers out of a model document is the
simulator's and the code generator's business (sim.controllers: generated Python module, compiled
C++). A controller target that cannot be built here fails the job with NOT_AVAILABLE.
"""

from __future__ import annotations

import json
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from websockets.exceptions import WebSocketException

from backend.jobs.spec import NOT_AVAILABLE, JobFailed, JobFile, JobOutcome, JobSpec, Progress
from sim.benchmark import Summary
from sim.controllers import controller_factory
from sim.document import ScenarioError
from sim.engine import Engine
from sim.scenario import load_scenario, scenario_path

# Frames per monitoring message while a job runs faster than real time.
STREAM_BATCH = 5


def _engine(spec: JobSpec, document: dict[str, Any], revision_hash: str, seed: int | None, folder: Path):
    """The engine of the shipped scenario `params.scenario` with the job's model on team
    `params.team` (default the first team), written to `folder` so the simulator loads it as a file."""
    overrides: dict[str, Any] = {}
    if spec.params.get("seconds") is not None:
        overrides["seconds"] = spec.params["seconds"]
    if seed is not None:
        overrides["seed"] = seed
    path = scenario_path(spec.params.get("scenario", "penalty"))
    if not path.is_file():
        raise JobFailed(f"no shipped scenario {spec.params.get('scenario')!r}")
    try:
        scenario, field = load_scenario(path, overrides)
        team = int(spec.params.get("team") or 0)
        if not 0 <= team < len(scenario.teams):
            raise JobFailed(f"params.team: the scenario has {len(scenario.teams)} teams")
        folder.mkdir(parents=True, exist_ok=True)
        model_file = folder / f"model-{revision_hash[:12] or 'draft'}.json"
        model_file.write_text(json.dumps(document), encoding="utf-8")
        scenario.teams[team].model = str(model_file)
        for robot in scenario.teams[team].robots:
            robot.model = None
        factory = controller_factory(scenario, path, spec.params.get("controller"))
        return Engine(scenario, field, factory, trace_path=folder / f"trace-{seed}.npz")
    except ScenarioError as exc:
        text = str(exc)
        if "not available" in text:
            raise JobFailed(f"{NOT_AVAILABLE}: {text}") from None
        raise JobFailed(f"the scenario cannot run: {text}") from None


def describe(engine) -> dict[str, Any]:
    """The monitor description of a run (the first message of a monitoring stream): per robot its
    name, team, the generated controller's MONITOR table (as `monitor.states`) and trace width."""

    def monitor(ctrl) -> dict[str, Any]:
        table = getattr(ctrl, "monitor", None)
        return {"states": table} if isinstance(table, list) else table or {"states": []}

    return {
        "cycle": engine.dt,
        "robots": [
            {
                "name": f"{engine.scenario.teams[t].name}-{i}",
                "team": engine.scenario.teams[t].name,
                "monitor": monitor(ctrl),
                "width": len(ctrl.trace()),
            }
            for (t, i, _), ctrl in zip(engine.robots, engine.controllers, strict=True)
        ],
    }


def run_engine(engine, progress: Progress, source=None, speed: float = 0.0) -> Any:
    """Step `engine` to the end, reporting progress and pushing every cycle to `source` (a
    backend.monitoring.source.MonitorSource) if given, paced at `speed` times real time (0: as
    fast as it goes; then STREAM_BATCH cycles go in one message)."""
    if source is None and not speed:
        return engine.run(lambda k, n: progress(k / max(n, 1), f"cycle {k} of {n}"))
    if source is not None:
        source.describe(describe(engine))
    writer, batch = engine.writer, []
    total = max(engine.total_cycles, 1)
    per_message = 1 if speed else STREAM_BATCH
    start = time.perf_counter()
    while engine.step():
        if source is not None:
            k = writer.count - 1
            states = [
                None if not a else row[:w].tolist()
                for row, a, w in zip(writer.states[k], writer.active[k], writer.width, strict=True)
            ]
            batch.append({"cycle": k, "time": float(writer.time[k]), "states": states, "sent": time.time()})
            if len(batch) >= per_message:
                source.frames(batch)
                batch = []
        if engine.cycle % 50 == 0:
            progress(engine.cycle / total, f"cycle {engine.cycle} of {engine.total_cycles}")
        if speed:
            time.sleep(max(0.0, start + engine.cycle * engine.dt / speed - time.perf_counter()))
    if batch:
        source.frames(batch)
    wall = time.perf_counter() - start
    result = engine.run()  # already finished: this collects the metrics and saves the trace
    result.metrics["wall_s"] = wall
    result.metrics["realtime_factor"] = result.metrics["seconds"] / wall if wall > 0 else None
    return result


def simulate(spec: JobSpec, progress: Progress) -> JobOutcome:
    with tempfile.TemporaryDirectory(prefix="dd-sim-") as folder:
        engine = _engine(spec, spec.document, spec.revision_hash, spec.params.get("seed"), Path(folder))
        source = None
        if spec.monitor:
            from backend.monitoring.source import MonitorSource

            url = spec.monitor["url"]
            try:
                source = MonitorSource(url, key=spec.monitor.get("key"))
            except (OSError, TimeoutError, WebSocketException) as exc:
                raise JobFailed(
                    f"cannot stream the run to {url} ({exc}); set DD_PUBLIC_URL, or stream: false"
                ) from None
        try:
            result = run_engine(engine, progress, source, float(spec.params.get("speed") or 0.0))
        except (OSError, WebSocketException) as exc:
            raise JobFailed(f"the monitoring stream broke off ({exc})") from None
        finally:
            if source is not None:
                source.close()
        files = [
            JobFile(
                "metrics.json", json.dumps(result.metrics, indent=2, default=str).encode(), "application/json"
            )
        ]
        if result.trace_path is not None and result.trace_path.exists():
            files.append(JobFile("trace.npz", result.trace_path.read_bytes(), "application/zip"))
    if result.fault is not None:
        raise JobFailed(f"the simulation stopped: {result.fault}", result.metrics)
    return JobOutcome(result.metrics, files)


def _save_rate(m: dict) -> float | None:
    shots = m["shots"]
    return shots["saved"] / shots["on_target"] if shots["on_target"] else None


def _goals_of(team: str) -> Callable[[dict], float | None]:
    return lambda m: m["score"].get(team, 0)


def _metrics(runs: list[dict]) -> dict[str, Callable[[dict], float | None]]:
    """The per-run figures a benchmark compares, by label (goals per team of the runs)."""
    teams = sorted({team for m in runs for team in m["score"]})
    return {
        "save rate (saved / on target)": _save_rate,
        **{f"goals scored by {team}": _goals_of(team) for team in teams},
        "shots saved": lambda m: m["shots"]["saved"],
        "goals conceded (shots)": lambda m: m["shots"]["goals"],
    }


def _summary(values) -> dict | None:
    """Mean, spread and 95 % interval over the seeds (sim.benchmark.Summary), or None with no value."""
    kept = tuple(float(v) for v in values if v is not None)
    return Summary(kept).to_json() if kept else None


def summarize(runs: list[dict]) -> dict[str, Any]:
    """Over seeds: the pooled save rate of on-target shots (None without shots), mean goals per team,
    and per figure of `_metrics` its mean, spread and 95 % interval over the seeds."""
    on_target = sum(m["shots"]["on_target"] for m in runs)
    saved = sum(m["shots"]["saved"] for m in runs)
    teams = sorted({team for m in runs for team in m["score"]})
    return {
        "runs": len(runs),
        "save_rate": saved / on_target if on_target else None,
        "goals": {team: sum(m["score"].get(team, 0) for m in runs) / len(runs) for team in teams},
        "metrics": {label: _summary(map(of, runs)) for label, of in _metrics(runs).items()},
    }


def _difference(ours: list[dict], theirs: list[dict]) -> dict[str, dict | None]:
    """Per figure, the seed-by-seed difference (revision - against): runs of one seed share the
    shots and the noise, so the difference's interval says whether one is really better."""
    out = {}
    for label, of in _metrics(ours + theirs).items():
        pairs = [(of(a), of(b)) for a, b in zip(ours, theirs, strict=True)]
        out[label] = _summary(a - b for a, b in pairs if a is not None and b is not None)
    return out


def benchmark(spec: JobSpec, progress: Progress) -> JobOutcome:
    """Both revisions over the same seeds; the metric summaries side by side."""
    if spec.other_document is None:
        raise JobFailed("a benchmark needs the revision to compare with (params.against)")
    seeds = list(range(int(spec.params.get("seeds", 5))))
    runs: dict[str, list[dict]] = {"revision": [], "against": []}
    sides = [
        ("revision", spec.document, spec.revision_hash),
        ("against", spec.other_document, spec.other_revision_hash),
    ]
    done, total = 0, 2 * len(seeds)
    with tempfile.TemporaryDirectory(prefix="dd-bench-") as folder:
        for label, document, revision_hash in sides:
            for seed in seeds:
                engine = _engine(spec, document, revision_hash or "", seed, Path(folder) / label)
                runs[label].append(engine.run().metrics)
                done += 1
                progress(done / total, f"{label} seed {seed} done")
    result = {
        "seeds": seeds,
        "summary": {label: summarize(metrics) for label, metrics in runs.items()},
        "difference": _difference(runs["revision"], runs["against"]),
        "runs": runs,
    }
    return JobOutcome(
        result,
        [JobFile("benchmark.json", json.dumps(result, indent=2, default=str).encode(), "application/json")],
    )
