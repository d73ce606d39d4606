"""Teams as the engine runs them: each robot's controller (anything that follows `Controller`), the
team's blackboard, and whether the native kernel runs the team (all its controllers follow
`NativeController` and the sensor frame has every sensor they read).
"""

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, TypeGuard

import numpy as np

from sim import native
from sim.arrays import Bools
from sim.blackboard import NativeBlackboard, TeamBlackboard
from sim.frame import InputLayout, SensorValue
from sim.scenario import Scenario, TeamEntry


class Controller(Protocol):
    """One robot's behavior system as the simulator drives it, once per cycle."""

    monitor: Any  # a JSON-able description of the states (for the trace and the viewer), or None

    def reset(self) -> None: ...

    def step(
        self, sensors: Mapping[str, SensorValue], mates: Mapping[str, Sequence[float]] | None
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
    INPUT_LAYOUT: InputLayout
    PUBLIC: tuple[str, ...]

    def native_member(self) -> dict[str, int]: ...


ControllerFactory = Callable[[TeamEntry, int], Controller]
Blackboard = TeamBlackboard | NativeBlackboard


@dataclass
class Team:
    """A team's robots in world order (`start` .. `start + size`), its blackboard and, when the
    native kernel runs them, the input layout and row width of each (None: the generic path)."""

    index: int
    name: str
    start: int
    size: int
    board: Blackboard
    layouts: list[tuple[InputLayout, int]] | None

    @property
    def robots(self) -> range:
        """The team's robots as indices into the world's arrays."""
        return range(self.start, self.start + self.size)


def build_teams(
    scenario: Scenario,
    controllers: Sequence[Controller],
    active: Bools,
    frame_names: Iterable[str],
    cycle: float,
    rng: np.random.Generator,
) -> list[Team]:
    """The scenario's teams over `controllers` (one per robot, in world order: team by team), each
    with a blackboard that knows its members' public values and who is off the field (`active`);
    the teams share the communication stream `rng`, drawn from in team order."""
    names = set(frame_names)
    c = scenario.comm
    teams: list[Team] = []
    start = 0
    for t, entry in enumerate(scenario.teams):
        members = range(start, start + len(entry.robots))
        inputs = [native_input(controllers[j], names) for j in members]
        layouts = [f for f in inputs if f is not None]
        on_kernel = bool(members) and native.enabled() and len(layouts) == len(inputs)
        kind = NativeBlackboard if on_kernel else TeamBlackboard
        board = kind(len(entry.robots), cycle, c.latency, c.loss, rng, c.stale)
        for i, j in enumerate(members):
            board.declare(controllers[j].public())
            if not active[j]:
                board.leave(i)
        teams.append(Team(t, entry.name, start, len(members), board, layouts if on_kernel else None))
        start += len(members)
    return teams


def is_native(ctrl: Controller) -> TypeGuard[NativeController]:
    """Whether `ctrl` offers what the native kernel needs to run it (see NativeController)."""
    return bool(getattr(ctrl, "FAST", False)) and hasattr(ctrl, "native_member")


def native_input(ctrl: Controller, frame_names: set[str]) -> tuple[InputLayout, int] | None:
    """(input layout, row width) when the native kernel can run `ctrl` (NativeController)."""
    if not is_native(ctrl):
        return None
    layout = tuple((str(name), int(offset), int(size)) for name, offset, size in ctrl.INPUT_LAYOUT)
    if not all(name in frame_names for name, _, _ in layout):
        return None  # a sensor the frame lacks keeps its value: the generic step does that
    return layout, max((offset + size for _, offset, size in layout), default=0)
