"""The native kernel (sim/native) against the numpy reference: sensors, contacts, drive, ball."""

import math

import numpy as np
import pytest

from sim import native
from sim.field import load_field
from sim.frame import SensorFrame
from sim.noise import VisionModel, generators
from sim.sensors import Sensors
from sim.world import World

# Both implementations do the same IEEE operations in nearly the same order; what differs is
# libm against numpy's own atan2/cos and the order of a few sums, a few ulps at most.
TOLERANCE = 1e-9


def random_world(field, platform, rng, native_flag, n=8, inactive=0.0):
    """n robots anywhere on the field (overlapping walls, posts and each other at times) and a ball."""
    hx, hy = field.length / 2 + 0.3, field.width / 2 + 0.2
    poses = np.column_stack([rng.uniform(-hx, hx, n), rng.uniform(-hy, hy, n), rng.uniform(-4, 4, n)])
    # Some robots right at a goal post or another robot, where the geometry has its corner cases.
    post = field.obstacles().circles[0]
    poses[0, :2] = post[:2] + rng.normal(0, 0.1, 2)
    poses[1, :2] = poses[2, :2] + rng.normal(0, 0.2, 2)
    team = [i % 2 for i in range(n)]
    world = World(field, platform, poses, team, ["blue", "yellow"], native=native_flag)
    world.place_ball(poses[3, :2] + rng.normal(0, 0.4, 2), rng.normal(0, 3, 2))
    world.active[:] = rng.random(n) >= inactive
    return world


def pair(field, platform, seed, **kwargs):
    """The same random world twice: numpy reference and native."""
    return [
        random_world(field, platform, np.random.default_rng(seed), flag, **kwargs) for flag in (False, True)
    ]


def assert_frames_close(reference, fast):
    assert list(reference.arrays) == list(fast.arrays)
    for name, expected in reference.arrays.items():
        got = fast.arrays[name]
        assert got.shape == expected.shape and got.dtype == expected.dtype, name
        if expected.dtype == bool:
            assert np.array_equal(got, expected), name
        else:
            np.testing.assert_allclose(got, expected, rtol=0, atol=TOLERANCE, err_msg=name)


def full_layout(frame):
    """Every sensor of `frame` in one packed row, in the frame's order."""
    layout, offset = [], 0
    for name, values in frame.arrays.items():
        size = values[0].size
        layout.append((name, offset, size))
        offset += size
    return tuple(layout), offset


@pytest.mark.parametrize("field_name", ["msl-2000", "msl-2020"])
@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("noisy", [False, True])
def test_sensors_match_the_numpy_reference_on_random_worlds(platform, field_name, seed, noisy):
    field = load_field(field_name)
    worlds = pair(field, platform, seed, inactive=0.2 if seed % 3 == 0 else 0.0)
    vision = VisionModel(fov=math.radians(60.0)) if seed % 2 else None  # narrow and all-round cameras
    sensors = [
        Sensors(w, generators(seed)["sensors"] if noisy else None, vision, native=flag)
        for w, flag in zip(worlds, (False, True), strict=True)
    ]
    for _ in range(5):
        reference, fast = sensors[0].read(), sensors[1].read()
        assert_frames_close(reference, fast)
        layout, width = full_layout(reference)
        np.testing.assert_allclose(
            fast.packed(layout, width), reference.packed(layout, width), rtol=0, atol=TOLERANCE
        )
        for w in worlds:  # the robots move: odometry drifts, the scene changes
            w.pose[:, :2] += 0.05
            w.pose[:, 2] += 0.1


def test_native_frames_kept_past_the_end_of_a_pool_stay_as_they_were(field, platform):
    # The kernel writes each cycle into a fresh row of a pool of output buffers (64 rows a pool);
    # a frame's arrays are made on first use, from its own row.
    world = random_world(field, platform, np.random.default_rng(2), True)
    sensors = Sensors(world, generators(2)["sensors"], native=True)
    kept, seen, packed = [], [], []
    for k in range(150):
        frame = sensors.read()
        if k % 7 == 0:  # arrays made at once
            seen.append((frame, {name: a.copy() for name, a in frame.arrays.items()}))
        elif k % 7 == 3:  # arrays made at the end; the packed row now, without them
            packed.append((frame, frame.packed(*full_layout(seen[0][0])).copy()))
        kept.append(frame)
        world.step(np.tile([1.0, 0.5, 0.3], (world.n, 1)))
    assert not np.array_equal(kept[0].arrays["laser"], kept[-1].arrays["laser"])
    for frame, arrays in seen:
        assert all(np.array_equal(frame.arrays[name], a) for name, a in arrays.items())
    for frame, rows in packed:
        general = SensorFrame(dict(frame.arrays), frame.kinds)  # packed from the arrays, not the block
        assert np.array_equal(general.packed(*full_layout(frame)), rows)
    assert kept[0].arrays["robot_id"] is sensors.robot_id and kept[1].arrays["bumper"].dtype == bool


def test_the_random_worlds_give_echoes(platform):
    # The comparison above would pass trivially if nothing were ever hit.
    field = load_field("msl-2000")
    laser_echo, ir_echo = [], []
    for seed in range(10):
        frame = Sensors(pair(field, platform, seed)[1]).read()
        laser_echo.append((frame.arrays["laser"] < platform.laser_max).mean())
        ir_echo.append((frame.arrays["ir"] < platform.ir_range[1]).mean())
    assert np.mean(laser_echo) > 0.5 and np.mean(ir_echo) > 0.05


def test_native_readings_are_deterministic(field, platform):
    def run(seed):
        world = random_world(field, platform, np.random.default_rng(seed), True)
        sensors = Sensors(world, generators(seed)["sensors"], native=True)
        out = []
        for _ in range(20):
            frame = sensors.read()
            out.append(b"".join(a.tobytes() for a in frame.arrays.values()))
            world.step(np.tile([1.0, 0.5, 0.0], (world.n, 1)))
        return out

    assert run(5) == run(5)
    assert run(5) != run(6)


def test_the_kernel_follows_a_world_array_that_was_replaced(field, platform):
    worlds = pair(field, platform, 3)
    sensors = [Sensors(w, native=flag) for w, flag in zip(worlds, (False, True), strict=True)]
    sensors[1].read()  # bound to the first arrays
    for w in worlds:
        w.pose = w.pose + np.array([0.3, -0.2, 0.5])
        w.ball = np.array([0.5, 0.5, 1.0, 0.0])
    assert_frames_close(sensors[0].read(), sensors[1].read())
    worlds[1].pose = np.asfortranarray(worlds[1].pose)
    with pytest.raises(ValueError, match="C-contiguous"):
        sensors[1].read()


@pytest.mark.parametrize("seed", range(20))
def test_contacts_match_the_numpy_reference(field, platform, seed):
    rng = np.random.default_rng(seed)
    worlds = pair(field, platform, seed, inactive=0.15)
    # A pile: robots dropped close together near a wall or a post, overlapping deeply.
    centre = [rng.uniform(-4.6, 4.6), rng.choice([-2.5, 2.5, 0.0]) + rng.normal(0, 0.3)]
    piles = np.column_stack([centre[0] + rng.normal(0, 0.25, 8), centre[1] + rng.normal(0, 0.25, 8)])
    for w in worlds:
        w.pose[:, :2] = piles
        w.step(np.zeros((w.n, 3)))  # standing still: the step only resolves the overlaps
    np.testing.assert_allclose(worlds[1].pose, worlds[0].pose, rtol=0, atol=TOLERANCE)
    assert np.array_equal(worlds[1].bumper, worlds[0].bumper)
    assert worlds[0].bumper[worlds[0].active].any()  # there was contact to resolve


def test_steps_of_scripted_play_give_the_same_world_either_way(field, platform):
    # Drive, contacts, kicks, robots pushing the ball and its bounces over 40 s of play. Each step
    # starts both worlds from the reference's state: over many steps, last-bit differences
    # (libm's hypot against Python's) grow as in any chaotic system, and would hide the step.
    reference, fast = pair(field, platform, 0)
    rng = np.random.default_rng(1)
    n = reference.n
    phase = np.arange(n) * 0.7
    command = np.zeros((n, 3))
    seen = {"touched": 0, "bumper": 0, "bounced": 0}
    for k in range(2000):
        t = k * 0.02
        command[:, 0] = 1.5 * np.cos(0.3 * t + phase)
        command[:, 1] = 2.0 * np.sin(0.5 * t + phase)
        command[:, 2] = (k + np.arange(n)) % 50 < 2
        if k % 20 == 0:  # the ball shot at a robot, a post or a wall, from close by
            targets = [*reference.pose[:, :2], *reference.posts[:, :2], [rng.uniform(-4, 4), 2.5]]
            target = np.asarray(targets[k // 20 % len(targets)])
            heading = rng.uniform(-np.pi, np.pi)
            start = target - 0.7 * np.array([np.cos(heading), np.sin(heading)])
            reference.place_ball(start, 5.0 * np.array([np.cos(heading), np.sin(heading)]))
        for name in ("pose", "speed", "ball", "kick_held"):
            getattr(fast, name)[:] = getattr(reference, name)
        free = reference._free_roll(reference.radius + reference.physics.radius)
        for w in (reference, fast):
            w.step(command)
        np.testing.assert_allclose(fast.pose, reference.pose, rtol=0, atol=TOLERANCE)
        np.testing.assert_allclose(fast.speed, reference.speed, rtol=0, atol=TOLERANCE)
        np.testing.assert_allclose(fast.ball, reference.ball, rtol=0, atol=TOLERANCE)
        assert np.array_equal(fast.bumper, reference.bumper)
        assert np.array_equal(fast.touched, reference.touched)
        seen["touched"] += reference.touched.any()
        seen["bumper"] += reference.bumper.any()
        seen["bounced"] += not free
    assert min(seen.values()) > 20, seen  # every path of the step was taken


def test_a_missing_compiler_is_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.setattr(native, "COMPILER", "no-such-g++")
    monkeypatch.setenv("DD_SIM_NATIVE_CACHE", str(tmp_path))
    with pytest.raises(native.NativeBuildError, match=r"needs a C\+\+ compiler.*DD_SIM_NATIVE=0"):
        native.build()


def test_the_library_is_built_once_and_cached_by_source_hash(monkeypatch, tmp_path):
    monkeypatch.setenv("DD_SIM_NATIVE_CACHE", str(tmp_path))
    first = native.build()
    assert first.is_relative_to(tmp_path) and first.exists()
    stamp = first.stat().st_mtime_ns
    assert native.build() == first and first.stat().st_mtime_ns == stamp  # from the cache


def test_dd_sim_native_selects_the_implementation(monkeypatch, field, platform):
    monkeypatch.setenv("DD_SIM_NATIVE", "0")
    assert not native.enabled()
    world = World(field, platform, [[0.0, 0.0, 0.0]], [0], ["blue", "yellow"])
    assert world._native is None and Sensors(world)._kernel is None
    monkeypatch.setenv("DD_SIM_NATIVE", "1")
    world = World(field, platform, [[0.0, 0.0, 0.0]], [0], ["blue", "yellow"])
    assert world._native is not None and Sensors(world)._kernel is not None


def test_the_bench_measures_either_implementation():
    from sim.bench import bench_world

    assert bench_world(0.2, native=False)["implementation"] == "numpy"
    assert bench_world(0.2, native=True)["implementation"] == "native"


def test_an_unwritable_cache_folder_falls_back_to_the_temporary_folder(monkeypatch, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("DD_SIM_NATIVE_CACHE", str(blocker / "cache"))
    monkeypatch.setattr(native.tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    path = native.build()
    assert path.is_relative_to(tmp_path / "tmp") and path.exists()


def test_the_kernel_compiles_without_warnings(monkeypatch, tmp_path):
    monkeypatch.setattr(native, "FLAGS", (*native.FLAGS, "-Werror", "-pedantic"))
    monkeypatch.setenv("DD_SIM_NATIVE_CACHE", str(tmp_path))
    assert native.build().exists()
