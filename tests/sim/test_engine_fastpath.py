"""The native team stage (sim.native_stage, for teams of sim.teams.NativeController such as the
compiled C++ controllers): packed sensor rows, the native blackboard and the controllers' cycles
in one kernel call per team; it gives byte for byte the trace of the generic step/public/trace
path with the Python blackboard, and generic teams keep working beside it."""

from __future__ import annotations

import numpy as np
import pytest

from sim import teams as teams_module
from sim.blackboard import NativeBlackboard, TeamBlackboard
from sim.controllers import controller_factory
from sim.engine import Engine
from sim.scenario import load_scenario, scenario_path
from sim.trace import read_trace

pytest.importorskip("codegen.targets.cpp.controller")


def _engine(tmp_path, name, seconds=3.0, native=lambda team: True, monkeypatch=None, changes=None):
    """The match with C++ controllers; `native(team index)` says which teams the kernel may run;
    `changes(scenario)` may edit the scenario first."""
    path = scenario_path("match-4v4")
    scenario, field = load_scenario(path, {"seconds": seconds})
    if changes is not None:
        changes(scenario)
    factory = controller_factory(scenario, path, "cpp")
    if monkeypatch is not None:
        names = {team.name: t for t, team in enumerate(scenario.teams)}
        made = {}

        def tagged(team, i):
            ctrl = factory(team, i)
            made[id(ctrl)] = names[team.name]
            return ctrl

        real = teams_module.native_input
        monkeypatch.setattr(
            teams_module,
            "native_input",
            lambda ctrl, frame: real(ctrl, frame) if native(made[id(ctrl)]) else None,
        )
        engine = Engine(scenario, field, tagged, trace_path=tmp_path / f"{name}.npz")
        monkeypatch.undo()
        return engine
    return Engine(scenario, field, factory, trace_path=tmp_path / f"{name}.npz")


def test_the_native_stage_gives_the_generic_trace_byte_for_byte(tmp_path, monkeypatch):
    fast = _engine(tmp_path, "fast")
    slow = _engine(tmp_path, "slow", native=lambda team: False, monkeypatch=monkeypatch)
    assert all(isinstance(b, NativeBlackboard) for b in fast.blackboards)
    assert all(isinstance(b, TeamBlackboard) for b in slow.blackboards) and slow.native is None
    a, b = fast.run(), slow.run()
    assert a.fault is None and b.fault is None and a.metrics["score"] == b.metrics["score"]
    assert (tmp_path / "fast.npz").read_bytes() == (tmp_path / "slow.npz").read_bytes()


def test_native_and_generic_teams_mix_in_one_match(tmp_path, monkeypatch):
    """Yellow on the generic path (as a team of Python or scripted controllers would be)."""
    reference = _engine(tmp_path, "reference")
    mixed = _engine(tmp_path, "mixed", native=lambda team: team == 0, monkeypatch=monkeypatch)
    assert [team.layouts is not None for team in mixed.teams] == [True, False]
    reference.run(), mixed.run()
    ta, tb = read_trace(tmp_path / "reference.npz"), read_trace(tmp_path / "mixed.npz")
    for key in ("poses", "ball", "states", "active", "score"):
        assert np.array_equal(ta[key], tb[key], equal_nan=True), key


def test_robots_joining_and_leaving_a_native_team_give_the_generic_trace(tmp_path, monkeypatch):
    def substitutes(scenario):  # blue's robot 2 leaves at 1 s, yellow's robot 3 comes on at 0.5 s
        blue, yellow = scenario.teams[0].robots, scenario.teams[1].robots
        blue[2].leave, yellow[3].join = 1.0, 0.5

    fast = _engine(tmp_path, "fast", changes=substitutes)
    slow = _engine(tmp_path, "slow", native=lambda team: False, monkeypatch=monkeypatch, changes=substitutes)
    assert fast.native is not None and slow.native is None
    fast.run(), slow.run()
    trace = read_trace(tmp_path / "fast.npz")
    assert not trace["active"][:, 7][:25].any() and trace["active"][:, 7][25:].all()
    assert trace["active"][:, 2][:50].all() and not trace["active"][:, 2][50:].any()
    assert (tmp_path / "fast.npz").read_bytes() == (tmp_path / "slow.npz").read_bytes()


def test_a_generic_step_after_native_cycles_keeps_the_sensors_it_is_not_given(tmp_path, monkeypatch):
    fast = _engine(tmp_path, "fast", seconds=0.2)
    slow = _engine(tmp_path, "slow", seconds=0.2, native=lambda team: False, monkeypatch=monkeypatch)
    for _ in range(5):
        fast.step(), slow.step()
    a, b = fast.controllers[1], slow.controllers[1]
    reading = slow.frame.robots(lists=True)[1]
    partial = {"ball_seen": reading["ball_seen"]}  # the other sensors keep their last values
    mates = {name: [0.5] for name in a.PUBLIC}
    assert a.step(partial, mates) == b.step(partial, mates)
    assert a.trace() == b.trace()


def test_packed_rows_hold_each_robots_readings(tmp_path):
    engine = _engine(tmp_path, "unused", seconds=0.2)
    engine.step()
    frame = engine.frame
    for j, reading in enumerate(frame.robots(lists=True)):
        layout, width = engine.teams[0 if j < 4 else 1].layouts[j % 4]
        packed = engine.native.buffers[(layout, width)]
        for name, offset, size in layout:
            value = reading[name]
            expected = [float(v) for v in value] if isinstance(value, list) else [float(value)]
            assert packed[j, offset : offset + size].tolist() == expected, name


def test_an_actuator_fault_on_the_native_stage_names_robot_cycle_and_actuator(tmp_path):
    engine = _engine(tmp_path, "t", seconds=1.0)
    for _ in range(7):
        assert engine.step()
    engine.controllers[5].set_param("K_W", float("nan"))  # yellow robot 1 (a field player) turns NaN
    result = engine.run()
    fault = result.fault
    assert fault is not None and (fault.team, fault.robot, fault.cycle) == ("yellow", 1, 7)
    assert fault.what == "actuator w" and np.isnan(fault.value)
    trace = read_trace(tmp_path / "t.npz")
    assert len(trace["time"]) == 7 and np.isfinite(trace["states"][:, 5, :3]).all()


def test_a_state_fault_on_the_native_stage_names_robot_cycle_and_state(tmp_path):
    engine = _engine(tmp_path, "t", seconds=1.0)
    run = engine.native.run

    def poisoned(team, k):  # a state that is not finite in the row the kernel wrote
        run(team, k)
        if k == 7 and team.index == 1:
            engine.writer.states[k, 5, 2] = np.inf

    engine.native.run = poisoned
    result = engine.run()
    fault = result.fault
    assert fault is not None and (fault.team, fault.robot, fault.cycle) == ("yellow", 1, 7)
    name = engine.controllers[5].monitor["states"][2]["name"]
    assert fault.what == f"state {name}" and fault.value == np.inf
    trace = read_trace(tmp_path / "t.npz")
    assert len(trace["time"]) == 7 and np.isfinite(trace["states"][:, 5, :3]).all()
