"""Software in the loop (`sim.robot_process`): every robot as the generated C++ robot program in
its own process, in lock step over TCP, team messages over TCP between the processes, the trace
from the monitoring streams; the same trace as the in-process run with `controller: cpp`."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sim import robot_process
from sim.controllers import controller_factory
from sim.engine import Engine
from sim.robot_process import RobotFleet
from sim.scenario import load_scenario, scenario_path
from tests.sim.conftest import make_scenario, team

pytestmark = pytest.mark.slow

ARRAYS = ("time", "poses", "ball", "active", "score", "states")


def _comm(scenario, latency, loss):
    return scenario.model_copy(
        update={"comm": scenario.comm.model_copy(update={"latency": latency, "loss": loss})}
    )


def shipped(name: str, seconds: float | None = None, comm=None):
    path = scenario_path(name)
    scenario, field = load_scenario(path, {"seconds": seconds} if seconds else {})
    return (_comm(scenario, *comm) if comm else scenario), field, path


def in_process(scenario, field, path, tmp_path):
    engine = Engine(
        scenario, field, controller_factory(scenario, path, "cpp"), trace_path=tmp_path / "in.npz"
    )
    result = engine.run()
    assert result.fault is None, result.fault
    return engine, np.load(result.trace_path)


def robot_processes(scenario, field, path, tmp_path, fleet_class=RobotFleet):
    fleet = fleet_class(scenario, path)
    try:
        engine = fleet.engine(field, trace_path=tmp_path / "procs.npz")
        result = engine.run()
    finally:
        fleet.close()
    assert all(r.proc.poll() is not None for r in engine.controllers)  # nothing left running
    return engine, result, np.load(result.trace_path)


def assert_same_trace(a, b):
    for key in ARRAYS:
        assert a[key].shape == b[key].shape, key
        # bit for bit, NaN == NaN (the states are NaN-padded)
        assert np.array_equal(a[key].view(np.uint8), b[key].view(np.uint8)) or np.array_equal(
            a[key], b[key], equal_nan=True
        ), key
    assert str(a["meta"]) == str(b["meta"])


class CountingFleet(RobotFleet):
    """Counts the mates the simulator named, so a test sees that messages did travel."""

    named = 0

    def mates_line(self, t, index, program):
        line = super().mates_line(t, index, program)
        CountingFleet.named += len(line.split()[1:]) // 2
        return line


class DeafFleet(RobotFleet):
    """Robot processes that never take a mate's message: the control that shows they matter."""

    def mates_line(self, t, index, program):
        return "MATES\n" if program.public else ""


def test_penalty_gives_the_in_process_trace(tmp_path):
    scenario, field, path = shipped("penalty")
    _, want = in_process(scenario, field, path, tmp_path)
    engine, result, got = robot_processes(scenario, field, path, tmp_path)
    assert result.metrics["shots"]["total"] == 30 and engine.cycle > 2000  # the whole shot suite
    assert_same_trace(want, got)


@pytest.mark.parametrize("comm", [(0.0, 0.0), (0.1, 0.05)], ids=["latency-0", "latency-0.1-loss-0.05"])
def test_match_4v4_gives_the_in_process_trace(tmp_path, comm):
    scenario, field, path = shipped("match-4v4", 4.0, comm)
    _, want = in_process(scenario, field, path, tmp_path)
    CountingFleet.named = 0
    _, _, got = robot_processes(scenario, field, path, tmp_path, CountingFleet)
    assert CountingFleet.named > 1000  # the field players heard each other over TCP
    assert_same_trace(want, got)


def test_without_team_messages_the_match_differs(tmp_path):
    # The equivalence above is not vacuous: the field players' traces depend on their mates.
    scenario, field, path = shipped("match-4v4", 4.0, (0.0, 0.0))
    _, want = in_process(scenario, field, path, tmp_path)
    _, _, got = robot_processes(scenario, field, path, tmp_path, DeafFleet)
    assert not np.array_equal(want["states"], got["states"], equal_nan=True)


def test_joins_and_leaves_give_the_in_process_trace(tmp_path):
    players = [
        [-1.0, 0.0, 0.0],
        {"pose": [-2.0, 1.0, 0.0], "join": 0.5},
        {"pose": [-2.0, -1.0, 0.0], "leave": 1.0},
        {"pose": [-1.5, 0.5, 0.0], "join": 0.3, "leave": 1.2},
    ]
    scenario, field = make_scenario(
        [team("blue", players, model="examples/field_player.yaml")],
        seconds=2.0,
        noise=True,
        comm={"latency": 0.0, "loss": 0.0},
        ball={"pos": [0.5, 0.3], "vel": [0.0, 0.0]},
    )
    _, want = in_process(scenario, field, None, tmp_path)
    _, _, got = robot_processes(scenario, field, None, tmp_path)
    assert not want["active"].all() and want["active"][-1].sum() == 2
    assert_same_trace(want, got)


def test_a_robot_that_dies_is_named_with_its_cycle_and_the_run_stops(tmp_path):
    scenario, field, path = shipped("match-4v4", 2.0)
    fleet = RobotFleet(scenario, path)
    try:
        engine = fleet.engine(field)
        for _ in range(10):
            assert engine.step()
        victim = engine.controllers[5]
        victim.proc.kill()
        victim.proc.wait()
        result = engine.run()
    finally:
        fleet.close()
    fault = result.fault
    assert fault is not None and (fault.team, fault.robot, fault.cycle) == ("yellow", 1, 10)
    assert "robot program of yellow robot 1 (field_player) at cycle 10" in str(fault)
    assert "exited with -9" in str(fault)
    assert engine.writer.count == 10
    assert all(r.proc.poll() is not None for r in engine.controllers)


def test_a_missing_mate_message_is_reported_with_the_robot_stderr(tmp_path, monkeypatch):
    monkeypatch.setattr(robot_process, "LOCKSTEP_WAIT", 0.2)

    class WrongFleet(RobotFleet):
        def mates_line(self, t, index, program):
            return (
                "MATES 3 999\n"
                if self.cycle == 3 and program.name == "field_player"
                else super().mates_line(t, index, program)
            )

    scenario, field, path = shipped("match-4v4", 1.0)
    fleet = WrongFleet(scenario, path)
    try:
        result = fleet.engine(field).run()
    finally:
        fleet.close()
    text = str(result.fault)
    assert result.fault.cycle == 3 and "blue robot 1 (field_player) at cycle 3: exited with 1" in text
    assert "--lockstep-mates: cycle 3: no message of cycle 999 from mate 3 within 0.2 s" in text


def test_cli_robot_process_and_ctrl_c_leave_no_process(tmp_path, monkeypatch, capsys):
    import json

    from backend.cli import main

    assert main(["sim", "penalty", "--seconds", "2", "--robot-process", "--json"]) == 0
    via_processes = json.loads(capsys.readouterr().out)
    assert main(["sim", "penalty", "--seconds", "2", "--controller", "cpp", "--json"]) == 0
    in_proc = json.loads(capsys.readouterr().out)
    for key in ("seconds", "cycles", "score", "shots", "shot_results"):
        assert via_processes[key] == in_proc[key], key

    started = []
    start = robot_process.RobotProcess.__init__

    def recording(self, *args, **kwargs):
        start(self, *args, **kwargs)
        started.append(self)

    def interrupted(self):
        if self.cycle == 20:
            raise KeyboardInterrupt
        return step(self)

    step = Engine.step
    monkeypatch.setattr(robot_process.RobotProcess, "__init__", recording)
    monkeypatch.setattr(Engine, "step", interrupted)
    assert main(["sim", "match-4v4", "--seconds", "2", "--robot-process"]) == 130  # Ctrl-C
    assert len(started) == 8 and all(r.proc.poll() is not None for r in started)


def test_two_models_sharing_a_public_state_in_one_team_are_refused(tmp_path):
    from sim.document import ScenarioError

    source = (Path(__file__).resolve().parents[2] / "examples" / "field_player.yaml").read_text()
    other = tmp_path / "other_player.yaml"
    other.write_text(source.replace("name: field_player", "name: other_player", 1))
    players = [[-1.0, 0.0, 0.0], {"pose": [-2.0, 1.0, 0.0], "model": str(other)}]
    scenario, _ = make_scenario([team("blue", players, model="examples/field_player.yaml")])
    with pytest.raises(ScenarioError, match=r"teams\[0\].*share the public state 'ball_distance'"):
        RobotFleet(scenario)
