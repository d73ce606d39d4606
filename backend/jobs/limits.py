"""Wall-clock limits of running jobs: how long a job may take (`time_limit`, on the server) and the
reason a job over it fails with (`over_limit`, in the worker).

A limit counts from the job's start on a worker, not from its creation: waiting in the queue is
not the job's fault. It is enforced the cooperative way cancelling is: the job's next progress()
call raises (backend/jobs/executor.py), so a job that reports nothing for longer (one long compile)
stops at its next report.
"""

from __future__ import annotations

from typing import Any

from backend.core.config import JobLimits
from backend.jobs.spec import JobFailed, JobSpec


def seconds(value: float) -> str:
    """600.0 -> "600", 0.25 -> "0.25": a limit as a person writes it."""
    return f"{value:.0f}" if value >= 10 else f"{value:g}"


def _scenario_seconds(name: str) -> float | None:
    """The simulated seconds of the shipped scenario `name` (its `seconds:`), None if unknown."""
    try:
        import yaml

        from sim.scenario import scenario_path

        value = yaml.safe_load(scenario_path(name).read_text(encoding="utf-8")).get("seconds")
        return float(value) if value else None
    except Exception:  # no simulator in this build, no such scenario: the job itself will say so
        return None


def time_limit(kind: str, params: dict[str, Any], limits: JobLimits) -> tuple[float | None, str]:
    """The limit of a job of `kind` with `params` and what it is made of, or (None, "") for none.

    A simulation paced at `speed` times real time takes its simulated seconds / speed on purpose,
    so that wall time is added to the kind's limit:
    ("simulate", {"seconds": 60, "speed": 1}) -> (660.0, "DD_JOB_TIME_LIMIT 600 s + the run's 60 s at speed 1").
    """
    limit, setting = limits.of(kind)
    if limit <= 0:
        return None, ""
    speed = float(params.get("speed") or 0.0) if kind == "simulate" else 0.0
    if speed > 0:
        simulated = params.get("seconds") or _scenario_seconds(params.get("scenario", "penalty")) or 3600.0
        paced = float(simulated) / speed
        return limit + paced, (
            f"{setting} {seconds(limit)} s + the run's {seconds(float(simulated))} s at speed {speed:g}"
        )
    return float(limit), setting


def over_limit(spec: JobSpec) -> JobFailed:
    """What a job over its limit fails with: "stopped after 600 s (DD_JOB_TIME_LIMIT)"."""
    return JobFailed(f"stopped after {seconds(spec.time_limit or 0.0)} s ({spec.time_limit_source})")
