"""The fixed-step loop of DDSim: sensors, controllers, team communication, world, referee, shots.

Controllers are anything that follows `Controller` (the generated Python module, the generated
C++ through ctypes, or a plain class in a test); the engine gets them from a factory
`controller_factory(team, robot_index)` given by the caller, one per robot.
"""

import math
import time as clock
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from math import isfinite
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from sim.blackboard import TeamBlackboard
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


class FastController(Controller, Protocol):
    """The optional fast protocol (the compiled C++ controllers offer it): the engine uses it when
    `FAST` is true and the sensor frame has every sensor of `INPUT_LAYOUT`.

    - `INPUT_LAYOUT`: the sensors as one flat float64 row, (name, offset, size) per sensor;
    - `step_at(address, mates)`: one cycle reading that row at memory address `address` (the
      engine packs all robots' readings once per cycle, `SensorFrame.packed`), giving (u, w, kick);
    - `trace_at(address)`: what `trace()` would give, written as float64s at `address` (the
      robot's row of the trace recorder), nothing returned;
    - optionally `cycle_at(inputs, mates, trace)`: step_at, public() and trace_at in one call,
      giving (u, w, kick, public values); the engine prefers it.
    It must give exactly what `step` and `trace` give for the same readings."""

    FAST: bool
    INPUT_LAYOUT: tuple[tuple[str, int, int], ...]

    def step_at(self, inputs: int, mates: Mapping[str, Sequence[float]] | None) -> tuple: ...

    def trace_at(self, address: int) -> None: ...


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
        c = scenario.comm
        self.blackboards = [
            TeamBlackboard(len(team.robots), self.dt, c.latency, c.loss, streams["comm"], c.stale)
            for team in scenario.teams
        ]
        for (t, i, _), active in zip(self.robots, self.world.active, strict=True):
            if not active:
                self.blackboards[t].leave(i)
        self.controllers = [controller_factory(scenario.teams[t], i) for t, i, _ in self.robots]
        for (t, _, _), ctrl in zip(self.robots, self.controllers, strict=True):
            ctrl.reset()
            self.blackboards[t].declare(ctrl.public())
        widths = [len(ctrl.trace()) for ctrl in self.controllers]
        self.writer = TraceWriter(self.total_cycles, len(self.robots), widths, len(field.goals))
        self._state_columns = np.arange(self.writer.states.shape[2]) < np.array(widths)[:, None]
        frame_names = set(self.sensors.names)
        self._fast = [_fast_input(ctrl, frame_names) for ctrl in self.controllers]
        states = self.writer.states  # preallocated, never replaced: the fast path writes into it
        self._states_address = states.ctypes.data
        self._states_cycle = states.strides[0]
        # Input layouts by number (a layout is a long tuple: hashing it per robot costs too much).
        self._layouts = list(dict.fromkeys(f for f in self._fast if f is not None))
        self._packed_none = [None] * len(self._layouts)
        self._plan = [
            (ctrl, t, i, None if f is None else (self._layouts.index(f), 8 * f[1]), j * states.strides[1])
            for j, ((t, i, _), ctrl, f) in enumerate(
                zip(self.robots, self.controllers, self._fast, strict=True)
            )
        ]
        self._finite = np.empty(states.shape[1:], dtype=bool)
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
        self._command = np.zeros((len(self.robots), 3))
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
        self._join_and_leave(k * self.dt)
        for board in self.blackboards:
            board.deliver(k)
        self.frame = frame = self.sensors.read()  # kept for viewers (laser rays)
        readings = None  # per-robot dictionaries, only built for controllers without the fast path
        packed = self._packed_none.copy()  # per input layout, the address of the packed readings
        fast_ok = k < self.writer.capacity  # (the fast path writes its trace row in place)
        trace_base = self._states_address + k * self._states_cycle
        boards, plan = self.blackboards, self._plan
        states = []
        rows = []  # one numpy assignment for all commands: a row at a time costs more than the rest
        for j, active in enumerate(w.active.tolist()):
            if not active:
                states.append(None)
                rows.append(IDLE)
                continue
            ctrl, t, i, fast, trace_offset = plan[j]
            try:
                if fast is None or not fast_ok:
                    if readings is None:
                        readings = frame.robots(lists=True)  # lists: the controllers convert them faster
                    row, values = self._run_controller(j, t, i, readings[j], k)
                else:
                    # The fast protocol (FastController), inline: this loop runs 8 times a cycle.
                    layout, row_bytes = fast
                    base = packed[layout]
                    if base is None:
                        base = packed[layout] = frame.packed(*self._layouts[layout]).ctypes.data
                    board = boards[t]
                    try:
                        cycle_at = getattr(ctrl, "cycle_at", None)
                        if cycle_at is not None:  # step, public values and trace in one call
                            *row, public = cycle_at(
                                base + row_bytes * j, board.mates(i, k), trace_base + trace_offset
                            )
                            board.publish(k, i, public)
                        else:
                            row = ctrl.step_at(base + row_bytes * j, board.mates(i, k))
                            board.publish(k, i, ctrl.public())
                            ctrl.trace_at(trace_base + trace_offset)
                    except Exception as error:
                        raise self._raised(t, i, k, error) from error
                    if not (isfinite(row[0]) and isfinite(row[1]) and isfinite(row[2])):
                        self._actuator_fault(t, i, k, row)
                    values = None  # already in the trace row
            except ControllerFault as fault:
                self.fault = fault
                return False
            rows.append(row)
            states.append(values)
        command = self._command
        command[:] = rows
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
        w.step(command)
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
            raise self._raised(t, i, k, error) from error
        if not (isfinite(row[0]) and isfinite(row[1]) and isfinite(row[2])):
            self._actuator_fault(t, i, k, row)
        return row, values

    def _raised(self, t: int, i: int, k: int, error: Exception) -> ControllerFault:
        """The fault of a controller whose call raised `error` (both the generic and the fast path)."""
        team = self.scenario.teams[t].name
        return ControllerFault(team, i, k, k * self.dt, f"raised {type(error).__name__}: {error}")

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


def _fast_input(ctrl: Any, frame_names: set[str]) -> tuple | None:
    """(input layout, row width) when the engine can drive `ctrl` through the fast protocol."""
    if not getattr(ctrl, "FAST", False) or not hasattr(ctrl, "step_at") or not hasattr(ctrl, "trace_at"):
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
