"""Benchmarking behavior systems against each other (paper, section 5) over many seeds.

A system is a model file with optional parameter overrides, written `MODEL` or
`MODEL@NAME=VALUE,NAME=VALUE`. On a scenario with a shot suite each system keeps the goal in its
own runs and the metric is its save rate of on-target shots; on a match system A plays for the
first team and B for the second and the metric is A's goals minus B's. Runs of one seed share
the shots and the noise, so the comparison is paired by seed.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sim.controllers import controller_factory
from sim.document import ScenarioError, load_yaml
from sim.engine import Engine, Metrics
from sim.scenario import load_scenario

# Two-sided 95 % quantiles of Student's t for 1 .. 30 degrees of freedom; 1.96 beyond.
_T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
        2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
        2.045, 2.042]  # fmt: skip
# A scenario document as YAML gives it (Any: the scenario schema checks it when it is run), and
# a comparison's report, JSON that the command line reads by computed keys.
Document = dict[str, Any]
Report = dict[str, Any]


@dataclass(frozen=True)
class System:
    model: str
    parameters: dict[str, float] = field(default_factory=dict)

    @classmethod
    def parse(cls, text: str) -> System:
        """`"examples/goalkeeper.yaml@K_U=2,H=1.5"` -> System(model, {"K_U": 2.0, "H": 1.5})."""
        model, _, rest = text.partition("@")
        parameters = {}
        for item in filter(None, rest.split(",")):
            name, eq, value = item.partition("=")
            try:
                parameters[name.strip()] = float(value)
            except ValueError:
                raise ValueError(f"{item!r}: a parameter override is NAME=NUMBER") from None
            if not eq:
                raise ValueError(f"{item!r}: a parameter override is NAME=NUMBER")
        return cls(model, parameters)

    def __str__(self) -> str:
        extra = ",".join(f"{k}={v:g}" for k, v in self.parameters.items())
        return self.model + (f"@{extra}" if extra else "")


@dataclass(frozen=True)
class Summary:
    values: tuple[float, ...]

    @property
    def mean(self) -> float:
        return statistics.fmean(self.values)

    @property
    def spread(self) -> float:
        """The sample standard deviation (0 for a single run)."""
        return statistics.stdev(self.values) if len(self.values) > 1 else 0.0

    @property
    def interval(self) -> tuple[float, float]:
        """95 % confidence interval of the mean (Student's t)."""
        n = len(self.values)
        if n < 2:
            return (self.mean, self.mean)
        t = _T95[n - 2] if n - 1 <= len(_T95) else 1.96
        half = t * self.spread / math.sqrt(n)
        return (self.mean - half, self.mean + half)

    def to_json(self) -> dict[str, float | list[float]]:
        """Mean, spread, 95 % interval ("ci95") and the values."""
        lo, hi = self.interval
        return {"mean": self.mean, "spread": self.spread, "ci95": [lo, hi], "values": list(self.values)}


def with_system(document: Document, team: int, replaced: str, system: System) -> Document:
    """The scenario document with `system` in place of the model `replaced` in team `team`."""
    doc = {**document, "teams": [dict(t) for t in document["teams"]]}
    entry = doc["teams"][team]
    if entry.get("model") == replaced:
        entry["model"] = system.model
    entry["robots"] = [
        {**r, "model": system.model} if r.get("model") == replaced else r for r in entry.get("robots", [])
    ]
    entry["parameters"] = {**entry.get("parameters", {}), **system.parameters}
    return doc


def compare(
    scenario_file: str | Path,
    a: System,
    b: System,
    seeds: int,
    *,
    replace: str | None = None,
    seconds: float | None = None,
    progress: Callable[[int, int, str], None] | None = None,
) -> Report:
    """Runs both systems on `seeds` seeds of the scenario and summarises the metric."""
    document = load_yaml(scenario_file)
    if not isinstance(document, dict) or not document.get("teams"):
        raise ScenarioError(scenario_file, [("teams", "a benchmark needs a scenario with teams")])
    replaced = replace or document["teams"][0].get("model")
    shots = document.get("shots") is not None
    base_seed = int(document.get("seed", 0))
    if not shots and len(document["teams"]) < 2:
        raise ScenarioError(scenario_file, [("teams", "a match benchmark needs two teams")])

    runs = [(a, b)] if not shots else [(a,), (b,)]
    total = seeds * len(runs)
    metric: dict[str, list[float]] = {"a": [], "b": []}
    done = 0
    for k in range(seeds):
        for systems in runs:
            doc = {**document, "seed": base_seed + k}
            if seconds is not None:
                doc["seconds"] = seconds
            for team, system in enumerate(systems):
                doc = with_system(doc, team, replaced, system)
            if progress is not None:
                progress(done, total, " vs ".join(map(str, systems)))
            metrics = _run(scenario_file, doc)
            done += 1
            if shots:
                s = metrics["shots"]
                rate = s["saved_on_target"] / s["on_target"] if s["on_target"] else math.nan
                metric["a" if systems[0] is a else "b"].append(rate)
            else:
                names = [t["name"] for t in doc["teams"]]
                metric["a"].append(float(metrics["score"][names[0]]))
                metric["b"].append(float(metrics["score"][names[1]]))
    if progress is not None:
        progress(total, total, "done")
    diff = Summary(tuple(x - y for x, y in zip(metric["a"], metric["b"], strict=True)))
    lo, hi = diff.interval
    return {
        "scenario": str(scenario_file),
        "metric": "save rate" if shots else "goals",
        "seeds": seeds,
        "a": {"system": str(a), **Summary(tuple(metric["a"])).to_json()},
        "b": {"system": str(b), **Summary(tuple(metric["b"])).to_json()},
        "difference": diff.to_json(),
        "verdict": "A is better" if lo > 0 else "B is better" if hi < 0 else "no clear difference",
    }


def _run(scenario_file: str | Path, document: Mapping[str, object]) -> Metrics:
    scenario, fld = load_scenario(scenario_file, document)
    result = Engine(scenario, fld, controller_factory(scenario, scenario_file)).run()
    if result.fault is not None:
        raise ScenarioError(scenario_file, [("teams", f"a controller faulted: {result.fault}")])
    return result.metrics
