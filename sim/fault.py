"""Controller faults: a controller that raised, lacks an actuator or produced a value that is not a
finite number stops the run with a `ControllerFault` naming team, robot, cycle and what went wrong.
"""

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, TypedDict

ACTUATORS = ("u", "w", "kick")


class FaultPublic(TypedDict):
    """A fault as the run's metrics and the trace's meta report it."""

    team: str
    robot: int
    cycle: int
    time: float
    what: str


class MissingActuator(Exception):
    """A controller's outputs lack an actuator (turned into a ControllerFault)."""


class ControllerFault(Exception):
    """A controller raised or produced a value that is not a finite number; the run stopped."""

    def __init__(
        self, team: str, robot: int, cycle: int, time: float, what: str, value: float | None = None
    ) -> None:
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

    def public(self) -> FaultPublic:
        return {
            "team": self.team,
            "robot": self.robot,
            "cycle": self.cycle,
            "time": self.time,
            "what": self.what,
        }


def actuator_fault(team: str, robot: int, cycle: int, time: float, row: Sequence[float]) -> ControllerFault:
    """The fault of a command row (u, w, kick) with a value that is not finite: the first such
    actuator, e.g. `(0.1, nan, 0.0)` gives "actuator w" = nan."""
    name = next(n for n, v in zip(ACTUATORS, row, strict=True) if not math.isfinite(v))
    return ControllerFault(team, robot, cycle, time, f"actuator {name}", row[ACTUATORS.index(name)])


def state_name(monitor: Any, index: int) -> str:
    """The name of state `index` from a monitor description ({"states": [{"name": ...}, ...]}), if any."""
    # Any: a controller's monitor is whatever JSON it describes itself with; a shape that does not
    # fit gives the index instead (the except below).
    try:
        entry = monitor["states"][index]
        return str(entry["name"] if isinstance(entry, Mapping) else entry)
    except (TypeError, KeyError, IndexError):
        return f"[{index}]"
