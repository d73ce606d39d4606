"""The fixed-step loop of DDSim: sensors, controllers, team communication, world, referee, shots.

Controllers are anything that follows `Controller` (the generated Python module, the generated
C++ through ctypes, or a plain class in a test); the engine gets them from a factory
`controller_factory(team, robot_index)` given by the caller, one per robot.
"""

import ctypes
import math
import time as clock
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from math import isfinite
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from sim import native
from sim.blackboard import NativeBlackboard, TeamBlackboard
from sim.field import Field
from sim.noise import generators
from sim.platform import RobotPlatform, load_platform
from sim.referee import GoalScored, Referee
from sim.scenario import Scenario, TeamEntry
from sim.sensors import Sensors
from sim.shots import ShotResult, ShotRunner
from sim.trace import TraceWriter
from sim.world import World

ACTUATORS = ("u", "w", "kick")
IDLE = (0.0, 0.0, 0.0)  # the command row of a robot that is not on the field


class Controller(Protocol):
    """One robot's behavior system as the simulator drives it, once per cycle."""

    monitor: Any  # a JSON-able description of the states (for the trace and the viewer), or None

    def reset(self) -> None: ...

    def step(
        self, sensors: Mapping[str, Any], mates: Mapping[str, Sequence[float]] | None
    ) -> Mapping[str, float]: ...

    def public(self) -> Mapping[str, float]: ...

    def trace(self) -> Sequence[float]: ...


class NativeController(Controller, Protocol):
    """What a compiled controller offers so that the simulator's kernel runs it (the C++
    controllers do): the engine runs a team whose controllers all offer it, on the native kernel,
    in one call per cycle (`dds_team_cycle`: blackboard, controller cycles, commands), when the
    sensor frame has every sensor of `INPUT_LAYOUT`.

    - `INPUT_LAYOUT`: the sensors as one flat float64 row, (name, offset, size) per sensor (the
      engine packs every robot's readings into a buffer of such rows each cycle);
    - `native_member()`: the fields of `TeamMember` in sim/native/board.cpp that the controller
      owns (its handle, the address of its `ddc_cycle_out`, its buffers, the actuator indices of
      u, w and kick).
    It must give exactly what `step`, `public` and `trace` give for the same readings and mates."""

    FAST: bool
    INPUT_LAYOUT: tuple[tuple[str, int, int], ...]
    PUBLIC: tuple[str, ...]

    def native_member(self) -> dict[str, int]: ...


ControllerFactory = Callable[[TeamEntry, int], Controller]


class MissingActuator(Exception):
    """A controller's outputs lack an actuator (turned into a ControllerFault)."""


class ControllerFault(Exception):
    """A controller raised or produced a value that is not a finite number; the run stopped."""

    def __init__(self, team: str, robot: int, cycle: int, time: float, what: str, value: Any = None):
        super().__init__(team, robot, cycle, what)
        self.team, self.robot, self.cycle, self.time, self.what, self.value = (
            team,
            robot,
            cycle,
            time,
            what,
            value,
        )
        self.trace_path: Path | None = None

    def __str__(self) -> str:
        text = f"controller of {self.team} robot {self.robot} at cycle {self.cycle} (t = {self.time:.2f} s): {self.what}"
        return text if self.value is None else f"{text} = {self.value!r}"

    def public(self) -> dict:
        return {
            "team": self.team,
            "robot": self.robot,
            "cycle": self.cycle,
            "time": self.time,
            "what": self.what,
        }


@dataclass
class RunResult:
    metrics: dict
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
    ):
        self.scenario, self.field = scenario, field
        self.platform = platform or load_platform()
        self.trace_path = Path(trace_path) if trace_path else None
        self.dt = scenario.cycle
        self.total_cycles = round(scenario.seconds / self.dt)
        streams = generators(scenario.seed)
        # (team index, robot index in team, robot entry) for every robot, in world order.
        self.robots = [(t, i, r) for t, team in enumerate(scenario.teams) for i, r in enumerate(team.robots)]
        self.world = World(
            field,
            self.platform,
            [r.pose for _, _, r in self.robots],
            [t for t, _, _ in self.robots],
            [team.name for team in scenario.teams],
            self.dt,
        )
        self.world.place_ball(scenario.ball.pos, scenario.ball.vel)
        self.world.active[:] = [r.join <= 0.0 for _, _, r in self.robots]
        self._next_change = 0.0  # time of the next join or leave
        self.sensors = Sensors(
            self.world, streams["sensors"] if scenario.noise else None, self.platform.vision
        )
        self.referee = Referee(self.world)
        self.controllers = [controller_factory(scenario.teams[t], i) for t, i, _ in self.robots]
        for ctrl in self.controllers:
            ctrl.reset()
        widths = [len(ctrl.trace()) for ctrl in self.controllers]
        self.writer = TraceWriter(self.total_cycles, len(self.robots), widths, len(field.goals))
        self._state_columns = np.arange(self.writer.states.shape[2]) < np.array(widths)[:, None]
        frame_names = set(self.sensors.names)
        c = scenario.comm
        self.blackboards: list[TeamBlackboard | NativeBlackboard] = []
        self._teams: list[_Team] = []
        for t, team in enumerate(scenario.teams):
            members = [j for j, (tj, _, _) in enumerate(self.robots) if tj == t]
            layouts = [_native_input(self.controllers[j], frame_names) for j in members]
            on_kernel = bool(members) and native.enabled() and all(f is not None for f in layouts)
            kind = NativeBlackboard if on_kernel else TeamBlackboard
            board = kind(len(team.robots), self.dt, c.latency, c.loss, streams["comm"], c.stale)
            for j in members:
                board.declare(self.controllers[j].public())
                if not self.world.active[j]:
                    board.leave(self.robots[j][1])
            self.blackboards.append(board)
            self._teams.append(
                _Team(t, members[0] if members else 0, len(members), layouts if on_kernel else None)
            )
        self._command = np.zeros((len(self.robots), 3))  # (u, w, kick) per robot, filled in place
        self._native = _NativeStage(self) if any(team.layouts for team in self._teams) else None
        self._finite = np.empty(self.writer.states.shape[1:], dtype=bool)
        self._checked: tuple[bytes, np.ndarray] | None = None
        self.teams_scored = [g.defended_by for g in field.goals]
        self.shots: ShotRunner | None = None
        if scenario.shots is not None:
            goal = next(g for g in field.goals if g.name == scenario.shots.goal)
            defenders = [scenario.teams[t].name == goal.defended_by for t, _, _ in self.robots]
            self.shots = ShotRunner(scenario.shots, goal, self.world, np.array(defenders))
            self.shots.begin()
        self.cycle = 0
        self.fault: ControllerFault | None = None
        self.frame = None
        self._wall = 0.0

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
        if self._native is not None:
            self._native.pack(frame)
        states: list = [None] * w.n
        try:
            readings = None  # per-robot dictionaries, only built for the teams off the kernel
            for team in self._teams:
                if team.layouts is not None:
                    self._native.run(team, k)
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
            bad = ~np.isfinite(self.writer.states[k]) & self._state_columns & w.active[:, None]
            self.fault = self._state_fault(bad, k)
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

    def _run_team(self, team: "_Team", readings: list[dict], states: list, k: int) -> None:
        """The generic path of a team: step, public and trace of each robot through Python."""
        rows = []  # one numpy assignment for all commands: a row at a time costs more
        active = self.world.active.tolist()
        for j in range(team.start, team.start + team.size):
            if not active[j]:
                rows.append(IDLE)
                continue
            row, states[j] = self._run_controller(j, team.index, self.robots[j][1], readings[j], k)
            rows.append(row)
        if rows:
            self._command[team.start : team.start + team.size] = rows

    def _run_controller(self, j: int, t: int, i: int, reading: dict, k: int):
        ctrl = self.controllers[j]
        board = self.blackboards[t]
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
            team = self.scenario.teams[t].name
            raise ControllerFault(team, i, k, k * self.dt, f"actuator {missing.args[0]} missing") from None
        except Exception as error:
            team = self.scenario.teams[t].name
            raise ControllerFault(
                team, i, k, k * self.dt, f"raised {type(error).__name__}: {error}"
            ) from error
        if not (isfinite(row[0]) and isfinite(row[1]) and isfinite(row[2])):
            self._actuator_fault(t, i, k, row)
        return row, values

    def _actuator_fault(self, t: int, i: int, k: int, row) -> None:
        name = next(n for n, v in zip(ACTUATORS, row, strict=True) if not math.isfinite(v))
        value = row[ACTUATORS.index(name)]
        raise ControllerFault(self.scenario.teams[t].name, i, k, k * self.dt, f"actuator {name}", value)

    def _checked_columns(self) -> np.ndarray:
        """The state columns the NaN check looks at: those of the active robots (cached per `active`)."""
        key = self.world.active.tobytes()
        if self._checked is None or self._checked[0] != key:
            self._checked = (key, self._state_columns & self.world.active[:, None])
        return self._checked[1]

    def _state_fault(self, bad: np.ndarray, k: int) -> ControllerFault:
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

    def metrics(self) -> dict:
        seconds = self.cycle * self.dt
        wall = self._wall
        shots = self.shots.summary() if self.shots else {"total": 0, "on_target": 0, "saved": 0, "goals": 0}
        metrics = {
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


@dataclass
class _Team:
    """A team's robots in world order (start .. start + size) and, when the native kernel runs
    them, the input layout and row width of each (None: the generic path)."""

    index: int
    start: int
    size: int
    layouts: list[tuple] | None


class _NativeStage:
    """The teams of compiled controllers on the native kernel: every robot's readings packed into a
    persistent buffer per input layout, and per team one `dds_team_cycle` call per cycle."""

    def __init__(self, engine: "Engine"):
        self.engine = engine
        self._lib = native.library()
        world, states = engine.world, engine.writer.states
        # States, commands and the active flags stay where they are: their addresses are taken once.
        self._keep = (states, engine._command, world.active)
        teams = [team for team in engine._teams if team.layouts is not None]
        shapes = dict.fromkeys(f for team in teams for f in team.layouts)
        self.buffers = {(layout, width): np.zeros((world.n, width)) for layout, width in shapes}
        self._members: dict[int, tuple] = {}
        for team in teams:
            board = engine.blackboards[team.index]
            members = (native.TeamMember * team.size)()
            names = []
            for m, j in enumerate(range(team.start, team.start + team.size)):
                ctrl = engine.controllers[j]
                layout, width = team.layouts[m]
                buffer = self.buffers[(layout, width)]
                names.append(board.columns(ctrl.PUBLIC))
                fields = ctrl.native_member()
                fields["inputs"] = buffer.ctypes.data + j * buffer.strides[0]
                fields["trace"] = states.ctypes.data + j * states.strides[1]
                fields["names"] = names[-1].ctypes.data
                for name, value in fields.items():
                    setattr(members[m], name, value)
            self._members[team.index] = (
                board.address,
                ctypes.addressof(members),
                members,
                names,
                world.active.ctypes.data + team.start * world.active.strides[0],
                engine._command.ctypes.data + team.start * engine._command.strides[0],
            )
        self._trace_stride = states.strides[0]

    def pack(self, frame) -> None:
        for (layout, _), buffer in self.buffers.items():
            frame.pack_into(layout, buffer)

    def run(self, team: _Team, k: int) -> None:
        engine = self.engine
        if engine.world.active is not self._keep[2]:
            raise RuntimeError("world.active was replaced: the native stage holds its address")
        board, members, *_, active, commands = self._members[team.index]
        bad = self._lib.dds_team_cycle(board, k, members, team.size, active, self._trace_stride, commands)
        if bad >= 0:
            j = team.start + bad
            engine._actuator_fault(team.index, engine.robots[j][1], k, engine._command[j].tolist())


def _native_input(ctrl: Any, frame_names: set[str]) -> tuple | None:
    """(input layout, row width) when the native kernel can run `ctrl` (NativeController)."""
    if not getattr(ctrl, "FAST", False) or not hasattr(ctrl, "native_member"):
        return None
    layout = tuple((str(name), int(offset), int(size)) for name, offset, size in ctrl.INPUT_LAYOUT)
    if not all(name in frame_names for name, _, _ in layout):
        return None  # a sensor the frame lacks keeps its value: the generic step does that
    return layout, max((offset + size for _, offset, size in layout), default=0)


def state_name(monitor: Any, index: int) -> str:
    """The name of state `index` from a monitor description ({"states": [{"name": ...}, ...]}), if any."""
    try:
        entry = monitor["states"][index]
        return str(entry["name"] if isinstance(entry, Mapping) else entry)
    except (TypeError, KeyError, IndexError):
        return f"[{index}]"
