"""Software in the loop: every robot runs as the generated C++ robot program in its own process.

`RobotFleet(scenario, scenario_file)` checks the models as `controller: cpp` would (so that a run
with `--robot-process` and one in-process fail the same way), builds each model's robot program
once (`codegen.targets.cpp.build.build_program`, cached) and gives the engine a factory whose controllers
are `RobotProcess` adapters: one OS process each (main.cpp with platform_sim.cpp), driven over
TCP on loopback in lock step (SENSE out, ACT back), with its trace read from its monitoring
stream (--monitor). Robots of one model in one team send each other their team messages over
real TCP (--listen/--mate); with --lockstep-mates the simulator names, per cycle, which mate's
message of which cycle each robot takes: exactly what the in-process blackboard delivers.

    fleet = RobotFleet(scenario, path)
    try:
        engine = fleet.engine(field, trace_path=None)
        engine.run()
    finally:
        fleet.close()   # BYE, then terminate, then kill: no process outlives the fleet
"""

from __future__ import annotations

import contextlib
import io
import random
import socket
import struct
import subprocess
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Protocol, runtime_checkable

from codegen import ir
from codegen.targets.cpp.build import CompileError, build_program
from sim.controllers import controller_factory
from sim.document import ScenarioError
from sim.engine import Engine
from sim.field import Field
from sim.frame import SensorValue
from sim.scenario import Scenario, TeamEntry
from sim.teams import Controller

TIMEOUT = 20.0  # seconds for any answer of a robot program (a compile runs before, not during)
# How long a robot program waits for a mate's message the simulator named. It was sent before the
# simulator went on to this robot, so on loopback it is there at once; the bound catches a bug.
LOCKSTEP_WAIT = 10.0
_FRAME_HEAD = struct.Struct("<4sIII")
Numbers = float | Iterable["Numbers"]  # a sensor value: a number, or rows of them


@runtime_checkable
class CompiledController(Controller, Protocol):
    """A ctypes controller (codegen.targets.cpp.controller): its model's program and interface."""

    _program: ir.Program
    SENSORS: tuple[str, ...]
    ACTUATORS: tuple[str, ...]
    PUBLIC: tuple[str, ...]
    TRACE_SIZE: int


def _compiled(reference: Controller) -> CompiledController:
    """`reference` as the compiled controller that `controller: cpp` gives."""
    if not isinstance(reference, CompiledController):
        raise TypeError(f"{type(reference).__name__} is not a compiled (C++) controller")
    return reference


class RobotProcessError(Exception):
    """A robot program died or broke the protocol; names the robot, the cycle and its stderr."""

    def __init__(self, robot: str, cycle: int | None, what: str, stderr: str = "") -> None:
        at = f" at cycle {cycle}" if cycle is not None else ""
        tail = f"\n--- its stderr (last lines) ---\n{stderr}" if stderr.strip() else ""
        super().__init__(f"robot program of {robot}{at}: {what}{tail}")
        self.robot, self.cycle, self.what, self.stderr = robot, cycle, what, stderr


def _free_port() -> int:
    """A loopback port for a robot's team listener, which the robot binds itself a moment later.

    Taken below Linux's ephemeral range (32768 and up): the simulator's own listeners bind port 0,
    and the kernel could hand one of them a port picked here before the robot binds it.
    """
    pick = random.SystemRandom()
    for _ in range(200):
        port = pick.randrange(20000, 32768)
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise OSError("no free loopback port between 20000 and 32767 for a robot's team messages")


def _listener() -> socket.socket:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(1)
    return s


class RobotProcess:
    """One robot program behind the engine's `Controller` seam."""

    def __init__(
        self,
        fleet: RobotFleet,
        name: str,
        team: int,
        index: int,
        reference: CompiledController,
        argv: list[str],
    ) -> None:
        self.fleet, self.name, self.team, self.index = fleet, name, team, index
        self.monitor = reference.monitor
        self.program = reference._program
        self.sensors = reference.SENSORS
        self.actuators = reference.ACTUATORS
        self.width = reference.TRACE_SIZE
        spans = {s.name: (s.offset, s.type.size) for s in self.program.trace_layout()}
        self._public = [(n, spans[n][0]) for n in reference.PUBLIC]
        self._values = list(reference.trace())  # the reset state, until the first frame
        self._reset_pending = False
        self._sim, self._mon = _listener(), _listener()
        self._stderr = tempfile.TemporaryFile()  # noqa: SIM115 (closed in close())
        argv = [*argv, "--sim", f"127.0.0.1:{self._sim.getsockname()[1]}"]
        argv += ["--monitor", f"127.0.0.1:{self._mon.getsockname()[1]}", "--quiet"]
        self.proc = subprocess.Popen(
            argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=self._stderr
        )
        self._link: socket.socket | None = None
        self._reader: io.BufferedReader | None = None
        self._monitor_link: socket.socket | None = None
        self._monitor_reader: io.BufferedReader | None = None

    # --- the link -----------------------------------------------------------------------------

    def connect(self) -> None:
        """Accepts the robot's simulator and monitor connections and checks its HELLO."""
        link = self._accept(self._sim, "connect to the simulator")
        self._link, self._reader = link, link.makefile("rb")
        hello = self._line(None).split()
        n_values = sum(s.type.size for s in self.program.trace_layout() if s.name in set(self.sensors))
        want = ["HELLO", self.program.name, self.program.revision, str(n_values), str(len(self.actuators))]
        if hello != want:
            raise self._error(None, f"said {' '.join(hello)!r}, expected {' '.join(want)!r}")
        self._monitor_link = self._accept(self._mon, "connect to the monitor")
        self._monitor_reader = self._monitor_link.makefile("rb")

    def _accept(self, listener: socket.socket, what: str) -> socket.socket:
        listener.settimeout(0.1)
        for _ in range(int(TIMEOUT / 0.1)):
            try:
                conn, _ = listener.accept()
            except TimeoutError:
                if self.proc.poll() is not None:
                    raise self._error(
                        None, f"exited with {self.proc.returncode} before it could {what}"
                    ) from None
                continue
            conn.settimeout(TIMEOUT)
            conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            return conn
        raise self._error(None, f"did not {what} within {TIMEOUT:.0f} s")

    def _line(self, cycle: int | None) -> str:
        if self._reader is None:
            raise self._error(cycle, "is not connected")
        try:
            line = self._reader.readline()
        except OSError as exc:
            raise self._error(cycle, f"no answer ({exc})") from None
        if not line.endswith(b"\n"):
            raise self._error(cycle, self._gone())
        return line.decode()

    def _gone(self) -> str:
        try:
            code = self.proc.wait(timeout=2.0)
        except subprocess.TimeoutExpired:
            return "closed its connection"
        return f"exited with {code}"

    def stderr_tail(self, lines: int = 15) -> str:
        """The last lines the robot program wrote to stderr."""
        self._stderr.seek(0)
        text = self._stderr.read().decode(errors="replace")
        return "\n".join(text.splitlines()[-lines:])

    def _error(self, cycle: int | None, what: str) -> RobotProcessError:
        return RobotProcessError(self.name, cycle, what, self.stderr_tail())

    # --- the Controller seam ------------------------------------------------------------------

    def reset(self) -> None:
        self._reset_pending = True  # sent with the next SENSE, as the next step sees it in-process

    def step(
        self, sensors: Mapping[str, SensorValue], mates: Mapping[str, Sequence[float]] | None
    ) -> dict[str, float]:
        """One lock step: this cycle's mates and readings out (SENSE), the actuators back (ACT)."""
        k = self.fleet.cycle
        parts = []
        if self._reset_pending:
            parts.append("RESET\n")
            self._reset_pending = False
        parts.append(self.fleet.mates_line(self.team, self.index, self.program))
        values = []
        for name in self.sensors:
            if name not in sensors:
                raise self._error(k, f"the simulator gives no sensor {name!r}")
            value = sensors[name]
            values.append(_text(value))
        parts.append(f"SENSE {k} {' '.join(values)}\n")
        if self._link is None:
            raise self._error(k, "is not connected")
        try:
            self._link.sendall("".join(parts).encode())
        except OSError as exc:
            raise self._error(k, f"cannot send ({exc}); {self._gone()}") from None
        reply = self._line(k).split()
        if reply[:2] != ["ACT", str(k)] or len(reply) != 2 + len(self.actuators):
            raise self._error(k, f"answered {' '.join(reply)[:200]!r} to SENSE {k}")
        self._read_frame(k)
        return {name: float(v) for name, v in zip(self.actuators, reply[2:], strict=True)}

    def _read_frame(self, k: int) -> None:
        size = 16 + 8 * self.width
        if self._monitor_reader is None:
            raise self._error(k, "has no monitoring stream")
        try:
            frame = self._monitor_reader.read(size)
        except OSError as exc:
            raise self._error(k, f"monitoring stream: {exc}") from None
        if len(frame) != size:
            raise self._error(k, f"monitoring stream ended; {self._gone()}")
        magic, version, _, n = _FRAME_HEAD.unpack_from(frame)
        if magic != b"DDMN" or version != 1 or n != self.width:
            raise self._error(k, f"monitoring frame {magic!r} version {version} with {n} values")
        self._values = list(struct.unpack_from(f"<{n}d", frame, 16))

    def public(self) -> dict[str, float]:
        return {name: self._values[offset] for name, offset in self._public}

    def trace(self) -> list[float]:
        return self._values

    def close(self) -> None:
        """BYE, then SIGTERM after a second, then SIGKILL: the process is gone when this returns."""
        if self._link is not None:
            with contextlib.suppress(OSError):
                self._link.sendall(b"BYE\n")
        try:
            self.proc.wait(timeout=1.0)
        except subprocess.TimeoutExpired:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=1.0)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        for f in (
            self._reader,
            self._monitor_reader,
            self._link,
            self._monitor_link,
            self._sim,
            self._mon,
            self._stderr,
        ):
            if f is not None:
                f.close()


def _text(value: Numbers) -> str:
    """A sensor value as SENSE numbers, arrays row-major; repr is exact through strtod."""
    if isinstance(value, Iterable):  # lists, tuples, numpy arrays
        return " ".join(_text(v) for v in value)
    return repr(float(value))


class RobotFleet:
    """The robot programs of a scenario; `factory` is the engine's controller factory."""

    def __init__(self, scenario: Scenario, scenario_file: str | Path | None = None) -> None:
        self.scenario = scenario
        self.where = scenario_file or "<scenario>"
        # The ctypes controllers check the models exactly like `controller: cpp` and give each
        # robot's program, parameters, monitor and reset state.
        self._reference = controller_factory(scenario, scenario_file, "cpp")
        self.robots: list[RobotProcess] = []
        self._by_slot: dict[tuple[int, int], RobotProcess] = {}
        self._ports: dict[int, list[int]] = {}
        self._engine: Engine | None = None
        self._executables: dict[str, Path] = {}  # by model revision: each built once
        # The program of every robot, by (team index, robot index).
        self._programs = {
            (t, i): _compiled(self._reference(entry, i))._program
            for t, entry in enumerate(scenario.teams)
            for i, _ in enumerate(entry.robots)
        }
        _check_protocols(scenario, self.where, self._programs)

    @property
    def cycle(self) -> int:
        """The engine's present cycle."""
        return self._running().cycle

    def _running(self) -> Engine:
        if self._engine is None:
            raise RuntimeError("the fleet has no engine yet (RobotFleet.engine makes it)")
        return self._engine

    def engine(self, field: Field, trace_path: str | Path | None = None) -> Engine:
        """The scenario's engine with every robot in its own process, all connected."""
        engine = Engine(self.scenario, field, self.factory, trace_path=trace_path)
        self._engine = engine
        for robot in self.robots:
            robot.connect()
        return engine

    def factory(self, team: TeamEntry, index: int) -> RobotProcess:
        """Robot `index` of `team` as a robot process (the engine's controller factory)."""
        t = self.scenario.teams.index(team)
        reference = _compiled(self._reference(team, index))
        program = reference._program
        try:
            exe = self._executables.get(program.revision) or build_program(program).path
        except CompileError as error:
            raise ScenarioError(
                self.where, [(f"teams[{t}]", f"the robot program of {program.name} did not compile: {error}")]
            ) from None
        ports = self._ports.setdefault(t, [_free_port() for _ in team.robots])
        argv = [str(exe), "--id", str(index)]
        known = {p.name for p in program.parameters}
        for k, v in team.parameters.items():
            if k in known:  # as controller_factory applies them; repr: exact through strtod
                argv += ["--param", f"{k}={float(v)!r}"]
        if program.public:
            argv += ["--listen", f"127.0.0.1:{ports[index]}", "--lockstep-mates"]
            argv += ["--mate-timeout", str(LOCKSTEP_WAIT)]
            for j, _ in enumerate(team.robots):
                if j != index and self._programs[t, j].revision == program.revision:
                    argv += ["--mate", f"127.0.0.1:{ports[j]}"]
        self._executables[program.revision] = exe
        name = f"{team.name} robot {index} ({program.name})"
        robot = RobotProcess(self, name, t, index, reference, argv)
        self.robots.append(robot)
        self._by_slot[t, index] = robot
        return robot

    def mates_line(self, t: int, index: int, program: ir.Program) -> str:
        """Which mate's message of which cycle robot `index` takes now: the blackboard's choice
        (`TeamBlackboard.mates`), restricted to the mates that speak its protocol."""
        if not program.public:
            return ""
        engine = self._running()
        board, k = engine.blackboards[t], engine.cycle
        pairs = []
        for sender, sent, _ in board.heard(index, k):
            robot = self._by_slot.get((t, sender))
            if robot is not None and robot.program.revision == program.revision:
                pairs.append(f" {sender} {sent}")
        return "MATES" + "".join(pairs) + "\n"

    def close(self) -> None:
        for robot in self.robots:
            robot.close()
        self.robots.clear()


def _check_protocols(
    scenario: Scenario, where: str | Path, programs: dict[tuple[int, int], ir.Program]
) -> None:
    """Robots of a team exchange messages only with robots of their own model (the protocol is
    per model); the in-process blackboard would also hand a robot the values of a mate of
    another model that has a public state of the same name, which a robot program cannot get."""
    for t, _ in enumerate(scenario.teams):
        seen: dict[str, str] = {}
        for p in {p.revision: p for (team, _), p in programs.items() if team == t}.values():
            for s in p.public:
                if seen.setdefault(s.name, p.revision) != p.revision:
                    raise ScenarioError(
                        where,
                        [
                            (
                                f"teams[{t}]",
                                f"models of this team share the public state {s.name!r}: "
                                "robot processes only talk to robots of their own model",
                            )
                        ],
                    )
