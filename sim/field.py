"""The playing field as data: walls, goals with posts and back walls, neutral points, markings.

`Field` is the checked document; `Field.obstacles()` turns it into the static geometry the
physics and the sensors use (segments and circles as numpy arrays, computed once).
"""

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, field_validator, model_validator
from pydantic import Field as Entry

from sim.arrays import Floats
from sim.document import ScenarioError, load

FIELDS = Path(__file__).resolve().parent / "fields"
Segment = tuple[float, float, float, float]


class Goal(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    defended_by: str
    line_x: float
    width: float = Entry(gt=0)
    depth: float = Entry(gt=0)
    colour: str = "#ffffff"

    @property
    def outward(self) -> float:
        """+1 when the goal box lies toward +x of its line, -1 toward -x."""
        return 1.0 if self.line_x > 0 else -1.0

    @property
    def centre(self) -> tuple[float, float]:
        """The middle of the goal mouth (what the vision system reports a bearing to)."""
        return (self.line_x, 0.0)

    def posts(self) -> list[tuple[float, float]]:
        return [(self.line_x, -self.width / 2), (self.line_x, self.width / 2)]

    def box_walls(self) -> list[Segment]:
        """The two side walls and the back wall of the goal box."""
        x0, x1, h = self.line_x, self.line_x + self.outward * self.depth, self.width / 2
        return [(x0, -h, x1, -h), (x0, h, x1, h), (x1, -h, x1, h)]


class Lines(BaseModel):
    model_config = ConfigDict(extra="forbid")
    segments: list[Segment] = []
    circles: list[tuple[float, float, float]] = []


class Field(BaseModel):
    """A field file (sim/fields/*.yaml)."""

    model_config = ConfigDict(extra="forbid")
    name: str
    length: float = Entry(gt=0)
    width: float = Entry(gt=0)
    walls: list[Segment]
    goals: list[Goal] = Entry(min_length=2, max_length=2)
    post_radius: float = Entry(default=0.05, ge=0)
    neutral_points: list[tuple[float, float]] = Entry(min_length=1)
    lines: Lines = Lines()
    colours: dict[str, str] = {}

    @field_validator("walls")
    @classmethod
    def walls_have_length(cls, walls: list[Segment]) -> list[Segment]:
        for i, (x1, y1, x2, y2) in enumerate(walls):
            if x1 == x2 and y1 == y2:
                raise ValueError(f"wall {i} has zero length")
        return walls

    @model_validator(mode="after")
    def goals_differ(self) -> "Field":
        if self.goals[0].defended_by == self.goals[1].defended_by:
            raise ValueError("the two goals must be defended by different teams")
        return self

    def goal_of(self, team: str) -> Goal:
        """The goal `team` defends."""
        for goal in self.goals:
            if goal.defended_by == team:
                return goal
        raise KeyError(team)

    def opponent_goal_of(self, team: str) -> Goal:
        """The goal `team` attacks."""
        own = self.goal_of(team)
        return self.goals[1] if own is self.goals[0] else self.goals[0]

    def obstacles(self) -> "Obstacles":
        segments = list(self.walls)
        posts = []
        for goal in self.goals:
            segments += goal.box_walls()
            posts += goal.posts()
        circles = [(x, y, self.post_radius) for x, y in posts] if self.post_radius > 0 else []
        return Obstacles(
            np.array(segments, dtype=np.float64), np.array(circles, dtype=np.float64).reshape(-1, 3)
        )


@dataclass(frozen=True)
class Obstacles:
    """Static geometry: segments (S, 4) as x1, y1, x2, y2 and circles (C, 3) as x, y, r."""

    segments: Floats
    circles: Floats


def field_path(name: str | Path, base: Path | None = None) -> Path:
    """A field given by name ("msl-2000") or by a path (relative to `base`)."""
    text = str(name)
    if "/" not in text and not text.endswith(".yaml"):
        return FIELDS / f"{text}.yaml"
    path = Path(text)
    return path if path.is_absolute() or base is None else base / path


def load_field(name: str | Path = "msl-2000", base: Path | None = None) -> Field:
    path = field_path(name, base)
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in FIELDS.glob("*.yaml")))
        raise ScenarioError(path, [("", f"no such field file (fields shipped: {known})")])
    return load(Field, path)
