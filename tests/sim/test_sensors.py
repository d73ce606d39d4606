import math

import numpy as np
import pytest

from sim.noise import VisionModel, generators
from sim.sensors import Sensors, read_sensors


def laser_beam(platform, degrees):
    return round(degrees + (platform.laser_beams - 1) / 2)


def test_readings_have_the_platform_names_and_types(make_world, platform):
    world = make_world([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]], team=[0, 1])
    readings = read_sensors(world)
    assert len(readings) == 2
    assert list(readings[0]) == [s.name for s in platform.sensors.values()]
    for r in readings:
        assert r["laser"].dtype == np.float64 and r["laser"].shape == (181,)
        assert r["ir"].dtype == np.float64 and r["ir"].shape == (8,)
        assert type(r["ball_seen"]) is bool and type(r["bumper"]) is bool
        assert type(r["ball_angle"]) is float and type(r["odo_x"]) is float
        assert type(r["robot_id"]) is int
    assert readings[0]["robot_id"] == 0 and readings[1]["robot_id"] == 0


def test_laser_hits_walls_the_back_wall_a_ball_and_a_robot_at_known_distances(make_world, platform):
    world = make_world([[0.0, 0.0, 0.0]])
    laser = read_sensors(world)[0]["laser"]  # laser mount at (0.2, 0)
    assert laser[laser_beam(platform, 0)] == pytest.approx(5.1 - 0.2)  # through the mouth to the back wall
    assert laser[laser_beam(platform, 90)] == pytest.approx(2.5)
    assert laser[laser_beam(platform, -90)] == pytest.approx(2.5)
    assert laser[laser_beam(platform, 45)] == pytest.approx(2.5 * math.sqrt(2))
    world = make_world([[0.0, 0.0, 0.0], [2.0, 1.0, 0.0]], ball=(1.2, 0.0))
    laser = read_sensors(world)[0]["laser"]
    assert laser[laser_beam(platform, 0)] == pytest.approx(1.2 - 0.11 - 0.2)
    bearing = math.degrees(math.atan2(1.0, 1.8))
    assert laser[laser_beam(platform, bearing)] == pytest.approx(math.hypot(1.8, 1.0) - 0.25, abs=0.01)


def test_laser_reports_max_range_without_echo(make_world, field, platform):
    from sim.field import load_field
    from sim.world import World

    big = load_field("msl-2020")
    world = World(big, platform, [[-9.5, 0.0, 0.0]], [0], ["blue", "yellow"])
    world.place_ball((9.5, 6.5))
    laser = read_sensors(world)[0]["laser"]
    assert laser[laser_beam(platform, 0)] == platform.laser_max


@pytest.mark.parametrize("phi", [-0.15, -0.05, 0.0, 0.08, 0.2])
@pytest.mark.parametrize("distance", [0.4, 0.8, 1.05])
def test_infrared_6_and_7_give_heading_and_distance_to_a_wall_on_the_right(make_world, phi, distance):
    # The bottom wall y = -2.5 on the robot's right, robot heading along +x.
    world = make_world([[0.0, -2.5 + distance, phi]])
    ir = read_sensors(world)[0]["ir"]
    est_phi = math.atan2(ir[6] - ir[7], 0.2)
    est_distance = 0.5 * (ir[6] + ir[7]) * math.cos(est_phi) + 0.229
    # Exact up to the platform's mounting angles, given to 4 decimals (-1.5708 for -pi/2).
    assert est_phi == pytest.approx(phi, abs=1e-6)
    # The keeper's estimate is right to second order: the exact value is (mean + 0.229) cos(phi).
    assert est_distance == pytest.approx(distance, abs=0.229 * (1 - math.cos(phi)) + 1e-6)
    assert (0.5 * (ir[6] + ir[7]) + 0.229) * math.cos(est_phi) == pytest.approx(distance, abs=1e-6)


def test_infrared_of_the_goal_keeper_sees_the_back_wall(make_world):
    world = make_world([[-4.05, 0.3, -math.pi / 2]])  # heading -y: the right side faces the goal
    ir = read_sensors(world)[0]["ir"]
    assert ir[6] == pytest.approx(1.05 - 0.229) and ir[7] == pytest.approx(1.05 - 0.229)
    assert ir[0] == 1.2  # nothing within range ahead
    world = make_world([[-4.05, 1.2, -math.pi / 2]])  # beside the post: the field wall is near
    ir = read_sensors(world)[0]["ir"]
    assert ir[6] == pytest.approx(0.45 - 0.229) and ir[7] == pytest.approx(0.45 - 0.229)


NARROW = VisionModel(fov=math.radians(60.0))  # a camera that sees +-60 degrees


def test_vision_parameters_come_from_the_platform(platform):
    entry = platform.sensors["ball_seen"].sim or {}
    assert platform.vision == VisionModel(**entry)


def test_vision_reports_bearing_and_distance_within_the_field_of_view(make_world):
    world = make_world([[0.0, 0.0, 0.0]], ball=(1.0, 1.0))
    r = Sensors(world, vision=NARROW).read().robot(0)
    assert (
        r["ball_seen"]
        and r["ball_angle"] == pytest.approx(math.pi / 4)
        and r["ball_dist"] == pytest.approx(2**0.5)
    )
    assert r["goal_opp_seen"] and r["goal_opp_angle"] == pytest.approx(0.0) and r["goal_opp_dist"] == 4.5
    assert not r["goal_own_seen"] and r["goal_own_dist"] == 0.0
    world = make_world([[0.0, 0.0, 0.0]], ball=(1.0, 2.0))  # 63 degrees: outside +-60
    r = Sensors(world, vision=NARROW).read().robot(0)
    assert not r["ball_seen"] and r["ball_angle"] == 0.0


def test_vision_loses_a_ball_hidden_behind_another_robot(make_world):
    world = make_world([[0.0, 0.0, 0.0], [1.0, 0.1, 0.0]], team=[0, 1], ball=(2.0, 0.0))
    first, second = Sensors(world, vision=NARROW).read().robots()
    assert not first["ball_seen"] and second["ball_seen"]
    assert first["robot_seen"] and first["robot_dist"] == pytest.approx(math.hypot(1.0, 0.1))
    assert not second["robot_seen"]  # the first robot is behind it


def test_noise_and_dropouts_come_from_the_seed(make_world):
    def readings(seed, cycles=300):
        world = make_world([[0.0, 0.0, 0.0]], ball=(1.5, 0.0))
        sensors = Sensors(world, generators(seed)["sensors"])
        return [sensors.read().robots()[0] for _ in range(cycles)]

    a, b, c = readings(3), readings(3), readings(4)
    assert all(
        np.array_equal(x["laser"], y["laser"]) and x["ball_dist"] == y["ball_dist"]
        for x, y in zip(a, b, strict=True)
    )
    assert not np.array_equal(a[0]["laser"], c[0]["laser"])
    seen = np.mean([r["ball_seen"] for r in a])
    assert 0.9 < seen < 1.0  # dropouts of about 3 %
    dist = np.array([r["ball_dist"] for r in a if r["ball_seen"]])
    assert dist.mean() == pytest.approx(1.5, abs=0.02) and dist.std() > 0.01
    beam = np.array([r["laser"][90] for r in a])
    assert beam.std() == pytest.approx(0.01, rel=0.25)


def test_exact_odometry_is_the_pose_in_the_start_frame_and_noisy_odometry_drifts(make_world):
    world = make_world([[1.0, 1.0, math.pi / 2]])
    exact, noisy = Sensors(world), Sensors(world, generators(1)["sensors"])
    for _ in range(100):
        world.step(np.array([[1.0, 0.5, 0.0]]))
        e, n = exact.read().robot(0), noisy.read().robot(0)
    forward = world.pose[0, 1] - 1.0
    left = -(world.pose[0, 0] - 1.0)
    assert e["odo_x"] == pytest.approx(forward) and e["odo_y"] == pytest.approx(left)
    assert e["odo_phi"] == pytest.approx(world.pose[0, 2] - math.pi / 2)
    assert n["odo_x"] != e["odo_x"] and abs(n["odo_x"] - e["odo_x"]) < 0.1


def test_bumper_reports_contact(make_world):
    world = make_world([[0.0, 2.2, math.pi / 2]])
    for _ in range(10):
        world.step(np.array([[1.0, 0.0, 0.0]]))
    assert read_sensors(world)[0]["bumper"] is True
    world = make_world([[0.0, 0.0, 0.0]])
    world.step(np.zeros((1, 3)))
    assert read_sensors(world)[0]["bumper"] is False


def test_an_all_round_camera_sees_behind_but_not_through_robots(make_world):
    world = make_world([[0.0, 0.0, 0.0], [-1.0, 0.05, 0.0]], ball=(-2.0, 0.0))
    first, second = Sensors(world, vision=VisionModel(fov=math.pi)).read().robots()
    assert second["ball_seen"] and second["ball_angle"] == pytest.approx(math.atan2(-0.05, -1.0))
    assert not first["ball_seen"]  # the second robot is in the way
    assert first["robot_seen"] and first["robot_angle"] == pytest.approx(math.atan2(0.05, -1.0))
