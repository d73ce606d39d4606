"""What the simulator needs from a platform file (platforms/gmd-robot.yaml): body limits and sensor models.

Only the `body` and the `sim:` parameters are read here; the sensor and actuator interface
itself belongs to the compiler (codegen), the simulator implements it.
"""

from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict

from sim.arrays import Floats
from sim.document import load
from sim.noise import VisionModel

REPOSITORY = Path(__file__).resolve().parent.parent
DEFAULT_PLATFORM = REPOSITORY / "platforms" / "gmd-robot.yaml"


class Body(BaseModel):
    model_config = ConfigDict(extra="allow")
    radius: float
    max_speed: float
    max_accel: float
    max_turn: float
    max_turn_accel: float
    kick_speed: float
    kick_reach: float


class SensorEntry(BaseModel):
    model_config = ConfigDict(extra="allow")
    name: str
    type: str
    range: tuple[float, float] | None = None
    sim: dict[str, Any] | None = None  # free-form YAML: each sensor model reads its own keys

    def parameters(self) -> dict[str, Any]:
        """The `sim:` parameters, which the simulated sensors of this kind need."""
        if self.sim is None:
            raise ValueError(f"platform sensor {self.name!r} has no sim: parameters")
        return self.sim

    def limits(self) -> tuple[float, float]:
        """The `range:` of the sensor's values."""
        if self.range is None:
            raise ValueError(f"platform sensor {self.name!r} has no range")
        return self.range


class PlatformFile(BaseModel):
    model_config = ConfigDict(extra="allow")
    name: str
    body: Body
    sensors: list[SensorEntry]


class RobotPlatform:
    """The body and the simulated sensor parameters of one platform."""

    def __init__(self, document: PlatformFile) -> None:
        self.name = document.name
        self.body = document.body
        self.sensors = {s.name: s for s in document.sensors}
        ir, ir_sim = self.sensors["ir"], self.sensors["ir"].parameters()
        self.ir_mounts: Floats = np.array(ir_sim["mounts"], dtype=np.float64)
        self.ir_range = ir.limits()
        self.ir_noise = float(ir_sim.get("noise", 0.0))
        laser, laser_sim = self.sensors["laser"], self.sensors["laser"].parameters()
        self.laser_beams = int(laser.type.split("[")[1].rstrip("]"))
        self.laser_fov = float(laser_sim["fov"])
        self.laser_max = float(laser_sim["max_range"])
        self.laser_noise = float(laser_sim.get("noise", 0.0))
        self.laser_mount: Floats = np.array(laser_sim.get("mount", [0.0, 0.0, 0.0]), dtype=np.float64)
        # The vision system's parameters sit on its first report, `ball_seen`.
        vision = self.sensors.get("ball_seen")
        self.vision = VisionModel(**vision.sim) if vision is not None and vision.sim else VisionModel()

    def sensor_length(self, name: str) -> int:
        """1 for a scalar sensor, n for `float[n]`."""
        kind = self.sensors[name].type
        return int(kind.split("[")[1].rstrip("]")) if "[" in kind else 1


def load_platform(path: str | Path = DEFAULT_PLATFORM) -> RobotPlatform:
    return RobotPlatform(load(PlatformFile, path))
