"""Simulated sensors of the platform file: laser, infrared, vision, odometry, bumper, robot id.

All robots and all beams are computed at once (`Sensors.read` gives a `SensorFrame`, a
structure of arrays, sim/frame.py); `SensorFrame.robot(i)` and `read_sensors` give the per-robot
dictionaries the controllers take, `SensorFrame.pack_into` the compiled controllers' flat input
rows. Noise comes from one numpy Generator drawn in a fixed order, so a seed gives the same
readings on every run; without a generator the sensors are exact.

By default the ray casting, vision and odometry run in the native kernel (sim/native, one call
per cycle); the numpy code here is the reference it is tested against (`native=False`, or
DD_SIM_NATIVE=0).
"""

import ctypes
from collections.abc import Sequence
from typing import cast

import numpy as np

from sim import geometry
from sim import native as native_kernel
from sim.arrays import Bools, Floats
from sim.frame import (
    NATIVE_FLAGS,
    NATIVE_SCALARS,
    VISION_TARGETS,
    BlockPlaces,
    FramePool,
    Reading,
    SensorArray,
    SensorFrame,
)
from sim.noise import GaussianTable, OdometryModel, VisionModel
from sim.world import World, wrap

IMPLEMENTED = {
    "ir", "laser", "ball_seen", "ball_angle", "ball_dist", "goal_opp_seen", "goal_opp_angle",
    "goal_opp_dist", "goal_own_seen", "goal_own_angle", "goal_own_dist", "robot_seen", "robot_angle",
    "robot_dist", "odo_x", "odo_y", "odo_phi", "bumper", "robot_id",
}  # fmt: skip


class Sensors:
    """The sensor models of a world's platform, with their noise state and odometry drift."""

    def __init__(
        self,
        world: World,
        rng: np.random.Generator | None = None,
        vision: VisionModel | None = None,
        odometry: OdometryModel = OdometryModel(),
        native: bool | None = None,
    ) -> None:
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
        self._kernel: ctypes.CDLL | None = None
        if native_kernel.enabled() if native is None else native:
            self._kernel = native_kernel.library()
            self._config = self._native_config()
            self._bound: tuple[Floats | Bools, ...] = ()
            self._uniform = np.empty((n, len(VISION_TARGETS)))
            self._uniform_address = self._uniform.ctypes.data
            self._noise_size = n * (p.laser_beams + len(p.ir_mounts) + 11)
            if rng is not None:
                _check_buffer("noise table", self.gauss.table)
                self._table_address = self.gauss.table.ctypes.data
                self._noise_starts = len(self.gauss.table) - self._noise_size
            self._read_kernel = self._kernel.dds_read
            self._places = self._block_places()
            self._pool, self._pool_row = self._new_pool(), 0

    def reset_odometry(self, indices: Sequence[int] | None = None) -> None:
        """Odometry starts again at the robots' present poses (after a restart or when joining)."""
        idx = slice(None) if indices is None else np.asarray(indices)
        self._odo_start[idx] = self.world.pose[idx]
        self._odo_last[idx] = self.world.pose[idx]
        self._odo_error[idx] = 0.0
        # In place: the native kernel holds pointers to these arrays.
        np.cos(self._odo_start[:, 2], out=self._odo_cos)
        np.sin(self._odo_start[:, 2], out=self._odo_sin)

    def read(self) -> SensorFrame:
        """The readings of every robot in the world as it is now (noise drawn if there is a generator)."""
        if self._kernel is not None:
            return self._read_native()
        w, p = self.world, self.world.platform
        out: dict[str, SensorArray] = {}
        noise = uniform = None
        if self.rng is not None:
            # All Gaussian noise of the cycle in one window: laser, infrared, vision (8), odometry (3);
            # then the vision's dropouts (the native path draws both in the same order).
            noise = self.gauss.normal(1.0, (w.n, p.laser_beams + len(p.ir_mounts) + 11))
            uniform = self.rng.random((w.n, len(VISION_TARGETS)))
        out["laser"], out["ir"] = self._ranges(noise)
        self._vision(out, None if noise is None else noise[:, -11:-3], uniform)
        self._odometry(out, None if noise is None else noise[:, -3:])
        out["bumper"] = w.bumper.copy()
        out["robot_id"] = self.robot_id
        return SensorFrame({name: out[name] for name in self.names}, self.kinds)

    def _native_config(self) -> native_kernel.SensorConfig:
        """The kernel's view of the platform, the field and this object's odometry state."""
        w, p, v, o = self.world, self.world.platform, self.vision, self.odometry
        goals = np.ascontiguousarray(
            np.stack([self._targets[k][:, j] for j in (1, 2) for k in (0, 1)], axis=1)
        )
        # Robot-frame beam directions (the numpy path rotates the same table).
        self._native_arrays = keep = {
            "beam_cos": np.ascontiguousarray(self._beam_cos),
            "beam_sin": np.ascontiguousarray(self._beam_sin),
            "ir_mounts": np.ascontiguousarray(p.ir_mounts, dtype=np.float64),
            "ir_cos": np.ascontiguousarray(self._ir_cos),
            "ir_sin": np.ascontiguousarray(self._ir_sin),
            "segments": np.ascontiguousarray(w.segments, dtype=np.float64),
            "normals": np.ascontiguousarray(w.normals, dtype=np.float64),
            "posts": np.ascontiguousarray(w.posts, dtype=np.float64).reshape(-1, 3),
            "goals": goals,
            "odo_start": self._odo_start,
            "odo_cos": self._odo_cos,
            "odo_sin": self._odo_sin,
            "odo_error": self._odo_error,
            "odo_last": self._odo_last,
            "odo_scale": np.ascontiguousarray(self._odo_scale, dtype=np.float64),
        }
        for name in ("odo_start", "odo_cos", "odo_sin", "odo_error", "odo_last"):
            _check_buffer(name, keep[name])
        c = native_kernel.SensorConfig()
        c.n, c.beams, c.n_ir = w.n, p.laser_beams, len(p.ir_mounts)
        c.n_segments, c.n_posts, c.all_round = len(w.segments), len(keep["posts"]), int(v.fov >= np.pi)
        for name, array in keep.items():
            setattr(c, name, array.ctypes.data)
        c.laser_mount_x, c.laser_mount_y, c.laser_mount_phi = (float(m) for m in p.laser_mount)
        c.laser_half, c.laser_max, c.laser_noise = p.laser_fov / 2, p.laser_max, p.laser_noise
        c.ir_min, c.ir_max, c.ir_noise = float(p.ir_range[0]), float(p.ir_range[1]), p.ir_noise
        c.radius, c.ball_radius = w.radius, w.physics.radius
        c.fov, c.max_dist, c.angle_noise, c.dist_noise, c.dropout = (
            v.fov, v.max_dist, v.angle_noise, v.dist_noise, v.dropout,
        )  # fmt: skip
        c.position_walk, c.heading_walk, c.heading_per_metre = (
            o.position_walk, o.heading_walk, o.heading_per_metre,
        )  # fmt: skip
        return c

    def _read_native(self) -> SensorFrame:
        w = self.world
        bound = self._bound
        if not bound or bound[0] is not w.pose or bound[1] is not w.active or bound[2] is not w.ball:
            self._bind()
        noise = uniform = None
        if self.rng is not None:
            # The same draws in the same order as the numpy path: the noise window, then dropouts.
            # The window is GaussianTable.normal(1.0, ...) without its copy: a view of the table
            # (scale 1 changes nothing); test_native checks that both paths read the same noise.
            noise = self._table_address + 8 * int(self.gauss.rng.integers(0, self._noise_starts))
            self.rng.random(out=self._uniform)
            uniform = self._uniform_address
        pool, row = self._pool, self._pool_row
        if row == len(pool.slots):
            pool = self._pool = self._new_pool()
            row = 0
        self._pool_row = row + 1
        floats_at, bits_at, bumper, bits, bits_as_floats = pool.slots[row]
        self._read_kernel(self._config_ref, noise, uniform, floats_at, bits_at)
        np.copyto(bumper, w.bumper)
        np.copyto(bits_as_floats, bits)  # the seen flags and the bumper as 0/1, for pack_into
        return SensorFrame(None, self.kinds, pool, row)

    def _block_places(self) -> BlockPlaces:
        """Where each sensor sits in a native frame's float block (see NATIVE_SCALARS)."""
        p, n = self.world.platform, self.world.n
        beams, n_ir = p.laser_beams, len(p.ir_mounts)
        places = {"laser": (0, beams, 1, beams), "ir": (n * beams, n_ir, 1, n_ir)}
        floats = n * (beams + n_ir)
        rows = (*NATIVE_SCALARS, *NATIVE_FLAGS, "robot_id")
        for k, name in enumerate(rows):
            places[name] = (floats + k * n, 1, 0, 1)
        return BlockPlaces(n, {name: places[name] for name in self.names}, zero=floats + len(rows) * n)

    def _new_pool(self) -> FramePool:
        p = self.world.platform
        return FramePool(self._places, self.names, self.robot_id, p.laser_beams, len(p.ir_mounts))

    def _bind(self) -> None:
        """Point the kernel at the world's present arrays (done again if the world replaces one)."""
        w, c = self.world, self._config
        for name, array, dtype, shape in (
            ("pose", w.pose, np.float64, (w.n, 3)),
            ("active", w.active, np.bool_, (w.n,)),
            ("ball", w.ball, np.float64, (4,)),
        ):
            if array.dtype != dtype or array.shape != shape or not array.flags.c_contiguous:
                raise ValueError(f"world.{name} must be a C-contiguous {np.dtype(dtype).name} array {shape}")
            setattr(c, name, array.ctypes.data)
        self._bound = (w.pose, w.active, w.ball)
        self._config_ref = ctypes.byref(c)

    def _circles(self) -> Floats:
        """Posts, active robots and the ball as circles (x, y, r)."""
        w, buf = self.world, self._circle_buffer
        posts = len(w.posts)
        buf[posts : posts + w.n, :2] = w.pose[:, :2]
        buf[-1, :2] = w.ball[:2]
        if w.active.all():
            return buf
        present: Floats = buf[np.concatenate([np.ones(posts, bool), w.active, [True]])]
        return present

    def _ranges(self, noise: Floats | None) -> tuple[Floats, Floats]:
        w, p = self.world, self.world.platform
        x, y = w.pose[:, 0:1], w.pose[:, 1:2]
        c, s = np.cos(w.pose[:, 2:3]), np.sin(w.pose[:, 2:3])
        circles = self._circles()
        mx, my = p.laser_mount[0], p.laser_mount[1]
        laser = geometry.cast_fans(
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
        ir = geometry.cast(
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

    def _vision(self, out: dict[str, SensorArray], noise: Floats | None, uniform: Floats | None) -> None:
        """The vision's readings into `out`; `noise` its Gaussian noise (N, 8), `uniform` the
        draws (N, 4) that decide its dropouts (both None: exact)."""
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
        if uniform is not None:
            seen &= uniform >= v.dropout
        a = np.where(seen, a, 0.0)
        d = np.where(seen, d, 0.0)
        for k, name in enumerate(VISION_TARGETS):
            out[f"{name}_seen"] = seen[:, k]
            out[f"{name}_angle"] = a[:, k]
            out[f"{name}_dist"] = d[:, k]

    def _ball_hidden(self, dx: Floats, dy: Floats, ex: Floats, ey: Floats) -> Bools:
        """Robots whose line of sight (ex, ey) to the ball passes through another robot's body;
        (dx, dy)[i, j] is robot j seen from robot i."""
        w = self.world
        length2 = np.maximum(ex * ex + ey * ey, 1e-12)
        s = np.minimum(np.maximum((dx * ex[:, None] + dy * ey[:, None]) / length2[:, None], 0.0), 1.0)
        gap = np.hypot(dx - s * ex[:, None], dy - s * ey[:, None])
        blocks = (gap < w.radius) & w.active[None, :] & self._not_self
        # any(axis=1) of a 2-d array is an array; numpy's stubs also allow a scalar for any axis.
        return cast(Bools, blocks.any(axis=1))

    def _odometry(self, out: dict[str, SensorArray], noise: Floats | None) -> None:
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
            self._odo_last[:] = pose
            scale = 1.0 + self._odo_scale
            forward, left, turned = (
                forward * scale + error[:, 0],
                left * scale + error[:, 1],
                turned + error[:, 2],
            )
        out["odo_x"], out["odo_y"], out["odo_phi"] = forward, left, wrap(turned)


def _check_buffer(name: str, array: Floats) -> None:
    if array.dtype != np.float64 or not array.flags.c_contiguous:
        raise ValueError(f"sensor state {name} must be a C-contiguous float64 array")


def _kind(type_text: str) -> type:
    """What a reading of a sensor of this platform type is: np.ndarray for a vector, else its Python type."""
    if "[" in type_text:
        return np.ndarray
    return {"bool": bool, "int": int, "float": float}[type_text]


def read_sensors(world: World, sensors: Sensors | None = None) -> list[Reading]:
    """Per-robot sensor dictionaries of `world` (exact readings unless a noisy `sensors` is given)."""
    return (sensors or Sensors(world)).read().robots()
