"""The fixed-step loop of DDSim: sensors, controllers, team communication, world, referee, shots.

Controllers are anything that follows `sim.teams.Controller` (the generated Python module, the
generated C++ through ctypes, or a plain class in a test); the engine gets them from a factory
`controller_factory(team, robot_index)` given by the caller, one per robot. Teams whose compiled
controllers the native kernel can run go through `sim.native_stage.NativeStage`.
"""

import math
import time as clock
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from math import isfinite
from pathlib import Path
from typing import Any

import numpy as np

from sim.arrays import Bools
from sim.fault import ACTUATORS, ControllerFault, MissingActuator, actuator_fault, state_name
from sim.field import Field
from sim.frame import Reading, SensorFrame
from sim.native_stage import NativeStage
from sim.noise import generators
from sim.platform import RobotPlatform, load_platform
from sim.referee import GoalScored, Referee
from sim.scenario import RobotEntry, Scenario
from sim.sensors import Sensors
from sim.shots import ShotResult, ShotRunner, ShotSummary
from sim.teams import Controller, ControllerFactory, Team, build_teams
from sim.trace import TraceWriter
from sim.world import World

IDLE = (0.0, 0.0, 0.0)  # the command row of a robot that is not on the field
Placement = tuple[int, int, RobotEntry]  # (team index, robot index in the team, robot entry)
Command = tuple[float, float, float]  # u, w, kick
# The run's metrics as JSON. Any: the service and the command line add and rewrite entries
# (wall time, a realtime factor of None) and hand it on as the dict[str, Any] of a job's result.
Metrics = dict[str, Any]


@dataclass
class RunResult:
    """What a run gives: its metrics, the shot results, where the trace went and the fault, if any."""

    metrics: Metrics
    shots: list[ShotResult] = dataclass_field(default_factory=list)
    trace_path: Path | None = None
    fault: ControllerFault | None = None


class Engine:
    """A scenario ready to run: `step()` advances one cycle, `run()` to the end."""

    def __init__(
        self,
        scenario: Scenario,
        field: Field,
        controller_factory: ControllerFactory,
        platform: RobotPlatform | None = None,
        trace_path: str | Path | None = None,
    ) -> None:
        self.scenario, self.field = scenario, field
        self.platform = platform or load_platform()
        self.trace_path = Path(trace_path) if trace_path else None
        self.dt = scenario.cycle
        self.total_cycles = round(scenario.seconds / self.dt)
        streams = generators(scenario.seed)
        # Every robot in world order (team by team): the order of the world's and the trace's arrays.
        self.robots: list[Placement] = [
            (t, i, r) for t, team in enumerate(scenario.teams) for i, r in enumerate(team.robots)
        ]
        self.world = _world(scenario, field, self.platform, self.robots)
        self._next_change = 0.0  # time of the next join or leave
        self.sensors = Sensors(
            self.world, streams["sensors"] if scenario.noise else None, self.platform.vision
        )
        self.referee = Referee(self.world)
        self.controllers: list[Controller] = [
            controller_factory(scenario.teams[t], i) for t, i, _ in self.robots
        ]
        for ctrl in self.controllers:
            ctrl.reset()
        widths = [len(ctrl.trace()) for ctrl in self.controllers]
        self.writer = TraceWriter(self.total_cycles, len(self.robots), widths, len(field.goals))
        self._state_columns = np.arange(self.writer.states.shape[2]) < np.array(widths)[:, None]
        self.teams = build_teams(
            scenario, self.controllers, self.world.active, self.sensors.names, self.dt, streams["comm"]
        )
        self.blackboards = [team.board for team in self.teams]
        self._command = np.zeros((len(self.robots), 3))  # (u, w, kick) per robot, filled in place
        self.native = self._native_stage()
        self._finite = np.empty(self.writer.states.shape[1:], dtype=bool)
        self._checked: tuple[bytes, Bools] | None = None
        self.teams_scored = [g.defended_by for g in field.goals]
        self.shots = _shots(scenario, field, self.world, self.robots)
        self.cycle = 0
        self.fault: ControllerFault | None = None
        self.frame: SensorFrame | None = None  # the last cycle's readings (for viewers)
        self._wall = 0.0

    def _native_stage(self) -> NativeStage | None:
        """The kernel's stage for the teams it runs, or None when every team takes the generic path."""
        teams = [team for team in self.teams if team.layouts is not None]
        if not teams:
            return None
        states, active = self.writer.states, self.world.active
        return NativeStage(teams, self.controllers, states, self._command, active, self._actuator_fault)

    @property
    def finished(self) -> bool:
        done_shots = self.shots is not None and self.shots.done
        return self.fault is not None or self.cycle >= self.total_cycles or done_shots

    def step(self) -> bool:
        """One cycle; False (and nothing done) when the run is over."""
        if self.finished:
            return False
        w, k = self.world, self.cycle
        if k >= self.writer.capacity:  # (the native stage writes its trace rows in place)
            raise IndexError("trace is full")
        self._join_and_leave(k * self.dt)
        for board in self.blackboards:
            board.deliver(k)
        self.frame = frame = self.sensors.read()  # kept for viewers (laser rays)
        if self.native is not None:
            if w.active is not self.native.active:
                raise RuntimeError("world.active was replaced: the native stage holds its address")
            self.native.pack(frame)
        states: list[Sequence[float] | None] = [None] * w.n
        native = self.native
        try:
            readings = None  # per-robot dictionaries, only built for the teams off the kernel
            for team in self.teams:
                if team.layouts is not None:
                    assert native is not None  # _native_stage made it for the teams with layouts
                    native.run(team, k)
                    continue
                if readings is None:
                    readings = frame.robots(lists=True)  # lists: the controllers convert them faster
                self._run_team(team, readings, states, k)
        except ControllerFault as fault:
            self.fault = fault
            return False
        score = [self.referee.score[name] for name in self.teams_scored]
        self.writer.record(k * self.dt, w.pose, w.ball, w.active, score, states)
        # States are checked on the recorded row, all robots at once (the padding is not looked at):
        # a state column of an active robot that is not finite.
        finite = np.isfinite(self.writer.states[k], out=self._finite)
        if np.less(finite, self._checked_columns(), out=finite).any():
            self.writer.count -= 1  # the trace keeps the complete cycles before the fault
            self.fault = self._state_fault(k)
            return False
        w.step(self._command)
        event = self.referee.observe()
        if self.shots is not None:
            if self.shots.update(event):
                self._restart_robots()
        elif event is not None:
            self.referee.restart(event)
            if isinstance(event, GoalScored):
                self.sensors.reset_odometry()
        self.cycle += 1
        return True

    def _run_team(
        self, team: Team, readings: list[Reading], states: list[Sequence[float] | None], k: int
    ) -> None:
        """The generic path of a team: step, public and trace of each robot through Python."""
        rows: list[Command] = []  # one numpy assignment for all commands: a row at a time costs more
        active = self.world.active.tolist()
        for j in team.robots:
            if not active[j]:
                rows.append(IDLE)
                continue
            row, states[j] = self._run_controller(team, j, readings[j], k)
            rows.append(row)
        if rows:
            self._command[team.start : team.start + team.size] = rows

    def _run_controller(
        self, team: Team, j: int, reading: Reading, k: int
    ) -> tuple[Command, Sequence[float]]:
        """Robot `j`'s command row and trace values of cycle `k`, its public values published."""
        ctrl, board, i = self.controllers[j], team.board, j - team.start
        try:
            out = ctrl.step(reading, board.mates(i, k))
            try:
                row = (float(out["u"]), float(out["w"]), float(out["kick"]))
            except KeyError as missing:
                if missing.args and missing.args[0] in ACTUATORS and missing.args[0] not in out:
                    raise MissingActuator(missing.args[0]) from None
                raise
            board.publish(k, i, ctrl.public())
            values = ctrl.trace()
        except MissingActuator as missing:
            what = f"actuator {missing.args[0]} missing"
            raise ControllerFault(team.name, i, k, k * self.dt, what) from None
        except Exception as error:
            what = f"raised {type(error).__name__}: {error}"
            raise ControllerFault(team.name, i, k, k * self.dt, what) from error
        if not (isfinite(row[0]) and isfinite(row[1]) and isfinite(row[2])):
            raise self._actuator_fault(team, i, k, row)
        return row, values

    def _actuator_fault(self, team: Team, i: int, k: int, row: Sequence[float]) -> ControllerFault:
        return actuator_fault(team.name, i, k, k * self.dt, row)

    def _checked_columns(self) -> Bools:
        """The state columns the NaN check looks at: those of the active robots (cached per `active`)."""
        key = self.world.active.tobytes()
        if self._checked is None or self._checked[0] != key:
            self._checked = (key, self._state_columns & self.world.active[:, None])
        return self._checked[1]

    def _state_fault(self, k: int) -> ControllerFault:
        """The fault of the first state of cycle `k` that is not finite (of an active robot)."""
        bad = ~np.isfinite(self.writer.states[k]) & self._state_columns & self.world.active[:, None]
        j, index = (int(v) for v in np.argwhere(bad)[0])
        t, i, _ = self.robots[j]
        name = state_name(self.controllers[j].monitor, index)
        value = float(self.writer.states[k, j, index])
        return ControllerFault(self.scenario.teams[t].name, i, k, k * self.dt, f"state {name}", value)

    def _join_and_leave(self, now: float) -> None:
        if now < self._next_change - 1e-9:
            return
        w = self.world
        for j, (t, i, r) in enumerate(self.robots):
            present = r.join <= now + 1e-9 and (r.leave is None or now < r.leave - 1e-9)
            if present == w.active[j]:
                continue
            w.active[j] = present
            if present:
                w.place_robots([j])
                self.sensors.reset_odometry([j])
                self.controllers[j].reset()
                self.blackboards[t].join(i)
            else:
                self.blackboards[t].leave(i)
        later = [x for _, _, r in self.robots for x in (r.join, r.leave) if x is not None and x > now + 1e-9]
        self._next_change = min(later, default=math.inf)

    def _restart_robots(self) -> None:
        for ctrl, active in zip(self.controllers, self.world.active, strict=True):
            if active:
                ctrl.reset()
        self.sensors.reset_odometry()
        self.referee.forget_ball()

    def run(self, progress: Callable[[int, int], None] | None = None) -> RunResult:
        """Run to the end (or to a fault), save the trace if asked, and give the metrics."""
        start = clock.perf_counter()
        try:
            while self.step():
                if progress is not None and self.cycle % 50 == 0:
                    progress(self.cycle, self.total_cycles)
        finally:
            # Also when interrupted (Ctrl-C) or on a simulator error: keep what was simulated.
            self._wall += clock.perf_counter() - start
            saved = self.save_trace(self.trace_path) if self.trace_path is not None else None
        result = RunResult(self.metrics(), list(self.shots.results) if self.shots else [], saved, self.fault)
        if self.fault is not None:
            self.fault.trace_path = saved
        return result

    def metrics(self) -> Metrics:
        """The run so far: simulated and wall time, score, shots and the fault, if any."""
        seconds = self.cycle * self.dt
        wall = self._wall
        shots = self.shots.summary() if self.shots else ShotSummary(total=0, on_target=0, saved=0, goals=0)
        metrics: Metrics = {
            "seconds": round(seconds, 9),
            "cycles": self.cycle,
            "wall_s": wall,
            "realtime_factor": seconds / wall if wall > 0 else math.inf,
            # Goals of the teams that play (in a shot suite the shooters are no team: see "shots").
            "score": {team.name: self.referee.score[team.name] for team in self.scenario.teams},
            "shots": shots,
            "shot_results": [s.public() for s in self.shots.results] if self.shots else [],
        }
        if self.fault is not None:
            metrics["fault"] = self.fault.public()
        return metrics

    def save_trace(self, path: str | Path) -> Path:
        """The trace of the cycles so far, with the scenario, the field and the outcome as meta."""
        meta = {
            "scenario": self.scenario.model_dump(mode="json", by_alias=True),
            "field": self.field.model_dump(mode="json"),
            "cycle": self.dt,
            "teams": [team.name for team in self.scenario.teams],
            "score_teams": self.teams_scored,
            "robots": [{"team": self.scenario.teams[t].name, "index": i} for t, i, _ in self.robots],
            "monitors": [getattr(ctrl, "monitor", None) for ctrl in self.controllers],
            "shots": [s.public() for s in self.shots.results] if self.shots else [],
            "fault": self.fault.public() if self.fault else None,
        }
        team_of_robot = [t for t, _, _ in self.robots]
        return self.writer.save(path, team_of_robot, meta)


def _world(scenario: Scenario, field: Field, platform: RobotPlatform, robots: list[Placement]) -> World:
    """The world with every robot at its start pose (on the field if it joins at 0 s) and the ball."""
    world = World(
        field,
        platform,
        [r.pose for _, _, r in robots],
        [t for t, _, _ in robots],
        [team.name for team in scenario.teams],
        scenario.cycle,
    )
    world.place_ball(scenario.ball.pos, scenario.ball.vel)
    world.active[:] = [r.join <= 0.0 for _, _, r in robots]
    return world


def _shots(scenario: Scenario, field: Field, world: World, robots: list[Placement]) -> ShotRunner | None:
    """The scenario's shot suite, begun (its defenders: the robots of the team defending the goal)."""
    if scenario.shots is None:
        return None
    goal = next(g for g in field.goals if g.name == scenario.shots.goal)
    defenders = [scenario.teams[t].name == goal.defended_by for t, _, _ in robots]
    shots = ShotRunner(scenario.shots, goal, world, np.array(defenders))
    shots.begin()
    return shots
