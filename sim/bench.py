"""Speed of the world and the sensors alone (no controllers), for `dd-designer bench sim --speed`.

`python -m sim.bench` measures the native kernel (sim/native), `python -m sim.bench --reference`
the numpy reference implementation; `--seconds S` sets the simulated time.
"""

import math
import time
from typing import TypedDict

import numpy as np

from sim.field import load_field
from sim.noise import generators
from sim.platform import load_platform
from sim.scenario import load_scenario, scenario_path
from sim.sensors import Sensors
from sim.world import World


class WorldBench(TypedDict):
    """What `bench_world` measured: times in microseconds per cycle."""

    implementation: str  # "native" or "numpy"
    cycles: int
    robots: int
    laser_beams: int
    physics_us: float
    sensors_us: float
    sensor_dicts_us: float
    total_us: float
    wall_total_us: float
    realtime_factor: float


def bench_world(seconds: float = 20.0, seed: int = 1, native: bool | None = None) -> WorldBench:
    """Microseconds per 20 ms cycle for physics and for all sensors of the 4 vs 4 match.

    The robots follow a fixed script (curves, kicks) so that walls, robots and ball collide as
    in play. Times are CPU time of this process (a shared machine's waiting is not counted);
    `wall_total_us` is the elapsed time. The dictionaries are those the engine hands the
    controllers (arrays as lists). `native`: the kernel (default, see sim.native.enabled) or the
    numpy reference. Example: bench_world(10) -> {"cycles": 500, ...}.
    """
    scenario, _ = load_scenario(scenario_path("match-4v4"))
    field, platform = load_field(scenario.field), load_platform()
    poses = [r.pose for t in scenario.teams for r in t.robots]
    team = [k for k, t in enumerate(scenario.teams) for _ in t.robots]
    world = World(
        field, platform, poses, team, [t.name for t in scenario.teams], scenario.cycle, native=native
    )
    world.place_ball((0.0, 0.0), (1.5, 0.7))
    sensors = Sensors(world, generators(seed)["sensors"], native=native)
    cycles = round(seconds / scenario.cycle)
    n = world.n
    phase = np.arange(n) * 0.7
    physics = reading = dicts = 0.0
    command = np.zeros((n, 3))
    wall = time.perf_counter()
    for k in range(cycles):
        t = k * scenario.cycle
        command[:, 0] = 1.5 * np.cos(0.3 * t + phase)
        command[:, 1] = 2.0 * np.sin(0.5 * t + phase)
        command[:, 2] = (k + np.arange(n)) % 50 < 2
        start = time.process_time()
        frame = sensors.read()
        middle = time.process_time()
        frame.robots(lists=True)
        end = time.process_time()
        world.step(command)
        physics += time.process_time() - end
        reading += middle - start
        dicts += end - middle
    wall = time.perf_counter() - wall
    per = 1e6 / cycles
    total = (physics + reading + dicts) * per
    return WorldBench(
        implementation="numpy" if world._native is None else "native",
        cycles=cycles,
        robots=n,
        laser_beams=platform.laser_beams,
        physics_us=physics * per,
        sensors_us=reading * per,
        sensor_dicts_us=dicts * per,
        total_us=total,
        wall_total_us=wall * per,
        realtime_factor=scenario.cycle * 1e6 / total if total > 0 else math.inf,
    )


if __name__ == "__main__":
    import argparse
    import json

    parser = argparse.ArgumentParser(prog="python -m sim.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0, help="simulated seconds (default 20)")
    parser.add_argument("--reference", action="store_true", help="the numpy reference, not the kernel")
    args = parser.parse_args()
    print(json.dumps(bench_world(args.seconds, native=False if args.reference else None), indent=2))
