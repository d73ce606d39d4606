"""Scenario files (sim/scenarios/*.yaml): field, duration, seed, teams with models and start poses,
ball, an optional shot suite, team communication and noise.

`load_scenario(path)` gives a checked `Scenario` or raises `ScenarioError` naming the file,
the field inside it and what was expected. Models are only referenced by path here (relative to
the repository root); the engine receives controllers from a factory.
"""

from collections.abc import Mapping
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, model_validator
from pydantic import Field as Entry

from sim.document import ScenarioError, load, load_yaml, validate
from sim.field import Field, load_field

SCENARIOS = Path(__file__).resolve().parent / "scenarios"
Point = tuple[float, float]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


class RobotEntry(Strict):
    pose: tuple[float, float, float]
    model: str | None = None  # overrides the team's model for this robot
    join: float = Entry(default=0.0, ge=0)  # seconds: the robot enters the field
    leave: float | None = Entry(default=None, gt=0)  # seconds: the robot leaves the field

    @model_validator(mode="after")
    def leaves_after_joining(self) -> "RobotEntry":
        if self.leave is not None and self.leave <= self.join:
            raise ValueError(f"leave ({self.leave}) must be later than join ({self.join})")
        return self


class TeamEntry(Strict):
    name: str
    model: str
    revision: str | None = None
    controller: Literal["python", "cpp"] = "python"
    parameters: dict[str, float] = {}
    robots: list[RobotEntry] = Entry(min_length=1, max_length=16)


class BallEntry(Strict):
    pos: Point = (0.0, 0.0)
    vel: Point = (0.0, 0.0)


class Shot(Strict):
    start: Point = Entry(alias="from")
    to: Point
    speed: float = Entry(gt=0, le=20)


class ShotSuite(Strict):
    """Shots fired one after the other at the goal `goal` (a goal name of the field; by default
    the goal of the first team). A plain list of shots in the file is a suite with defaults."""

    goal: str | None = None
    timeout: float = Entry(default=4.0, gt=0)  # seconds per shot
    settle: float = Entry(default=0.5, ge=0)  # seconds the ball waits at `from` before it is shot
    entries: list[Shot] = Entry(alias="list", min_length=1)

    @model_validator(mode="before")
    @classmethod
    def plain_list(cls, value: object) -> object:
        """A plain list of shots as a suite with the defaults."""
        return {"list": value} if isinstance(value, list) else value


class Comm(Strict):
    latency: float = Entry(default=0.0, ge=0)  # seconds
    loss: float = Entry(default=0.0, ge=0, le=1)  # probability per message
    stale: float = Entry(default=0.5, gt=0)  # seconds without messages after which a mate is gone


class Scenario(Strict):
    field: str = "msl-2000"
    seconds: float = Entry(gt=0)
    seed: int = 0
    cycle: float = Entry(default=0.02, gt=0, le=0.1)
    teams: list[TeamEntry] = Entry(min_length=1, max_length=2)
    ball: BallEntry = BallEntry()
    shots: ShotSuite | None = None
    comm: Comm = Comm()
    noise: bool = True

    @model_validator(mode="after")
    def team_names_differ(self) -> "Scenario":
        names = [t.name for t in self.teams]
        if len(set(names)) != len(names):
            raise ValueError(f"team names must differ, got {names}")
        return self

    def robot_count(self) -> int:
        return sum(len(t.robots) for t in self.teams)


def load_scenario(path: str | Path, overrides: Mapping[str, object] | None = None) -> tuple[Scenario, Field]:
    """A scenario file checked against the schema and against its field (team and goal names).

    `overrides` replace top-level entries before checking (the command line's --seconds, --seed).
    """
    document = load_yaml(path)
    if isinstance(document, dict) and overrides:
        document = {**document, **overrides}
    scenario = validate(Scenario, document, path)
    field = load_field(scenario.field, base=Path(path).resolve().parent)
    problems = []
    defenders = [g.defended_by for g in field.goals]
    for i, team in enumerate(scenario.teams):
        if team.name not in defenders:
            problems.append(
                (f"teams[{i}].name", f"expected one of the field's teams {defenders}, got {team.name!r}")
            )
    if scenario.shots is not None and not problems:
        if scenario.shots.goal is None:
            scenario.shots.goal = field.goal_of(scenario.teams[0].name).name
        elif scenario.shots.goal not in [g.name for g in field.goals]:
            goals = [g.name for g in field.goals]
            problems.append(("shots.goal", f"expected one of the goals {goals}, got {scenario.shots.goal!r}"))
    if problems:
        raise ScenarioError(path, problems)
    return scenario, field


def scenario_path(name: str | Path) -> Path:
    """A shipped scenario by name ("penalty") or any path."""
    text = str(name)
    if "/" not in text and not text.endswith(".yaml"):
        return SCENARIOS / f"{text}.yaml"
    return Path(text)


__all__ = ["Scenario", "ScenarioError", "load", "load_scenario", "scenario_path"]
