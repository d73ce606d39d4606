import math

import numpy as np
import pytest

from sim.engine import Engine
from sim.fault import state_name
from sim.scenario import load_scenario, scenario_path
from sim.trace import read_trace

from .conftest import make_scenario, team
from .drivers import Constant, Faulty, Kicker, Recorder

METRIC_KEYS = {"seconds", "cycles", "wall_s", "realtime_factor", "score", "shots"}


def two_teams(**entries):
    blue = team("blue", [[-2.0, 0.0, 0.0], [-2.0, 1.5, 0.0]])
    yellow = team("yellow", [[2.0, 0.0, math.pi]])
    return make_scenario([blue, yellow], **entries)


@pytest.mark.parametrize(
    ("how", "what", "value"),
    [
        ("raise", "raised ZeroDivisionError: division by zero in processor keep_goal", None),
        ("nan-u", "actuator u", "nan"),
        ("nan-state", "state u", "nan"),
    ],
)
def test_a_failing_controller_stops_the_run_with_robot_cycle_and_what_and_the_trace_so_far(
    tmp_path, how, what, value
):
    scenario, field = two_teams()

    def factory(t, i):
        return Faulty(at=10, how=how) if t.name == "yellow" else Constant()

    result = Engine(scenario, field, factory, trace_path=tmp_path / "run.npz").run()
    fault = result.fault
    assert fault is not None and (fault.team, fault.robot, fault.cycle, fault.what) == ("yellow", 0, 10, what)
    assert (value is None) == (fault.value is None)
    assert str(fault).startswith("controller of yellow robot 0 at cycle 10 (t = 0.20 s): " + what)
    assert result.metrics["cycles"] == 10 and result.metrics["fault"]["cycle"] == 10
    trace = read_trace(fault.trace_path)
    assert trace["time"].shape == (10,) and trace["poses"].shape == (10, 3, 3)
    assert trace["meta"]["fault"]["what"] == what


def test_state_names_come_from_the_monitor_description():
    assert state_name({"states": [{"name": "a"}, {"name": "phi"}]}, 1) == "phi"
    assert state_name({"states": ["a", "b"]}, 0) == "a"
    assert state_name(None, 3) == "[3]"


def test_metrics_have_the_command_line_contract(tmp_path):
    scenario, field = two_teams(seconds=1.0)
    result = Engine(scenario, field, lambda t, i: Constant(u=0.5)).run()
    m = result.metrics
    assert set(m) >= METRIC_KEYS
    assert m["seconds"] == 1.0 and m["cycles"] == 50 and m["realtime_factor"] > 0
    assert m["score"] == {"blue": 0, "yellow": 0}
    assert {"total", "on_target", "saved", "goals"} <= set(m["shots"])


def test_a_trace_holds_every_cycle_and_every_state(tmp_path):
    scenario, field = two_teams(seconds=1.0, ball={"pos": [0.0, 0.0], "vel": [1.0, 0.0]})
    result = Engine(scenario, field, lambda t, i: Constant(u=0.5, w=0.1), trace_path=tmp_path / "t.npz").run()
    trace = read_trace(result.trace_path)
    assert trace["time"].shape == (50,) and trace["time"][1] == pytest.approx(0.02)
    assert trace["poses"].shape == (50, 3, 3) and trace["ball"].shape == (50, 4)
    assert trace["states"].shape == (50, 3, 2) and (trace["states"][:, :, 0] == 0.5).all()
    assert trace["score"].shape == (50, 2) and trace["active"].all()
    assert trace["team_of_robot"].tolist() == [0, 0, 1]
    assert trace["meta"]["teams"] == ["blue", "yellow"] and len(trace["meta"]["monitors"]) == 3
    assert trace["ball"][0].tolist() == [0.0, 0.0, 1.0, 0.0]
    with np.load(result.trace_path, allow_pickle=False) as raw:  # numpy alone, no pickles
        assert set(raw.files) >= {"time", "poses", "ball", "states", "score", "meta"}


def test_a_seeded_noisy_match_gives_the_same_trace_bytes_every_run(tmp_path):
    def run(seed, name):
        scenario, field = load_scenario(scenario_path("match-4v4"), {"seconds": 2.0, "seed": seed})
        path = tmp_path / name
        Engine(scenario, field, lambda t, i: Kicker(), trace_path=path).run()
        return path.read_bytes()

    first, again, other = run(5, "a.npz"), run(5, "b.npz"), run(6, "c.npz")
    assert first == again
    assert first != other


def test_a_goal_in_a_match_scores_and_restarts(tmp_path):
    scenario, field = two_teams(seconds=3.0, ball={"pos": [3.0, 0.3], "vel": [5.0, 0.0]})
    engine = Engine(scenario, field, lambda t, i: Constant(u=0.2))
    result = engine.run()
    assert result.metrics["score"] == {"blue": 1, "yellow": 0}
    assert abs(engine.world.ball[0]) < 1.0  # restarted at the centre


def test_robots_join_and_leave_and_their_mates_see_it(tmp_path):
    blue = team(
        "blue",
        [
            [-2.0, 0.0, 0.0],
            {"pose": [-2.0, 1.0, 0.0], "join": 0.5},
            {"pose": [-2.0, -1.0, 0.0], "leave": 1.0},
        ],
    )
    scenario, field = make_scenario([blue], seconds=1.5, comm={"latency": 0.04})
    recorders = []

    def factory(t, i):
        recorders.append(Recorder())
        return recorders[-1]

    result = Engine(scenario, field, factory, trace_path=tmp_path / "t.npz").run()
    seen = recorders[0].seen  # robot 0 over 75 cycles
    assert seen[10]["id"] == [2.0]  # only robot 2 at first
    assert seen[40]["id"] == [1.0, 2.0]  # robot 1 joined at 0.5 s (25 cycles + latency)
    assert seen[70]["id"] == [1.0]  # robot 2 left at 1.0 s
    active = read_trace(result.trace_path)["active"]
    assert active[:25, 1].sum() == 0 and active[25:, 1].all() and active[50:, 2].sum() == 0
    assert recorders[1].count == 50 and recorders[2].count == 50


def test_the_2020_field_plays_too():
    blue = team("blue", [[-8.5, 0.0, -math.pi / 2]])
    yellow = team("yellow", [[6.0, 3.0, math.pi]])
    scenario, field = make_scenario(
        [blue, yellow], field="msl-2020", ball={"pos": [7.5, 0.5], "vel": [6.0, 0.0]}
    )
    assert field.name == "msl-2020" and field.goal_of("yellow").line_x == 9.0
    result = Engine(scenario, field, lambda t, i: Constant()).run()
    assert result.metrics["score"] == {"blue": 1, "yellow": 0}


def test_a_missing_actuator_is_a_fault():
    class NoKick(Constant):
        def step(self, sensors, mates):
            return {"u": 0.0, "w": 0.0}

    scenario, field = two_teams()
    fault = Engine(scenario, field, lambda t, i: NoKick()).run().fault
    assert fault is not None and fault.what == "actuator kick missing" and fault.cycle == 0
