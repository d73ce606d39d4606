import math

import numpy as np
import pytest

from sim.geometry import cast, cast_fans, segment_normals, sweep_point


def test_fans_give_the_same_distances_as_the_dense_ray_cast(field):
    """cast_fans visits only the beams an obstacle covers; cast tests every beam against everything."""
    rng = np.random.default_rng(11)
    obstacles = field.obstacles()
    segments, normals = obstacles.segments, segment_normals(obstacles.segments)
    beams = np.linspace(-math.pi / 2, math.pi / 2, 181)
    for _ in range(40):
        n = 8
        pose = np.column_stack([rng.uniform(-4.9, 4.9, n), rng.uniform(-2.3, 2.3, n), rng.uniform(-4, 4, n)])
        ball = [[rng.uniform(-4.4, 4.4), rng.uniform(-2.4, 2.4), 0.11]]
        circles = np.concatenate([obstacles.circles, np.column_stack([pose[:, :2], np.full(n, 0.25)]), ball])
        ox, oy = pose[:, 0] + 0.2 * np.cos(pose[:, 2]), pose[:, 1] + 0.2 * np.sin(pose[:, 2])
        angle = pose[:, 2:3] + beams
        dense = cast(ox[:, None], oy[:, None], np.cos(angle), np.sin(angle), segments, circles, 8.0)
        fans = cast_fans(
            ox, oy, pose[:, 2], math.pi / 2, np.cos(angle), np.sin(angle), segments, normals, circles, 8.0
        )
        np.testing.assert_allclose(fans, dense, rtol=0, atol=1e-9)


def test_a_ray_misses_what_is_behind_it_and_its_own_body():
    seg = np.array([[2.0, -1.0, 2.0, 1.0]])
    circles = np.array([[0.0, 0.0, 0.25], [-2.0, 0.0, 0.5]])
    d = cast(np.array([0.1]), np.array([0.0]), np.array([1.0]), np.array([0.0]), seg, circles, 8.0)
    assert d[0] == pytest.approx(1.9)
    d = cast(np.array([0.1]), np.array([0.0]), np.array([-1.0]), np.array([0.0]), seg, circles, 8.0)
    assert d[0] == pytest.approx(0.1 + 2.0 - 0.5)


def test_a_swept_circle_hits_a_segment_end_and_a_circle_at_the_first_contact():
    seg = np.array([[1.0, 0.0, 1.0, 1.0]])
    hit = sweep_point((0.0, -0.05), (2.0, 0.0), seg, segment_normals(seg), np.zeros((0, 3)), 0.1)
    t, normal, which = hit
    assert which == -1 and 0.0 < t < 0.5 and normal[0] < 0 and normal[1] < 0  # the rounded end of the wall
    hit = sweep_point(
        (0.0, 0.0), (0.0, 1.0), np.zeros((0, 4)), np.zeros((0, 2)), np.array([[0.0, 0.8, 0.05]]), 0.11
    )
    assert hit[0] == pytest.approx(0.8 - 0.16) and hit[1] == pytest.approx([0.0, -1.0]) and hit[2] == 0
    moving_away = sweep_point(
        (0.0, 0.0), (0.0, -1.0), np.zeros((0, 4)), np.zeros((0, 2)), np.array([[0.0, 0.8, 0.05]]), 0.11
    )
    assert moving_away is None
