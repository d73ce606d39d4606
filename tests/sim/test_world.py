import math

import numpy as np
import pytest

from sim.geometry import closest_on_segments
from sim.world import World

from .conftest import run


def test_straight_and_turning_motion_follow_the_unicycle(make_world):
    world = make_world([[0.0, 0.0, 0.0]])
    run(world, [1.0, 0.0, 0.0], 100)  # 2 s; reaches 1 m/s after 1/3 s at 3 m/s^2
    ramp = 0.5 * 1.0 * (1.0 / 3.0)
    assert world.pose[0, 0] == pytest.approx(2.0 - ramp, abs=0.03)
    assert world.pose[0, 1] == pytest.approx(0.0, abs=1e-12)
    world = make_world([[0.0, 0.0, 0.0]])
    world.speed[0] = (1.0, 1.0)  # already at speed
    run(world, [1.0, 1.0, 0.0], 100)
    # A circle of radius u / w = 1 about (0, 1): the robot stays on it.
    assert math.hypot(world.pose[0, 0], world.pose[0, 1] - 1.0) == pytest.approx(1.0, abs=0.01)


def test_commands_are_clamped_and_slewed_by_the_body_limits(make_world, platform):
    body = platform.body
    world = make_world([[0.0, 0.0, 0.0]])
    world.step(np.array([[10.0, 100.0, 0.0]]))
    assert world.speed[0, 0] == pytest.approx(body.max_accel * world.dt)
    assert world.speed[0, 1] == pytest.approx(body.max_turn_accel * world.dt)
    run(world, [10.0, 100.0, 0.0], 60)
    assert world.speed[0, 0] == pytest.approx(body.max_speed)
    assert world.speed[0, 1] == pytest.approx(body.max_turn)


def test_rolling_friction_stops_the_ball_after_v2_over_2a(make_world):
    world = make_world([[-4.0, -2.0, 0.0]], ball=(-3.0, 0.0), vel=(2.0, 0.0))
    run(world, [0.0, 0.0, 0.0], 300)
    assert world.ball[2] == 0.0
    assert world.ball[0] == pytest.approx(-3.0 + 2.0**2 / (2 * 0.4), abs=0.05)


def test_the_ball_bounces_off_a_wall_with_the_wall_restitution(make_world):
    world = make_world([[-4.0, -2.0, 0.0]], ball=(0.0, 2.0), vel=(0.0, 3.0))
    run(world, [0.0, 0.0, 0.0], 10)
    assert world.ball[3] < 0
    # Speed before the bounce about 3 - 0.4 t, after it 0.6 of that (minus friction).
    assert -world.ball[3] == pytest.approx(0.6 * 3.0, abs=0.15)
    assert world.ball[1] <= 2.5 - 0.11 + 1e-9


@pytest.mark.parametrize("speed", [8.0, 7.3])
def test_a_fast_ball_does_not_tunnel_through_a_thin_post(make_world, speed):
    # Straight at the post at (4.5, 1.0), radius 0.05: 0.16 m per step, more than the post.
    world = make_world([[-4.0, -2.0, 0.0]], ball=(3.0, 1.0), vel=(speed, 0.0))
    xs = []
    for _ in range(40):
        world.step(np.zeros((1, 3)))
        xs.append(world.ball[0])
    assert max(xs) <= 4.5 - 0.05 - 0.11 + 1e-6
    assert world.ball[2] < 0  # it came back


def test_a_fast_ball_does_not_tunnel_through_a_wall(make_world):
    # Parallel offset so that some step would end past the wall without a swept test.
    world = make_world([[-4.0, -2.0, 0.0]], ball=(0.0, 2.3), vel=(0.5, 8.0))
    for _ in range(30):
        world.step(np.zeros((1, 3)))
        assert world.ball[1] <= 2.5 - 0.11 + 1e-6
    assert world.ball[3] < 0


def test_a_fast_ball_stays_out_of_the_back_wall_and_in_the_goal(make_world):
    world = make_world([[0.0, -2.0, 0.0]], ball=(3.0, 0.2), vel=(8.0, 0.0))
    for _ in range(40):
        world.step(np.zeros((1, 3)))
        assert world.ball[0] <= 5.1 - 0.11 + 1e-6
        assert abs(world.ball[1]) <= 2.5


def test_the_ball_bounces_off_a_standing_robot_softly(make_world):
    world = make_world([[1.0, 0.0, 0.0]], ball=(0.0, 0.0), vel=(4.0, 0.0))
    run(world, [0.0, 0.0, 0.0], 15)
    assert world.ball[2] < 0
    assert -world.ball[2] < 0.3 * 4.0 + 1e-9
    assert math.hypot(*(world.ball[:2] - world.pose[0, :2])) >= 0.36 - 1e-6


def test_a_driving_robot_pushes_the_ball(make_world):
    world = make_world([[0.0, 0.0, 0.0]], ball=(0.37, 0.0))
    run(world, [1.0, 0.0, 0.0], 50)
    assert world.ball[0] > world.pose[0, 0] + 0.36 - 1e-9
    assert world.pose[0, 0] > 0.5
    assert world.touched.any() or world.ball[2] > 0


def test_the_kicker_fires_once_per_press_at_a_ball_in_front(make_world, platform):
    world = make_world([[0.0, 0.0, 0.0]], ball=(0.25 + 0.11 + 0.1, 0.05))
    world.step(np.array([[0.0, 0.0, 1.0]]))
    assert world.ball[2] == pytest.approx(platform.body.kick_speed, abs=0.4 * world.dt + 1e-9)
    world.place_ball((0.45, 0.0))
    world.step(np.array([[0.0, 0.0, 1.0]]))  # still held: no second kick
    assert world.ball[2] == 0.0
    world.step(np.array([[0.0, 0.0, 0.0]]))
    world.step(np.array([[0.0, 0.0, 1.0]]))
    assert world.ball[2] > 4.0


@pytest.mark.parametrize("ball", [(0.0, 0.46), (-0.46, 0.0), (0.7, 0.0)])
def test_the_kicker_misses_a_ball_beside_behind_or_out_of_reach(make_world, ball):
    world = make_world([[0.0, 0.0, 0.0]], ball=ball)
    world.step(np.array([[0.0, 0.0, 1.0]]))
    assert world.ball[2] == 0.0 and world.ball[3] == 0.0


def test_robots_driving_into_each_other_and_into_walls_do_not_overlap(make_world):
    poses = [[-1.0, 0.0, 0.0], [1.0, 0.05, math.pi], [3.8, 2.0, 0.5], [4.0, 1.8, 0.2], [3.9, 2.2, 0.8]]
    world = make_world(poses)
    cmd = np.array([[2.0, 0.0, 0.0]] * len(poses))
    bumped = np.zeros(len(poses), dtype=bool)
    for _ in range(150):
        world.step(cmd)
        bumped |= world.bumper
        p = world.pose[:, :2]
        d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
        np.fill_diagonal(d, np.inf)
        assert d.min() >= 2 * world.radius - 1e-6
        assert (np.abs(p[:, 1]) <= 2.5 - world.radius + 1e-6).all()
        assert (np.abs(p[:, 0]) <= 4.5 - world.radius + 1e-6).all()
    assert bumped.all()


def test_inactive_robots_neither_move_nor_collide(make_world):
    world = make_world([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0]])
    world.active[1] = False
    run(world, [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]], 60)
    assert world.pose[1, 0] == 0.3
    assert world.pose[0, 0] > 0.3


def test_world_keeps_team_names(field, platform):
    world = World(field, platform, [[0, 0, 0], [1, 1, 0]], [0, 1], ["blue", "yellow"])
    assert world.team_names == ["blue", "yellow"] and world.n == 2


def test_a_crowd_driving_at_random_never_overlaps_walls_posts_or_each_other(make_world):
    rng = np.random.default_rng(5)
    poses = [
        [x, y, a]
        for x, y, a in zip(
            np.linspace(3.0, 4.2, 10), rng.uniform(-2, 2, 10), rng.uniform(-3, 3, 10), strict=True
        )
    ]
    world = make_world(poses)
    posts = world.posts
    for _ in range(300):
        world.step(np.column_stack([rng.uniform(-2, 2, 10), rng.uniform(-6, 6, 10), np.zeros(10)]))
        p = world.pose[:, :2]
        d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
        np.fill_diagonal(d, np.inf)
        assert d.min() >= 2 * world.radius - 1e-6
        to_posts = np.hypot(p[:, None, 0] - posts[:, 0], p[:, None, 1] - posts[:, 1]) - posts[:, 2]
        assert to_posts.min() >= world.radius - 1e-6
        _, _, to_walls = closest_on_segments(p[:, 0], p[:, 1], world.segments)
        assert to_walls.min() >= world.radius - 1e-6
        inside_field = (np.abs(p[:, 0]) < 4.5) & (np.abs(p[:, 1]) < 2.5)
        in_goal = (np.abs(p[:, 0]) < 5.1) & (np.abs(p[:, 1]) < 1.0)
        assert (inside_field | in_goal).all()
