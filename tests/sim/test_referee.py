import numpy as np
import pytest

from sim.referee import BallStuck, GoalScored, Referee, ball_in_goal

from .conftest import run


@pytest.mark.parametrize(
    ("x", "y", "goal"),
    [
        (-4.5, 0.0, False),  # centre on the line
        (-4.5 - 0.10, 0.0, False),  # part of the ball still on the line
        (-4.5 - 0.111, 0.0, True),  # wholly across
        (-4.5 - 0.5, 0.85, True),
        (-4.5 - 0.3, 1.05, False),  # beside the post, outside the goal
        (-4.5 - 0.3, -1.2, False),
        (-4.5 - 0.7, 0.0, False),  # behind the back wall
        (4.5 + 0.2, 0.0, False),  # the other goal
    ],
)
def test_blue_goal_needs_the_whole_ball_across_the_line_between_the_posts(field, x, y, goal):
    assert ball_in_goal(field.goal_of("blue"), x, y, 0.11) is goal


def test_a_goal_counts_for_the_other_team_and_restarts_play(make_world):
    world = make_world([[-2.0, 1.0, 0.0], [2.0, -1.0, np.pi]], team=[0, 1], ball=(-3.5, 0.3), vel=(-4.0, 0.0))
    referee = Referee(world)
    events = []
    for _ in range(100):
        world.step(np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]))
        event = referee.observe()
        if event is not None:
            events.append(event)
            referee.restart(event)
            break
    assert len(events) == 1 and isinstance(events[0], GoalScored)
    assert events[0].goal == "blue" and events[0].team == "yellow"
    assert referee.score == {"blue": 0, "yellow": 1}
    assert tuple(world.ball) == (0.0, 0.0, 0.0, 0.0)
    np.testing.assert_array_equal(world.pose, world.start_pose)


def test_a_shot_wide_of_the_post_is_no_goal(make_world):
    world = make_world([[0.0, -2.0, 0.0]], ball=(3.5, 1.5), vel=(5.0, 0.0))
    referee = Referee(world)
    for _ in range(150):
        world.step(np.zeros((1, 3)))
        assert referee.observe() is None
    assert referee.score == {"blue": 0, "yellow": 0}


def test_a_ball_stuck_beside_a_robot_goes_to_the_nearest_neutral_point(make_world):
    world = make_world([[2.0, 1.0, 0.0]], ball=(2.5, 1.2))
    referee = Referee(world, stuck_seconds=3.0)
    event = None
    steps = 0
    while event is None and steps < 400:
        world.step(np.zeros((1, 3)))
        event = referee.observe()
        steps += 1
    assert isinstance(event, BallStuck)
    assert steps * world.dt == pytest.approx(3.0, abs=0.03)
    assert event.point == (2.25, 1.5)
    referee.restart(event)
    assert tuple(world.ball[:2]) == (2.25, 1.5)


def test_a_ball_lying_alone_is_not_stuck(make_world):
    world = make_world([[-3.0, -1.0, 0.0]], ball=(2.5, 1.2))
    referee = Referee(world, stuck_seconds=1.0)
    for _ in range(200):
        world.step(np.zeros((1, 3)))
        assert referee.observe() is None


def test_a_moving_ball_is_not_stuck(make_world):
    world = make_world([[0.0, 0.0, 0.0]], ball=(0.37, 0.0))
    referee = Referee(world, stuck_seconds=1.0)
    for _ in range(100):
        run(world, [0.5, 0.0, 0.0], 1)
        assert referee.observe() is None
