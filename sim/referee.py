"""The referee: goals, score, restarts after a goal, and a stuck ball put back at a neutral point."""

import math
from dataclasses import dataclass

import numpy as np

from sim.field import Goal
from sim.world import World


@dataclass(frozen=True)
class GoalScored:
    goal: str  # name of the goal the ball went into
    team: str  # the team that scores (the other one than the defender)
    time: float


@dataclass(frozen=True)
class BallStuck:
    point: tuple[float, float]  # neutral point the ball goes to
    time: float


Event = GoalScored | BallStuck  # what the referee reports after a step


def ball_in_goal(goal: Goal, x: float, y: float, ball_radius: float) -> bool:
    """The ball is a goal when it is wholly behind the goal line, between the posts, inside the box."""
    behind = goal.outward * (x - goal.line_x)
    return behind > ball_radius and abs(y) < goal.width / 2 and behind <= goal.depth


class Referee:
    """Watches a world after each step and tells what happened; `restart` applies the rule."""

    def __init__(
        self, world: World, stuck_seconds: float = 3.0, stuck_distance: float = 0.05, near: float = 0.5
    ) -> None:
        self.world = world
        self.stuck_seconds, self.stuck_distance, self.near = stuck_seconds, stuck_distance, near
        field = world.field
        self.scorer = {g.name: field.opponent_goal_of(g.defended_by).defended_by for g in field.goals}
        self.score = {g.defended_by: 0 for g in field.goals}
        self._rest_from = (world.ball[0], world.ball[1], world.time)

    def observe(self) -> Event | None:
        """The event of the last step, if any; a goal is counted in `score` here."""
        w = self.world
        x, y = float(w.ball[0]), float(w.ball[1])
        for goal in w.field.goals:
            if ball_in_goal(goal, x, y, w.physics.radius):
                team = self.scorer[goal.name]
                self.score[team] += 1
                return GoalScored(goal.name, team, w.time)
        ax, ay, since = self._rest_from
        robots = w.pose[w.active, :2]
        gap = np.hypot(robots[:, 0] - x, robots[:, 1] - y) - w.radius - w.physics.radius
        if math.hypot(x - ax, y - ay) > self.stuck_distance or not (gap < self.near).any():
            self._rest_from = (x, y, w.time)
        elif w.time - since >= self.stuck_seconds:
            points = np.array(w.field.neutral_points)
            k = int(np.argmin(np.hypot(points[:, 0] - x, points[:, 1] - y)))
            return BallStuck((float(points[k, 0]), float(points[k, 1])), w.time)
        return None

    def restart(self, event: Event) -> None:
        """After a goal: ball at the centre, robots at their start poses. A stuck ball: to the point."""
        w = self.world
        if isinstance(event, GoalScored):
            w.place_ball((0.0, 0.0))
            w.place_robots()
        else:
            w.place_ball(event.point)
        self.forget_ball()

    def forget_ball(self) -> None:
        """The ball was placed by hand: the stuck timer starts again."""
        w = self.world
        self._rest_from = (float(w.ball[0]), float(w.ball[1]), w.time)
