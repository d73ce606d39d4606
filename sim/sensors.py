"""Simulated sensors of the platform file: laser, infrared, vision, odometry, bumper, robot id.

All robots and all beams are computed at once (`Sensors.read` gives a `SensorFrame`, a
structure of arrays); `SensorFrame.robot(i)` and `read_sensors` give the per-robot dictionaries
the controllers take. Noise comes from one numpy Generator drawn in a fixed order, so a seed
gives the same readings on every run; without a generator the sensors are exact.
"""

from dataclasses import dataclass
from dataclasses import field as dataclass_field

import numpy as np

from sim.geometry import cast, cast_fans
from sim.noise import GaussianTable, OdometryModel, VisionModel
from sim.world import World, wrap

IMPLEMENTED = {
    "ir", "laser", "ball_seen", "ball_angle", "ball_dist", "goal_opp_seen", "goal_opp_angle",
    "goal_opp_dist", "goal_own_seen", "goal_own_angle", "goal_own_dist", "robot_seen", "robot_angle",
    "robot_dist", "odo_x", "odo_y", "odo_phi", "bumper", "robot_id",
}  # fmt: skip
VISION_TARGETS = ("ball", "goal_opp", "goal_own", "robot")


@dataclass
class SensorFrame:
    """Readings of all robots in one cycle: arrays (N, length) for vectors, (N,) for scalars."""

    arrays: dict[str, np.ndarray] = dataclass_field(default_factory=dict)
    kinds: dict[str, type] = dataclass_field(default_factory=dict)

    def robot(self, i: int) -> dict:
        return {name: self._value(name, i) for name in self.arrays}

    def _value(self, name: str, i: int):
        value = self.arrays[name][i]
        return value if self.kinds[name] is np.ndarray else self.kinds[name](value)

    def robots(self) -> list[dict]:
        """One dictionary per robot: float64 arrays, Python bools, ints and floats."""
        columns = {}
        for name, values in self.arrays.items():
            columns[name] = list(values) if self.kinds[name] is np.ndarray else values.tolist()
        names = list(columns)
        return [dict(zip(names, row, strict=True)) for row in zip(*columns.values(), strict=True)]


class Sensors:
    """The sensor models of a world's platform, with their noise state and odometry drift."""

    def __init__(
        self,
        world: World,
        rng: np.random.Generator | None = None,
        vision: VisionModel | None = None,
        odometry: OdometryModel = OdometryModel(),
    ):
        platform = world.platform
        vision = vision or getattr(platform, "vision", None) or VisionModel()
        unknown = sorted(set(platform.sensors) - IMPLEMENTED)
        if unknown:
            raise ValueError(f"platform {platform.name}: the simulator has no model for sensors {unknown}")
        if platform.laser_fov > np.pi + 1e-9:
            raise ValueError(
                f"platform {platform.name}: laser fields of view above 180 degrees are not simulated"
            )
        self.world, self.rng, self.vision, self.odometry = world, rng, vision, odometry
        self.names = list(platform.sensors)
        self.kinds = {name: _kind(platform.sensors[name].type) for name in self.names}
        n = world.n
        p = platform
        beams = p.laser_mount[2] - p.laser_fov / 2 + np.linspace(0.0, p.laser_fov, p.laser_beams)
        self._beam_cos, self._beam_sin = np.cos(beams), np.sin(beams)
        self._ir_cos, self._ir_sin = np.cos(p.ir_mounts[:, 2]), np.sin(p.ir_mounts[:, 2])
        self.robot_id = np.array([int((world.team[:i] == world.team[i]).sum()) for i in range(n)])
        goals = [world.field.opponent_goal_of, world.field.goal_of]
        goal_xy = np.array([[g(world.team_names[t]).centre for t in world.team] for g in goals])
        self._targets = np.zeros((2, n, len(VISION_TARGETS)))
        self._targets[:, :, 1] = goal_xy[0].T
        self._targets[:, :, 2] = goal_xy[1].T
        self._not_self = ~np.eye(n, dtype=bool)
        self._odo_start = world.start_pose.copy()
        self._odo_cos, self._odo_sin = np.cos(self._odo_start[:, 2]), np.sin(self._odo_start[:, 2])
        self._circle_buffer = np.zeros((len(world.posts) + n + 1, 3))
        self._circle_buffer[: len(world.posts)] = world.posts
        self._circle_buffer[len(world.posts) :, 2] = world.radius
        self._circle_buffer[-1, 2] = world.physics.radius
        self._odo_error = np.zeros((n, 3))
        self._odo_last = world.pose.copy()
        self._odo_scale = np.zeros(n)
        if rng is not None:
            self.gauss = GaussianTable(rng)
            self._odo_scale = rng.normal(0.0, odometry.scale_error, n)

    def reset_odometry(self, indices=None) -> None:
        """Odometry starts again at the robots' present poses (after a restart or when joining)."""
        idx = slice(None) if indices is None else np.asarray(indices)
        self._odo_start[idx] = self.world.pose[idx]
        self._odo_last[idx] = self.world.pose[idx]
        self._odo_error[idx] = 0.0
        self._odo_cos, self._odo_sin = np.cos(self._odo_start[:, 2]), np.sin(self._odo_start[:, 2])

    def read(self) -> SensorFrame:
        w, p = self.world, self.world.platform
        out: dict[str, np.ndarray] = {}
        noise = None
        if self.rng is not None:
            # All Gaussian noise of the cycle in one window: laser, infrared, vision (8), odometry (3).
            noise = self.gauss.normal(1.0, (w.n, p.laser_beams + len(p.ir_mounts) + 11))
        out["laser"], out["ir"] = self._ranges(noise)
        self._vision(out, None if noise is None else noise[:, -11:-3])
        self._odometry(out, None if noise is None else noise[:, -3:])
        out["bumper"] = w.bumper.copy()
        out["robot_id"] = self.robot_id
        return SensorFrame({name: out[name] for name in self.names}, self.kinds)

    def _circles(self) -> np.ndarray:
        """Posts, active robots and the ball as circles (x, y, r)."""
        w, buf = self.world, self._circle_buffer
        posts = len(w.posts)
        buf[posts : posts + w.n, :2] = w.pose[:, :2]
        buf[-1, :2] = w.ball[:2]
        if w.active.all():
            return buf
        return buf[np.concatenate([np.ones(posts, bool), w.active, [True]])]

    def _ranges(self, noise: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        w, p = self.world, self.world.platform
        x, y = w.pose[:, 0:1], w.pose[:, 1:2]
        c, s = np.cos(w.pose[:, 2:3]), np.sin(w.pose[:, 2:3])
        circles = self._circles()
        mx, my = p.laser_mount[0], p.laser_mount[1]
        laser = cast_fans(
            (x + c * mx - s * my)[:, 0],
            (y + s * mx + c * my)[:, 0],
            w.pose[:, 2] + p.laser_mount[2],
            p.laser_fov / 2,
            c * self._beam_cos - s * self._beam_sin,
            s * self._beam_cos + c * self._beam_sin,
            w.segments,
            w.normals,
            circles,
            p.laser_max,
        )
        m = p.ir_mounts
        ir = cast(
            x + c * m[:, 0] - s * m[:, 1],
            y + s * m[:, 0] + c * m[:, 1],
            c * self._ir_cos - s * self._ir_sin,
            s * self._ir_cos + c * self._ir_sin,
            w.segments,
            circles,
            p.ir_range[1],
        )
        if noise is not None:
            beams = p.laser_beams
            # No noise on "no echo": it stays exactly the maximum range.
            laser = np.where(laser < p.laser_max, laser + p.laser_noise * noise[:, :beams], laser)
            ir = np.where(ir < p.ir_range[1], ir + p.ir_noise * noise[:, beams : beams + len(ir[0])], ir)
            # (np.minimum/np.maximum: np.clip's Python wrapper costs more than the arithmetic here)
            np.minimum(np.maximum(laser, 0.0, out=laser), p.laser_max, out=laser)
            np.minimum(ir, p.ir_range[1], out=ir)
        np.maximum(ir, p.ir_range[0], out=ir)  # exact ranges are within [0, max] already
        if not w.active.all():
            laser[~w.active] = p.laser_max
            ir[~w.active] = p.ir_range[1]
        return laser, ir

    def _vision(self, out: dict, noise: np.ndarray | None) -> None:
        w, v = self.world, self.vision
        n = w.n
        x, y, phi = w.pose[:, 0], w.pose[:, 1], w.pose[:, 2]
        rows = np.arange(n)
        # The nearest other robot in view, of either team.
        dx = x[None, :] - x[:, None]
        dy = y[None, :] - y[:, None]
        dist = np.hypot(dx, dy)
        visible = (w.active[None, :] & w.active[:, None]) & self._not_self
        all_round = v.fov >= np.pi  # an omnidirectional camera: no bearing test
        if not all_round:
            visible &= np.abs(wrap(np.arctan2(dy, dx) - phi[:, None])) <= v.fov
        nearest = np.argmin(np.where(visible, dist, np.inf), axis=1)
        # Targets in the order of VISION_TARGETS: ball, opponent goal, own goal, nearest robot.
        tx, ty = self._targets[0].copy(), self._targets[1].copy()  # goals filled in once
        tx[:, 0], ty[:, 0] = w.ball[0], w.ball[1]
        tx[:, 3], ty[:, 3] = x[nearest], y[nearest]
        tx -= x[:, None]
        ty -= y[:, None]
        d = np.hypot(tx, ty)
        a = wrap(np.arctan2(ty, tx) - phi[:, None])
        seen = (d <= v.max_dist) & w.active[:, None]
        if not all_round:
            seen &= np.abs(a) <= v.fov
        seen[:, 0] &= ~self._ball_hidden(dx, dy, tx[:, 0], ty[:, 0])
        seen[:, 3] &= visible[rows, nearest]
        if noise is not None:
            a = wrap(a + v.angle_noise * noise[:, :4])
            d = d * (1.0 + v.dist_noise * noise[:, 4:])
            seen &= self.rng.random((n, 4)) >= v.dropout
        a = np.where(seen, a, 0.0)
        d = np.where(seen, d, 0.0)
        for k, name in enumerate(VISION_TARGETS):
            out[f"{name}_seen"] = seen[:, k]
            out[f"{name}_angle"] = a[:, k]
            out[f"{name}_dist"] = d[:, k]

    def _ball_hidden(self, dx, dy, ex, ey) -> np.ndarray:
        """Robots whose line of sight (ex, ey) to the ball passes through another robot's body;
        (dx, dy)[i, j] is robot j seen from robot i."""
        w = self.world
        length2 = np.maximum(ex * ex + ey * ey, 1e-12)
        s = np.minimum(np.maximum((dx * ex[:, None] + dy * ey[:, None]) / length2[:, None], 0.0), 1.0)
        gap = np.hypot(dx - s * ex[:, None], dy - s * ey[:, None])
        blocks = (gap < w.radius) & w.active[None, :] & self._not_self
        return blocks.any(axis=1)

    def _odometry(self, out: dict, noise: np.ndarray | None) -> None:
        w, o = self.world, self.odometry
        pose = w.pose
        start = self._odo_start
        dx, dy = pose[:, 0] - start[:, 0], pose[:, 1] - start[:, 1]
        c, s = self._odo_cos, self._odo_sin
        forward, left, turned = c * dx + s * dy, c * dy - s * dx, pose[:, 2] - start[:, 2]
        if noise is not None:
            moved = pose - self._odo_last
            ds = np.sqrt(np.hypot(moved[:, 0], moved[:, 1]))
            error = self._odo_error
            error[:, 0:2] += noise[:, 0:2] * (o.position_walk * ds)[:, None]
            error[:, 2] += (
                noise[:, 2] * o.heading_walk * np.sqrt(np.abs(wrap(moved[:, 2])))
                + o.heading_per_metre * ds * ds
            )
            self._odo_last = pose.copy()
            scale = 1.0 + self._odo_scale
            forward, left, turned = (
                forward * scale + error[:, 0],
                left * scale + error[:, 1],
                turned + error[:, 2],
            )
        out["odo_x"], out["odo_y"], out["odo_phi"] = forward, left, wrap(turned)


def _kind(type_text: str) -> type:
    if "[" in type_text:
        return np.ndarray
    return {"bool": bool, "int": int, "float": float}[type_text]


def read_sensors(world: World, sensors: Sensors | None = None) -> list[dict]:
    """Per-robot sensor dictionaries of `world` (exact readings unless a noisy `sensors` is given)."""
    return (sensors or Sensors(world)).read().robots()
