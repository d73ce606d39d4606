"""The engine's fast protocol (sim.engine.FastController, offered by the compiled C++ controllers):
packed sensor rows, (u, w, kick) from `step_at`, the trace written in place; it gives byte for byte
the trace of the generic step/public/trace path, and the generic path keeps working beside it."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

from sim import engine as engine_module
from sim.controllers import controller_factory
from sim.engine import Engine
from sim.scenario import load_scenario, scenario_path
from sim.trace import read_trace

pytest.importorskip("codegen.cpp_controller")


def _engine(tmp_path, name, seconds=3.0, fast=True, monkeypatch=None):
    path = scenario_path("match-4v4")
    scenario, field = load_scenario(path, {"seconds": seconds})
    factory = controller_factory(scenario, path, "cpp")
    if not fast:
        monkeypatch.setattr(engine_module, "_fast_input", lambda ctrl, names: None)
    engine = Engine(scenario, field, factory, trace_path=tmp_path / f"{name}.npz")
    if not fast:
        monkeypatch.undo()
    return engine


def test_fast_path_gives_the_generic_trace_byte_for_byte(tmp_path, monkeypatch):
    fast = _engine(tmp_path, "fast")
    slow = _engine(tmp_path, "slow", fast=False, monkeypatch=monkeypatch)
    assert all(f is not None for f in fast._fast) and all(f is None for f in slow._fast)
    a, b = fast.run(), slow.run()
    assert a.fault is None and b.fault is None and a.metrics["score"] == b.metrics["score"]
    assert (tmp_path / "fast.npz").read_bytes() == (tmp_path / "slow.npz").read_bytes()


def test_fast_and_generic_controllers_mix_in_one_match(tmp_path, monkeypatch):
    """Half the robots on the generic path (as a Python or scripted controller would be)."""
    reference = _engine(tmp_path, "reference")
    mixed = _engine(tmp_path, "mixed")
    mixed._plan = [entry if j % 2 else (*entry[:3], None, entry[4]) for j, entry in enumerate(mixed._plan)]
    assert sum(entry[3] is None for entry in mixed._plan) == 4
    reference.run(), mixed.run()
    ta, tb = read_trace(tmp_path / "reference.npz"), read_trace(tmp_path / "mixed.npz")
    for key in ("poses", "ball", "states", "active", "score"):
        assert np.array_equal(ta[key], tb[key], equal_nan=True), key


def test_step_at_equals_step_and_trace_at_equals_trace(tmp_path):
    engine = _engine(tmp_path, "unused", seconds=0.2)
    frame = engine.sensors.read()
    readings = frame.robots(lists=True)
    cls = type(engine.controllers[1])
    a, b = cls(), cls()
    layout, width = engine_module._fast_input(a, set(frame.arrays))
    packed = frame.packed(layout, width)
    assert packed.flags.c_contiguous and packed.shape == (engine.world.n, width)
    mates = {name: [0.5, -1.0] for name in cls.PUBLIC}
    for _ in range(3):
        out = a.step(readings[1], mates)
        row = b.step_at(packed.ctypes.data + packed.strides[0], mates)
        assert row == (out["u"], out["w"], out["kick"])
        assert a.public() == b.public()
        buf = np.full(cls.TRACE_SIZE + 1, np.nan)
        b.trace_at(buf.ctypes.data)
        assert buf[:-1].tolist() == a.trace() and np.isnan(buf[-1])
    # After step_at, a generic step with only some sensors keeps the others' last values.
    partial = {"ball_seen": readings[1]["ball_seen"]}
    assert a.step(partial, mates) == b.step(partial, mates)
    assert a.trace() == b.trace()


def test_packed_rows_hold_each_robots_readings(tmp_path):
    engine = _engine(tmp_path, "unused", seconds=0.2)
    frame = engine.sensors.read()
    layout, width = engine_module._fast_input(engine.controllers[0], set(frame.arrays))
    packed = frame.packed(layout, width)
    assert frame.packed(layout, width) is packed  # once per frame and layout
    for j, reading in enumerate(frame.robots(lists=True)):
        for name, offset, size in layout:
            value = reading[name]
            expected = [float(v) for v in value] if isinstance(value, list) else [float(value)]
            assert packed[j, offset : offset + size].tolist() == expected, name


def _faulty_factory(kind: str, robot: int, at: int, path: str = "cycle_at"):
    """The C++ controllers of match-4v4, one of which goes wrong at cycle `at` on the fast path
    (`path`: the whole cycle in one call, or step_at + public + trace_at)."""
    path = scenario_path("match-4v4")
    scenario, field = load_scenario(path, {"seconds": 1.0})
    inner = controller_factory(scenario, path, "cpp")
    made = []

    def factory(team, i):
        ctrl = inner(team, i)
        made.append(ctrl)
        if len(made) - 1 != robot:
            return ctrl
        cls = type(ctrl)
        cycles = [0]

        class Faulty(cls):
            __slots__ = ()

            def step_at(self, inputs, mates):
                row = super().step_at(inputs, mates)
                cycles[0] += 1
                if kind == "actuator" and cycles[0] > at:
                    return (row[0], float("nan"), row[2])
                if kind == "raise" and cycles[0] > at:
                    raise RuntimeError("boom")
                return row

            def trace_at(self, address):
                super().trace_at(address)
                if kind == "state" and cycles[0] > at:
                    np.frombuffer((ctypes.c_double * 3).from_address(address), dtype=np.float64)[2] = np.inf

            def cycle_at(self, inputs, mates, trace):
                u, w, kick, public = super().cycle_at(inputs, mates, trace)
                cycles[0] += 1
                if kind == "actuator" and cycles[0] > at:
                    w = float("nan")
                if kind == "raise" and cycles[0] > at:
                    raise RuntimeError("boom")
                if kind == "state" and cycles[0] > at:
                    np.frombuffer((ctypes.c_double * 3).from_address(trace), dtype=np.float64)[2] = np.inf
                return u, w, kick, public

        if path == "step_at":
            Faulty.cycle_at = None  # the engine falls back to step_at + public + trace_at

        faulty = Faulty()
        faulty.monitor = ctrl.monitor
        return faulty

    return scenario, field, factory


@pytest.mark.parametrize("path", ["cycle_at", "step_at"])
@pytest.mark.parametrize(
    ("kind", "what"), [("actuator", "actuator w"), ("raise", "raised RuntimeError: boom"), ("state", None)]
)
def test_faults_on_the_fast_path_name_robot_cycle_and_state(tmp_path, kind, what, path):
    scenario, field, factory = _faulty_factory(kind, robot=5, at=7, path=path)
    engine = Engine(scenario, field, factory, trace_path=tmp_path / "t.npz")
    assert engine._plan[5][3] is not None  # on the fast path
    result = engine.run()
    fault = result.fault
    assert fault is not None and (fault.team, fault.robot, fault.cycle) == ("yellow", 1, 7)
    if kind == "state":
        name = engine.controllers[5].monitor["states"][2]["name"]
        assert fault.what == f"state {name}" and fault.value == np.inf
    else:
        assert fault.what == what
    trace = read_trace(tmp_path / "t.npz")
    assert len(trace["time"]) == 7 and np.isfinite(trace["states"][:, 5, :3]).all()


def test_cycle_at_is_step_at_public_and_trace_at_in_one_call():
    import numpy as np

    from codegen.cpp_controller import load_cpp_controller
    from sim.controllers import check_model, resolve_model

    program = check_model(resolve_model("examples/field_player.yaml", None))
    one, three = load_cpp_controller(program)(), load_cpp_controller(program)()
    rng = np.random.default_rng(5)
    width = sum(size for _, _, size in one.INPUT_LAYOUT)
    for k in range(50):
        inputs = rng.uniform(0.0, 3.0, width)
        mates = {"ball_distance": list(rng.uniform(0, 5, k % 4)), "attacker": [True] * (k % 3)}
        trace_one, trace_three = np.zeros(one.TRACE_SIZE), np.zeros(three.TRACE_SIZE)
        *row, public = one.cycle_at(inputs.ctypes.data, mates, trace_one.ctypes.data)
        assert tuple(row) == three.step_at(inputs.ctypes.data, mates)
        assert public == three.public()
        three.trace_at(trace_three.ctypes.data)
        assert trace_one.tobytes() == trace_three.tobytes()
