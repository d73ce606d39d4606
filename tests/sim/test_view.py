"""The viser view: a headless server on a free loopback port, the scene of the penalty scenario,
and nodes that move as the simulation (or a replay) advances."""

import socket
from pathlib import Path

import numpy as np
import pytest
import viser

from sim.engine import Engine
from sim.scenario import load_scenario
from sim.view import LiveView, ReplayView, activations, live_engine
from tests.sim.drivers import Constant

ROOT = Path(__file__).resolve().parents[2]
PENALTY = ROOT / "sim" / "scenarios" / "penalty.yaml"


class Turning(Constant):
    """Drives a curve; two activations that rise and fall with the cycle count."""

    monitor = {
        "states": [
            {"name": "u", "class": "target", "offset": 0},
            {"name": "a_keep", "class": "activation", "offset": 1},
            {"name": "a_home", "class": "activation", "offset": 2},
        ]
    }

    def __init__(self):
        super().__init__(u=0.6, w=0.8)
        self.n = 0

    def step(self, sensors, mates):
        self.n += 1
        return super().step(sensors, mates)

    def trace(self):
        return [self.u, min(self.n / 20, 1.0), max(1.0 - self.n / 20, 0.0)]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def server():
    server = viser.ViserServer(host="127.0.0.1", port=free_port(), verbose=False)
    yield server
    server.stop()


def test_activations_are_read_from_the_monitor():
    assert activations(Turning.monitor) == [("a_keep", 1), ("a_home", 2)]
    assert activations([{"name": "a", "class": "activation"}, {"name": "b", "class": "target"}]) == [("a", 0)]
    assert activations(None) == []


def test_live_view_builds_the_scene_and_moves_it(server):
    view = LiveView(server, live_engine(PENALTY, factory=lambda team, i: Turning()))
    scene = server.scene
    for name in ["/field/carpet", "/field/lines", "/field/walls/0", "/field/goals/blue/post0", "/ball"]:
        assert scene.get_handle_by_name(name) is not None, name
    robot = scene.get_handle_by_name("/robots/0")
    keep = scene.get_handle_by_name("/bars/0/a_keep")
    home = scene.get_handle_by_name("/bars/0/a_home")
    assert robot is not None and keep is not None and home is not None
    start = np.array(robot.position)
    np.testing.assert_allclose(start[:2], [-4.05, 0.0], atol=1e-9)
    start_wxyz = np.array(robot.wxyz)
    ball_start = np.array(scene.get_handle_by_name("/ball").position)

    view.advance(40)  # past the shot suite's settle time (0.5 s): the first shot is under way
    assert view.engine.cycle == 40
    moved = np.array(robot.position)
    assert np.linalg.norm(moved[:2] - start[:2]) > 0.1
    np.testing.assert_allclose(moved[:2], view.engine.world.pose[0, :2])
    assert not np.allclose(robot.wxyz, start_wxyz)
    assert not np.allclose(scene.get_handle_by_name("/ball").position, ball_start)
    assert keep.dimensions[2] > 0.4 and home.dimensions[2] < 0.01  # a_keep = 1, a_home = 0
    assert "a_keep" in view.details.content

    view.rays_box.value = True
    view.redraw()
    rays = scene.get_handle_by_name("/rays")
    assert rays.visible and rays.points.shape == (view.engine.platform.laser_beams, 2, 3)
    lengths = np.linalg.norm(rays.points[:, 1, :2] - rays.points[:, 0, :2], axis=1)
    assert lengths.min() > 0 and lengths.max() <= view.engine.platform.laser_max + 1e-9

    view.reset()
    assert view.engine.cycle == 0
    np.testing.assert_allclose(np.array(robot.position)[:2], start[:2], atol=1e-9)


def test_live_view_plays_at_the_chosen_speed(server):
    view = LiveView(server, live_engine(PENALTY, factory=lambda team, i: Turning()))
    view.tick(1.0)
    assert view.engine.cycle == 0  # paused
    view.playing, view.speed = True, 2.0
    view.tick(0.1)  # 0.1 s of wall clock at twice real time: 10 cycles of 20 ms
    assert view.engine.cycle == 10


def test_replay_view_follows_the_time_slider(server, tmp_path):
    scenario, field = load_scenario(PENALTY, {"seconds": 1.0})
    engine = Engine(scenario, field, lambda team, i: Turning(), trace_path=tmp_path / "t.npz")
    result = engine.run()
    view = ReplayView(server, result.trace_path)
    robot = server.scene.get_handle_by_name("/robots/0")
    assert view.cycles == 50
    view.slider.value = 30
    view.redraw()
    np.testing.assert_allclose(np.array(robot.position)[:2], view.trace["poses"][30, 0, :2])
    view.playing = True
    view.tick(1.0)  # a second of wall clock at speed 1 runs to the end and stops
    assert int(view.slider.value) == 49 and not view.playing
    np.testing.assert_allclose(np.array(robot.position)[:2], view.trace["poses"][49, 0, :2])


def test_generated_keeper_gets_a_bar_per_activation(server):
    pytest.importorskip("codegen.targets.python", reason="no Python target yet")
    view = LiveView(server, live_engine(PENALTY))
    names = [name for name, _ in view.team_scene.slots[0]]
    assert {"a_keep", "a_avoid", "a_home"} <= set(names)
    view.advance(30)
    bar = server.scene.get_handle_by_name("/bars/0/a_keep")
    assert bar is not None and bar.dimensions[2] > 0.001  # keep goal is active in the settle phase
