"""Property tests (hypothesis) for the numerics: ray casting, the swept ball, robot separation."""

import math

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from sim.field import load_field
from sim.geometry import cast, cast_fans, closest_on_segments, segment_normals
from sim.platform import load_platform
from sim.world import World

FIELD = load_field("msl-2000")
PLATFORM = load_platform()
OBSTACLES = FIELD.obstacles()
NORMALS = segment_normals(OBSTACLES.segments)

xs = st.floats(-5.0, 5.0)
ys = st.floats(-2.45, 2.45)
angles = st.floats(-math.pi, math.pi)
poses = st.lists(st.tuples(xs, ys, angles), min_size=1, max_size=8)


@settings(max_examples=60, deadline=None)
@given(poses, st.tuples(st.floats(-4.5, 4.5), st.floats(-2.5, 2.5)))
def test_fans_agree_with_the_dense_ray_cast(robots, ball):
    pose = np.array(robots)
    n = len(pose)
    circles = np.concatenate(
        [OBSTACLES.circles, np.column_stack([pose[:, :2], np.full(n, 0.25)]), [[ball[0], ball[1], 0.11]]]
    )
    ox, oy = pose[:, 0] + 0.2 * np.cos(pose[:, 2]), pose[:, 1] + 0.2 * np.sin(pose[:, 2])
    angle = pose[:, 2:3] + np.linspace(-math.pi / 2, math.pi / 2, 181)
    c, s = np.cos(angle), np.sin(angle)
    dense = cast(ox[:, None], oy[:, None], c, s, OBSTACLES.segments, circles, 8.0)
    fans = cast_fans(ox, oy, pose[:, 2], math.pi / 2, c, s, OBSTACLES.segments, NORMALS, circles, 8.0)
    # Beams that graze a circle within rounding may differ; all others agree to the last bits.
    assert (np.abs(fans - dense) > 1e-9).sum() <= 1


@settings(max_examples=40, deadline=None)
@given(
    st.tuples(st.floats(-4.3, 4.3), st.floats(-2.3, 2.3)),
    st.floats(0.5, 8.0),
    angles,
    st.lists(st.tuples(st.floats(-4.0, 4.0), st.floats(-2.0, 2.0), angles), min_size=1, max_size=4),
)
def test_the_ball_never_leaves_the_field_nor_enters_a_standing_robot(start, speed, heading, robots):
    world = World(FIELD, PLATFORM, robots, [0] * len(robots), ["blue", "yellow"])
    world.step(np.zeros((len(robots), 3)))  # separate robots placed on top of each other
    rb = world.physics.radius
    gap = np.hypot(world.pose[:, 0] - start[0], world.pose[:, 1] - start[1]) - world.radius - rb
    assume(gap.min() > 0.0)
    world.place_ball(start, (speed * math.cos(heading), speed * math.sin(heading)))
    for _ in range(150):
        world.step(np.zeros((len(robots), 3)))
        x, y = world.ball[:2]
        in_field = abs(x) <= 4.5 - rb + 1e-6 and abs(y) <= 2.5 - rb + 1e-6
        in_goal = abs(x) <= 5.1 - rb + 1e-6 and abs(y) <= 1.0 - rb + 1e-6
        in_mouth = abs(x) <= 5.1 and abs(y) < 1.0 + 0.05  # crossing the line between the posts
        assert in_field or in_goal or in_mouth
        _, _, d = closest_on_segments(np.array([x]), np.array([y]), world.segments)
        assert d.min() >= rb - 1e-6
        gap = np.hypot(world.pose[:, 0] - x, world.pose[:, 1] - y) - world.radius - rb
        assert gap.min() >= -1e-6  # standing robots: the ball bounces off, never into them


@settings(max_examples=30, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-4.4, 4.4), st.floats(-2.4, 2.4), angles), min_size=2, max_size=10),
    st.integers(0, 2**32 - 1),
)
def test_robots_never_overlap_after_a_step(robots, seed):
    rng = np.random.default_rng(seed)
    n = len(robots)
    world = World(FIELD, PLATFORM, robots, [0] * n, ["blue", "yellow"])
    for _ in range(60):
        world.step(np.column_stack([rng.uniform(-2, 2, n), rng.uniform(-6, 6, n), np.zeros(n)]))
        p = world.pose[:, :2]
        d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
        np.fill_diagonal(d, np.inf)
        assert d.min() >= 2 * world.radius - 1e-6
        _, _, to_walls = closest_on_segments(p[:, 0], p[:, 1], world.segments)
        assert to_walls.min() >= world.radius - 1e-6
