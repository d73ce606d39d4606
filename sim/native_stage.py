"""The teams of compiled controllers on the native kernel: every robot's readings packed into a
persistent buffer per input layout, and per team one `dds_team_cycle` call per cycle (blackboard,
controller cycles, trace rows and commands written in place).
"""

import ctypes
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from sim import native
from sim.arrays import Bools, Floats
from sim.blackboard import NativeBlackboard
from sim.fault import ControllerFault
from sim.frame import InputLayout, SensorFrame
from sim.teams import Controller, Team, is_native

# (team, robot in the team, cycle, its command row) -> the fault to raise
ActuatorFault = Callable[[Team, int, int, list[float]], ControllerFault]


@dataclass
class NativeTeam:
    """The arguments of one team's `dds_team_cycle`, their addresses taken once. `members` and
    `names` are only kept alive here: the kernel reads them through those addresses."""

    board: int  # the team's NativeBlackboard
    members: int  # the TeamMember array
    active: int  # the active flag of the team's first robot
    commands: int  # the command row (u, w, kick) of the team's first robot
    member_array: ctypes.Array[native.TeamMember]
    names: list[npt.NDArray[np.int32]]  # per robot, the blackboard columns of its public values


class NativeStage:
    """Runs the kernel's teams (`teams`, each with `layouts`): `pack(frame)` once per cycle, then
    `run(team, cycle)` per team. States, commands and the active flags stay where they are (their
    addresses are taken once); `actuator_fault` names a command that is not finite."""

    def __init__(
        self,
        teams: Sequence[Team],
        controllers: Sequence[Controller],
        states: Floats,
        commands: Floats,
        active: Bools,
        actuator_fault: ActuatorFault,
    ) -> None:
        self._lib = native.library()
        self._states, self._commands, self.active = states, commands, active
        self._actuator_fault = actuator_fault
        shapes = dict.fromkeys(f for team in teams for f in _on_kernel(team)[0])
        self.buffers = {(layout, width): np.zeros((len(active), width)) for layout, width in shapes}
        self._teams = {team.index: self._native_team(team, controllers) for team in teams}
        self._trace_stride = states.strides[0]

    def _native_team(self, team: Team, controllers: Sequence[Controller]) -> NativeTeam:
        states, commands, active = self._states, self._commands, self.active
        layouts, board = _on_kernel(team)
        members = (native.TeamMember * team.size)()
        names = []
        for m, j in enumerate(team.robots):
            ctrl = controllers[j]
            if not is_native(ctrl):
                raise ValueError(f"robot {m} of team {team.name} has no compiled controller")
            names.append(board.columns(ctrl.PUBLIC))
            fields = ctrl.native_member()
            fields["inputs"] = self._row_address(self.buffers[layouts[m]], j)
            fields["trace"] = states.ctypes.data + j * states.strides[1]
            fields["names"] = names[-1].ctypes.data
            for name, value in fields.items():
                setattr(members[m], name, value)
        return NativeTeam(
            board=board.address,
            members=ctypes.addressof(members),
            active=self._row_address(active, team.start),
            commands=self._row_address(commands, team.start),
            member_array=members,
            names=names,
        )

    @staticmethod
    def _row_address(array: npt.NDArray[np.generic], row: int) -> int:
        return array.ctypes.data + row * array.strides[0]

    def pack(self, frame: SensorFrame) -> None:
        """Every robot's readings of this cycle into the buffer of each input layout."""
        for (layout, _), buffer in self.buffers.items():
            frame.pack_into(layout, buffer)

    def run(self, team: Team, cycle: int) -> None:
        """One cycle of `team` on the kernel; a command that is not finite raises its fault."""
        t = self._teams[team.index]
        bad = self._lib.dds_team_cycle(
            t.board, cycle, t.members, team.size, t.active, self._trace_stride, t.commands
        )
        if bad >= 0:
            raise self._actuator_fault(team, bad, cycle, self._commands[team.start + bad].tolist())


def _on_kernel(team: Team) -> tuple[list[tuple[InputLayout, int]], NativeBlackboard]:
    """The input layouts and the blackboard of a team the kernel runs (build_teams made them)."""
    if team.layouts is None or not isinstance(team.board, NativeBlackboard):
        raise ValueError(f"team {team.name} is not on the native kernel")
    return team.layouts, team.board
