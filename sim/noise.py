"""Noise models of the sensors that the platform file gives no `sim:` parameters for, and seeding.

Every random stream of a run is derived from the scenario seed with numpy's SeedSequence, one
child per purpose, so adding a draw to one stream does not change the others.
"""

import math
from dataclasses import dataclass

import numpy as np

from sim.arrays import Floats

STREAMS = ("sensors", "comm", "referee")


@dataclass(frozen=True)
class VisionModel:
    fov: float = math.radians(60.0)  # half angle: the camera sees +-60 degrees
    max_dist: float = 20.0
    angle_noise: float = 0.02  # rad, standard deviation
    dist_noise: float = 0.03  # relative, standard deviation
    dropout: float = 0.03  # probability that a seen object is not reported in a cycle


@dataclass(frozen=True)
class OdometryModel:
    scale_error: float = 0.01  # per robot, relative wheel calibration error
    position_walk: float = 0.01  # m per sqrt(m) travelled
    heading_walk: float = 0.01  # rad per sqrt(rad) turned
    heading_per_metre: float = 0.002  # rad per m: a slow systematic heading drift


def generators(seed: int) -> dict[str, np.random.Generator]:
    """One independent Generator per stream name, all from `seed`."""
    children = np.random.SeedSequence(seed).spawn(len(STREAMS))
    return {name: np.random.default_rng(child) for name, child in zip(STREAMS, children, strict=True)}


class GaussianTable:
    """Standard normal samples for the per-beam sensor noise, cut from a table drawn once.

    Each call takes a window at a random offset (from the seeded generator), which costs a few
    microseconds instead of drawing a fresh sample per laser beam every cycle; windows of
    successive cycles rarely overlap (the table is much longer than one cycle's draw).
    """

    def __init__(self, rng: np.random.Generator, size: int = 1 << 18) -> None:
        self.rng = rng
        self.table = rng.standard_normal(size)

    def normal(self, scale: float, shape: tuple[int, ...]) -> Floats:
        """A window of the table shaped `shape`, times `scale` (a new array)."""
        count = int(np.prod(shape))
        start = int(self.rng.integers(0, len(self.table) - count))
        return self.table[start : start + count].reshape(shape) * scale
