import math

import numpy as np
import pytest

from sim.field import load_field
from sim.platform import load_platform
from sim.world import World


@pytest.fixture(scope="session")
def field():
    return load_field("msl-2000")


@pytest.fixture(scope="session")
def platform():
    return load_platform()


@pytest.fixture
def make_world(field, platform):
    """World(poses, teams) with the ball parked far from everything unless placed."""

    def make(poses, team=None, ball=(3.0, 2.0), vel=(0.0, 0.0)):
        team = team if team is not None else [0] * len(poses)
        world = World(field, platform, poses, team, ["blue", "yellow"])
        world.place_ball(ball, vel)
        return world

    return make


def run(world, command, steps):
    command = np.asarray(command, dtype=np.float64).reshape(world.n, 3)
    for _ in range(steps):
        world.step(command)


HALF_PI = math.pi / 2


def make_scenario(teams, **entries):
    """A checked Scenario and its field from plain data (as a file would give them)."""
    from sim.document import validate
    from sim.scenario import Scenario

    document = {"field": "msl-2000", "seconds": 2.0, "noise": False, "teams": teams, **entries}
    scenario = validate(Scenario, document, "<test>")
    from sim.field import load_field

    return scenario, load_field(scenario.field)


def team(name, poses, model="examples/goalkeeper.yaml", **entries):
    robots = [p if isinstance(p, dict) else {"pose": p} for p in poses]
    return {"name": name, "model": model, "robots": robots, **entries}
