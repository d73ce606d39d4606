"""Shot suites: shots fired one after the other at a goal, each ending as goal, save, out or timeout.

For each shot the robots go back to their start poses, the ball waits at `from` for `settle`
seconds (so that a keeper can face it) and is then sent toward `to`. A shot ends with
- `goal`: the referee sees the ball in the goal,
- `save`: a robot of the defending team touched the ball, and then it moved away from the goal
  or stopped,
- `out`: untouched, the ball turned away from the goal (a post, the wall beside the goal), went
  behind the goal line outside the posts, or stopped short,
- `timeout`: none of these within `timeout` seconds of flight.
"""

import math
from dataclasses import dataclass
from typing import NotRequired, TypedDict

import numpy as np
import numpy.typing as npt

from sim.field import Goal
from sim.referee import Event, GoalScored
from sim.scenario import Shot, ShotSuite
from sim.world import World

STOPPED = 0.05  # m/s: a slower ball is dead


class ShotPublic(TypedDict):
    """A shot's result in the run's metrics and the trace's meta (the fields of ShotResult)."""

    index: int
    start: tuple[float, float]
    to: tuple[float, float]
    speed: float
    on_target: bool
    outcome: str
    seconds: float
    touched_by: int | None


class ShotSummary(TypedDict):
    """The counts of a shot suite (a run without one only has the first four)."""

    total: int
    on_target: int
    saved: int
    saved_on_target: NotRequired[int]
    goals: int
    out: NotRequired[int]
    timeout: NotRequired[int]


@dataclass
class ShotResult:
    """How one shot of a suite went."""

    index: int
    start: tuple[float, float]
    to: tuple[float, float]
    speed: float
    on_target: bool
    outcome: str  # goal, save, out, timeout
    seconds: float  # flight time until the outcome
    touched_by: int | None  # world index of the first defending robot that touched the ball

    def public(self) -> ShotPublic:
        """The result as JSON-able values, in the order of the fields (dataclasses.asdict's)."""
        return ShotPublic(
            index=self.index,
            start=self.start,
            to=self.to,
            speed=self.speed,
            on_target=self.on_target,
            outcome=self.outcome,
            seconds=self.seconds,
            touched_by=self.touched_by,
        )


def on_target(shot: Shot, goal: Goal, ball_radius: float, post_radius: float) -> bool:
    """The straight line of the shot enters the goal mouth between the posts without touching them."""
    dx, dy = shot.to[0] - shot.start[0], shot.to[1] - shot.start[1]
    if goal.outward * dx <= 0.0:
        return False
    y = shot.start[1] + dy * (goal.line_x - shot.start[0]) / dx
    return abs(y) <= goal.width / 2 - post_radius - ball_radius


class ShotRunner:
    """Plays a `ShotSuite` in a world; `update` is called after every world step."""

    def __init__(self, suite: ShotSuite, goal: Goal, world: World, defenders: npt.ArrayLike) -> None:
        self.suite, self.goal, self.world = suite, goal, world
        self.defenders = np.asarray(defenders, dtype=bool)
        self.results: list[ShotResult] = []
        self.index = -1
        self._phase = "settle"
        self._since = 0.0
        self._touched_by: int | None = None

    @property
    def done(self) -> bool:
        return self.index >= len(self.suite.entries)

    def begin(self) -> None:
        """Set up the next shot (or finish the suite): robots home, ball waiting at `from`."""
        self.index += 1
        if self.done:
            return
        shot = self.suite.entries[self.index]
        self.world.place_robots()
        self.world.place_ball(shot.start)
        self._phase, self._since, self._touched_by = "settle", self.world.time, None
        if self.suite.settle == 0.0:
            self._fire()

    def _fire(self) -> None:
        shot = self.suite.entries[self.index]
        dx, dy = shot.to[0] - shot.start[0], shot.to[1] - shot.start[1]
        norm = math.hypot(dx, dy)
        self.world.place_ball(shot.start, (shot.speed * dx / norm, shot.speed * dy / norm))
        self._phase, self._since = "flight", self.world.time

    def update(self, event: Event | None) -> bool:
        """Watch the last step; True when a shot ended and the next one was set up."""
        if self.done:
            return False
        w = self.world
        if self._phase == "settle":
            if w.time - self._since >= self.suite.settle - 1e-9:
                self._fire()
            else:
                w.place_ball(self.suite.entries[self.index].start)
            return False
        touched = np.flatnonzero(w.touched & self.defenders)
        if self._touched_by is None and len(touched):
            self._touched_by = int(touched[0])
        outcome = self._outcome(event)
        if outcome is None:
            return False
        shot = self.suite.entries[self.index]
        ph = w.physics
        self.results.append(
            ShotResult(
                index=self.index,
                start=shot.start,
                to=shot.to,
                speed=shot.speed,
                on_target=on_target(shot, self.goal, ph.radius, w.field.post_radius),
                outcome=outcome,
                seconds=round(w.time - self._since, 9),
                touched_by=self._touched_by,
            )
        )
        self.begin()
        return True

    def _outcome(self, event: Event | None) -> str | None:
        w, g = self.world, self.goal
        if isinstance(event, GoalScored) and event.goal == g.name:
            return "goal"
        x, y, vx, vy = w.ball
        approach = g.outward * vx
        dead = math.hypot(vx, vy) < STOPPED
        behind = g.outward * (x - g.line_x) > w.physics.radius
        if self._touched_by is not None and (approach <= 0.0 or dead):
            return "save"
        if self._touched_by is None and (approach <= 0.0 or dead or (behind and abs(y) >= g.width / 2)):
            return "out"
        if w.time - self._since >= self.suite.timeout - 1e-9:
            return "timeout"
        return None

    def summary(self) -> ShotSummary:
        """Counts for the run metrics: total, on_target, saved (all), saved_on_target, goals, ..."""
        r = self.results
        return {
            "total": len(r),
            "on_target": sum(s.on_target for s in r),
            "saved": sum(s.outcome == "save" for s in r),
            "saved_on_target": sum(s.outcome == "save" and s.on_target for s in r),
            "goals": sum(s.outcome == "goal" for s in r),
            "out": sum(s.outcome == "out" for s in r),
            "timeout": sum(s.outcome == "timeout" for s in r),
        }
