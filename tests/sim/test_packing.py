"""SensorFrame.pack_into and packed: the controllers' input rows, from native, numpy and hand-built frames."""

import numpy as np
import pytest

from sim.field import load_field
from sim.frame import SensorFrame
from sim.noise import generators
from sim.scenario import load_scenario, scenario_path
from sim.sensors import Sensors
from tests.sim.test_native import random_world


@pytest.fixture(scope="module")
def layouts():
    """The input layouts of the match's compiled goal keeper and field player, with their widths."""
    pytest.importorskip("codegen.targets.cpp.controller")
    from sim.controllers import controller_factory

    path = scenario_path("match-4v4")
    scenario, _ = load_scenario(path, {"seconds": 1.0})
    factory = controller_factory(scenario, path, "cpp")
    found = []
    for robot in (0, 1):  # robot 0 of a team keeps the goal, the others play the field
        ctrl = factory(scenario.teams[0], robot)
        layout = tuple((str(name), int(offset), int(size)) for name, offset, size in ctrl.INPUT_LAYOUT)
        found.append((layout, max(offset + size for _, offset, size in layout)))
    return found


def frames(platform, native, cycles=3, seed=4):
    """Noisy frames of a world where robots move (some inactive: their readings are fixed values)."""
    world = random_world(load_field("msl-2000"), platform, np.random.default_rng(seed), native)
    world.active[5] = False
    sensors = Sensors(world, generators(seed)["sensors"], native=native)
    out = []
    for _ in range(cycles):
        out.append(sensors.read())
        world.step(np.tile([1.0, 0.5, 0.0], (world.n, 1)))
    return out


def expected_rows(frame, layout, width):
    """The packed matrix written out from the per-robot dictionaries, one value at a time."""
    out = np.zeros((len(frame.arrays["laser"]), width))
    for j, reading in enumerate(frame.robots(lists=True)):
        for name, offset, size in layout:
            values = reading[name] if isinstance(reading[name], list) else [reading[name]]
            values = [float(v) for v in values][:size]
            out[j, offset : offset + len(values)] = values
            out[j, offset + len(values) : offset + size] = 0.0
    return out


def hand_built_copy(frame):
    """The same readings in a frame without the native block (the general packing path)."""
    return SensorFrame({name: values.copy() for name, values in frame.arrays.items()}, frame.kinds)


@pytest.mark.parametrize("native", [True, False])
def test_pack_into_equals_packed_for_the_match_layouts(platform, layouts, native):
    for frame in frames(platform, native):
        for layout, width in layouts:
            out = np.full((8, width), np.nan)  # stale contents: every column must be written
            frame.pack_into(layout, out)
            assert np.array_equal(out, frame.packed(layout, width))
            assert np.array_equal(out, expected_rows(frame, layout, width))
            assert np.array_equal(out, hand_built_copy(frame).packed(layout, width))


def test_a_persistent_buffer_holds_the_latest_frame_and_packed_matrices_stay(platform, layouts):
    layout, width = layouts[1]
    buffer = np.full((8, width), np.nan)
    kept = []
    for frame in frames(platform, True, cycles=70):  # past the end of a pool of output rows
        frame.pack_into(layout, buffer)
        assert np.array_equal(buffer, expected_rows(frame, layout, width))
        kept.append((frame, frame.packed(layout, width).copy()))
    assert not np.array_equal(kept[0][1], kept[-1][1])  # the readings changed
    for frame, packed in kept:  # (the arrays of a native frame are made now, the first time)
        assert np.array_equal(expected_rows(frame, layout, width), packed)
        frame.pack_into(layout, buffer)
        assert np.array_equal(buffer, packed)


# Vectors cut (laser) and padded (ir), a scalar in a wider field, a vector in a one-column field,
# bools and an int, gaps between the fields and after the last one.
ODD_LAYOUT = (
    ("laser", 0, 5),
    ("ir", 6, 12),
    ("ball_seen", 18, 1),
    ("odo_x", 20, 3),
    ("robot_id", 23, 1),
    ("laser", 24, 1),
    ("bumper", 25, 1),
)


@pytest.mark.parametrize("native", [True, False])
def test_odd_layouts_pack_the_same_from_native_and_general_frames(platform, native):
    frame = frames(platform, native, cycles=1)[0]
    width = 30
    out = np.full((8, width), np.nan)
    frame.pack_into(ODD_LAYOUT, out)
    assert np.array_equal(out, expected_rows(frame, ODD_LAYOUT, width))
    assert np.array_equal(out, hand_built_copy(frame).packed(ODD_LAYOUT, width))
    assert np.all(out[:, [5, 19, 26, 27, 28, 29]] == 0.0) and np.all(out[:, 14:18] == 0.0)


def test_a_hand_built_frame_is_packed_with_padding_cuts_and_zero_columns():
    frame = SensorFrame(
        {
            "v": np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]),
            "flag": np.array([True, False]),
            "k": np.array([7, 8]),
            "x": np.array([0.5, -0.5]),
        },
        {"v": np.ndarray, "flag": bool, "k": int, "x": float},
    )
    layout = (("v", 0, 2), ("flag", 2, 1), ("k", 3, 1), ("v", 5, 4), ("x", 9, 2))
    out = np.full((2, 12), np.nan)
    frame.pack_into(layout, out)
    assert out.tolist() == [
        [1.0, 2.0, 1.0, 7.0, 0.0, 1.0, 2.0, 3.0, 0.0, 0.5, 0.0, 0.0],
        [4.0, 5.0, 0.0, 8.0, 0.0, 4.0, 5.0, 6.0, 0.0, -0.5, 0.0, 0.0],
    ]
    assert np.array_equal(frame.packed(layout, 12), out)
    assert frame.packed(layout, 12) is frame.packed(layout, 12)  # once per frame and layout
    assert frame.packed(layout, 13).shape == (2, 13)


def test_a_buffer_of_the_wrong_shape_is_an_error(platform, layouts):
    frame = frames(platform, True, cycles=1)[0]
    layout, width = layouts[0]
    with pytest.raises(ValueError, match="8 robots"):
        frame.pack_into(layout, np.empty((7, width)))
    with pytest.raises(ValueError, match="205-column row"):
        frame.pack_into(layout, np.empty((8, width - 1)))
