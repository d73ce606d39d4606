"""The paper's goal keeper in DDSim (section 6): it saves, and its keep-goal law is a Lyapunov descent."""

import numpy as np
import pytest

from sim.controllers import controller_factory
from sim.engine import Engine
from sim.scenario import load_scenario, scenario_path

PENALTY = scenario_path("penalty")
HOME = [-4.05, 0.0, -np.pi / 2]


def run_penalty(model: str, **overrides) -> dict:
    team = {"name": "blue", "model": model, "robots": [{"pose": HOME}]}
    scenario, field = load_scenario(PENALTY, {"teams": [team], **overrides})
    return Engine(scenario, field, controller_factory(scenario, PENALTY)).run().metrics["shots"]


@pytest.mark.slow
def test_generated_keeper_saves_clearly_more_than_one_standing_still():
    keeper = run_penalty("examples/goalkeeper.yaml")
    standing = run_penalty("examples/standing_keeper.yaml")
    assert keeper["on_target"] == standing["on_target"] > 0
    # "Clearly more": a sixth of the suite more saves than the keeper in the middle of the goal.
    assert keeper["saved_on_target"] - standing["saved_on_target"] >= keeper["on_target"] // 6, (
        keeper,
        standing,
    )


@pytest.mark.parametrize(
    ("pose", "ball"),
    [
        ([-3.95, 0.3, -1.3], [-2.5, -0.6]),  # too far from the back wall, turned away from it
        ([-4.1, -0.2, -1.85], [-2.0, 0.5]),  # too close, turned toward it
        ([-4.0, 0.1, -1.45], [-3.0, -0.4]),
    ],
)
def test_keep_goal_never_increases_the_lyapunov_function(pose, ball):
    """V = (phi^2 + (y - y_r)^2) / 2 on the noise-free trace, in keep-goal phases with u not zero."""
    team = {"name": "blue", "model": "examples/goalkeeper.yaml", "robots": [{"pose": pose}]}
    over = {
        "noise": False,
        "seconds": 4,
        "shots": None,
        "ball": {"pos": ball, "vel": [0, 0]},
        "teams": [team],
    }
    scenario, field = load_scenario(PENALTY, over)
    engine = Engine(scenario, field, controller_factory(scenario, PENALTY))
    keeper = engine.controllers[0]
    rows = []
    while engine.step():
        rows.append([keeper.get(n) for n in ("phi", "dy", "a_keep", "u", "goalie.mode")])
    phi, dy, a_keep, u, mode = np.array(rows, dtype=float).T
    v = (phi**2 + dy**2) / 2
    keeping = (a_keep > 0.999) & (np.abs(u) > 1e-3) & (mode == 0)
    steps = keeping[:-1] & keeping[1:]
    assert steps.sum() > 50, "the keeper should keep the goal for most of the run"
    # The proof is for the kinematic model; the platform's acceleration limits let the robot
    # lag its command by a cycle, which the tolerance (far below one cycle's descent) allows.
    assert np.diff(v)[steps].max() <= 1e-5
    first, last = np.flatnonzero(keeping)[[0, -1]]
    assert v[last] < 0.5 * v[first]
