import pytest

from sim.engine import Engine
from sim.scenario import load_scenario, scenario_path

from .conftest import make_scenario, team
from .drivers import Constant


def shoot(shots, keeper=(-4.05, 0.0, -1.5708), controller=Constant, **suite):
    scenario, field = make_scenario(
        [team("blue", [list(keeper)])],
        seconds=200.0,
        shots={"goal": "blue", "list": shots, **suite},
    )
    engine = Engine(scenario, field, lambda t, i: controller())
    return engine.run()


def test_a_keeper_that_does_not_move_and_stands_aside_lets_every_on_target_shot_in():
    penalty, _ = load_scenario(scenario_path("penalty"))
    shots = [s.model_dump(by_alias=True) for s in penalty.shots.entries]
    result = shoot(shots, keeper=(-4.2, 2.0, 0.0))
    assert result.metrics["shots"]["total"] == len(shots) == 30
    assert all(s.on_target for s in result.shots)
    assert [s.outcome for s in result.shots] == ["goal"] * 30
    assert result.metrics["score"] == {"blue": 0} and result.metrics["shots"]["goals"] == 30


def test_a_keeper_standing_in_the_way_saves():
    result = shoot([{"from": [-2.0, 0.0], "to": [-4.5, 0.0], "speed": 4.0}])
    (shot,) = result.shots
    assert shot.on_target and shot.outcome == "save" and shot.touched_by == 0
    assert result.metrics["shots"] == {
        "total": 1, "on_target": 1, "saved": 1, "saved_on_target": 1, "goals": 0, "out": 0, "timeout": 0,
    }  # fmt: skip


def test_a_wide_shot_is_out_and_not_on_target():
    result = shoot([{"from": [-2.0, 0.0], "to": [-4.5, 1.6], "speed": 4.0}], keeper=(-4.2, -2.0, 0.0))
    (shot,) = result.shots
    assert not shot.on_target and shot.outcome == "out" and shot.touched_by is None


def test_a_shot_at_the_post_is_not_on_target():
    result = shoot([{"from": [-2.0, 1.0], "to": [-4.5, 1.0], "speed": 4.0}], keeper=(-4.2, -2.0, 0.0))
    assert not result.shots[0].on_target and result.shots[0].outcome in ("out", "goal")


def test_a_shot_that_takes_too_long_times_out():
    result = shoot(
        [{"from": [1.0, 0.0], "to": [-4.5, 0.0], "speed": 5.0}], keeper=(-4.2, 2.0, 0.0), timeout=0.5
    )
    (shot,) = result.shots
    assert shot.outcome == "timeout" and shot.seconds == pytest.approx(0.5, abs=0.021)


def test_controllers_are_reset_and_robots_go_home_for_every_shot():
    made = []

    def factory():
        made.append(Constant(u=0.3))
        return made[-1]

    shots = [{"from": [-2.0, 0.0], "to": [-4.5, 0.5], "speed": 4.0}] * 3
    result = shoot(shots, controller=factory, settle=0.2)
    assert len(result.shots) == 3
    assert made[0].resets == 1 + 3  # at the start and after each shot
