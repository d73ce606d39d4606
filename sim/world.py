"""Robots and ball on the field: unicycle kinematics with limits, kicker, ball rolling and bouncing.

All robots are one structure of arrays (pose (N, 3), speed (N, 2) as u, w) so that a step is a
few numpy operations whatever the team size. The ball moves by swept tests against the
walls, posts and robots, so it cannot pass through a thin post or a wall at the fixed step.
The whole step (drive, contacts, kick, ball) runs as one call of the native kernel (sim/native)
unless `native=False` (or DD_SIM_NATIVE=0): the numpy code here is the reference it is tested against.
"""

import ctypes
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np
import numpy.typing as npt

from sim import native as native_kernel
from sim.arrays import Bools, Floats
from sim.contact import StaticCapsules, separate_pairs
from sim.field import Field
from sim.geometry import segment_normals, sweep_point
from sim.platform import RobotPlatform

KICK_CONE = math.radians(30.0)  # the kicker hits a ball within +-30 degrees of the heading
BUMPER_RANGE = 1e-3  # m: the bumper ring reports contact within 1 mm
SEPARATION_PASSES = 60  # at most, per step; a pile of robots settles in a few


@dataclass(frozen=True)
class BallPhysics:
    """The ball's size and how it rolls and bounces."""

    radius: float = 0.11
    rolling_decel: float = 0.4  # m/s^2, carpet
    wall_restitution: float = 0.6  # outer walls
    soft_restitution: float = 0.3  # posts, goal walls and nets, robots
    max_bounces: int = 6  # per step; more only in a corner trap, where the ball then stops


def wrap(a: Floats) -> Floats:
    """Angles into [-pi, pi] (faster than a floating-point modulo)."""
    return a - 2.0 * np.pi * np.rint(a * (0.5 / np.pi))


class World:
    """The state of one field: N robots of one platform and a ball, advanced by `step`."""

    def __init__(
        self,
        field: Field,
        platform: RobotPlatform,
        poses: npt.ArrayLike,
        team: list[int],
        team_names: list[str],
        dt: float = 0.02,
        ball_physics: BallPhysics = BallPhysics(),
        native: bool | None = None,
    ) -> None:
        self.field, self.platform, self.dt = field, platform, dt
        self.physics = ball_physics
        self.team_names = list(team_names)
        self.team = np.asarray(team, dtype=np.int64)
        self.n = len(self.team)
        self.body = platform.body
        self.radius = float(platform.body.radius)
        self.start_pose = np.array(poses, dtype=np.float64).reshape(self.n, 3)
        self.pose = self.start_pose.copy()
        self.speed = np.zeros((self.n, 2))
        self.kick_held = np.zeros(self.n, dtype=bool)
        self.active = np.ones(self.n, dtype=bool)
        self.bumper = np.zeros(self.n, dtype=bool)
        self.touched = np.zeros(self.n, dtype=bool)  # robots that touched the ball in the last step
        self.ball = np.zeros(4)  # x, y, vx, vy
        self.time = 0.0
        self.cycle = 0
        obstacles = field.obstacles()
        self.segments = obstacles.segments
        self.normals = segment_normals(self.segments)
        self.posts = obstacles.circles
        n_walls = len(field.walls)
        self.segment_restitution = np.where(
            np.arange(len(self.segments)) < n_walls,
            ball_physics.wall_restitution,
            ball_physics.soft_restitution,
        )
        # Boxes of the static obstacles grown by the ball radius, for a cheap first test.
        lo = np.minimum(self.segments[:, 0:2], self.segments[:, 2:4])
        hi = np.maximum(self.segments[:, 0:2], self.segments[:, 2:4])
        lo = np.concatenate([lo, self.posts[:, :2] - self.posts[:, 2:3]])
        hi = np.concatenate([hi, self.posts[:, :2] + self.posts[:, 2:3]])
        self._static_lo = lo - ball_physics.radius
        self._static_hi = hi + ball_physics.radius
        self._robot_capsules = StaticCapsules(obstacles, self.radius + 0.1)
        self._ball_capsules = StaticCapsules(obstacles, ball_physics.radius)
        self._native: ctypes.CDLL | None = None
        if native_kernel.enabled() if native is None else native:
            self._native = native_kernel.library()
            self._native_setup()

    def _native_setup(self) -> None:
        b, ph, caps, balls = self.body, self.physics, self._robot_capsules, self._ball_capsules
        c = self._config = native_kernel.WorldConfig()
        c.n, c.n_segments, c.n_posts = self.n, len(self.segments), len(self.posts)
        c.max_bounces, c.n_capsules, c.iterations = ph.max_bounces, len(caps.a), SEPARATION_PASSES
        c.dt, c.robot_radius, c.ball_radius = self.dt, self.radius, ph.radius
        c.rolling_decel, c.soft_restitution = ph.rolling_decel, ph.soft_restitution
        c.kick_reach, c.kick_speed = b.kick_reach, b.kick_speed
        c.kick_cone, c.bumper_range = KICK_CONE, BUMPER_RANGE
        # Both capsule sets come from the same obstacles: only their boxes (margins) differ.
        static = {
            "limits": [b.max_speed, b.max_turn, b.max_accel, b.max_turn_accel],
            "segments": self.segments,
            "normals": self.normals,
            "restitution": self.segment_restitution,
            "posts": np.asarray(self.posts).reshape(-1, 3),
            "boxes": np.concatenate([self._static_lo, self._static_hi]),
            "a": caps.a,
            "e": caps.e,
            "radius": caps.radius,
            "inv_length2": caps.inv_length2,
            "fallback": caps.fallback,
            "ball_lo_hi": np.concatenate([balls.lo, balls.hi]),
            "robot_lo_hi": np.concatenate([caps.lo, caps.hi]),
        }
        self._native_static = {k: np.ascontiguousarray(v, dtype=np.float64) for k, v in static.items()}
        for name, array in self._native_static.items():  # kept alive here: the kernel has their addresses
            setattr(c, name, array.ctypes.data)
        self._config_ref = ctypes.byref(c)
        self._bound: tuple[Floats | Bools, ...] = ()
        self._command_address: tuple[Floats | None, int] = (None, 0)

    def _bind_native(self) -> None:
        """Point the kernel at the world's present arrays (again whenever one was replaced)."""
        n = self.n
        arrays: dict[str, tuple[Floats | Bools, type[np.generic], tuple[int, ...]]] = {
            "pose": (self.pose, np.float64, (n, 3)),
            "speed": (self.speed, np.float64, (n, 2)),
            "active": (self.active, np.bool_, (n,)),
            "bumper": (self.bumper, np.bool_, (n,)),
            "touched": (self.touched, np.bool_, (n,)),
            "kick_held": (self.kick_held, np.bool_, (n,)),
            "ball": (self.ball, np.float64, (4,)),
        }
        for name, (a, dtype, shape) in arrays.items():
            if a.dtype != dtype or a.shape != shape or not a.flags.c_contiguous:
                raise ValueError(f"world.{name} must be a C-contiguous {np.dtype(dtype).name} array {shape}")
            setattr(self._config, name, a.ctypes.data)
        self._bound = tuple(a for a, _, _ in arrays.values())

    def _native_step(self, native: ctypes.CDLL, command: Floats) -> None:
        b = self._bound
        if not (
            b
            and b[0] is self.pose
            and b[1] is self.speed
            and b[2] is self.active
            and b[3] is self.bumper
            and b[4] is self.touched
            and b[5] is self.kick_held
            and b[6] is self.ball
        ):
            self._bind_native()
        kept, address = self._command_address
        if command is not kept:  # the engine passes the same array every cycle
            command = np.ascontiguousarray(command, dtype=np.float64)
            if command.shape != (self.n, 3):
                raise ValueError(f"commands must be ({self.n}, 3), not {command.shape}")
            address = command.ctypes.data
            self._command_address = (command, address)
        native.dds_step(self._config_ref, address)

    # ----- placing things -----------------------------------------------------------------------

    def place_ball(self, pos: Sequence[float], vel: Sequence[float] = (0.0, 0.0)) -> None:
        self.ball[:] = (pos[0], pos[1], vel[0], vel[1])

    def place_robots(self, indices: Sequence[int] | None = None) -> None:
        """Robots back to their start poses, standing still (a restart)."""
        idx = np.arange(self.n) if indices is None else np.asarray(indices)
        self.pose[idx] = self.start_pose[idx]
        self.speed[idx] = 0.0

    # ----- the step -----------------------------------------------------------------------------

    def step(self, command: Floats) -> None:
        """Advance by one cycle with commands (N, 3): u, w, kick per robot (inactive rows ignored)."""
        if self._native is not None:
            self._native_step(self._native, command)
            self.time += self.dt
            self.cycle += 1
            return
        self.touched[:] = False
        self._drive(command)
        self._separate_robots()
        self._kick(command[:, 2] > 0.5)
        self._move_ball()
        self.time += self.dt
        self.cycle += 1

    def _drive(self, command: Floats) -> None:
        b, dt = self.body, self.dt
        # np.minimum/np.maximum rather than np.clip: its Python wrapper costs more than the work.
        target_u = np.minimum(np.maximum(command[:, 0], -b.max_speed), b.max_speed)
        target_w = np.minimum(np.maximum(command[:, 1], -b.max_turn), b.max_turn)
        du, dw = b.max_accel * dt, b.max_turn_accel * dt
        u = self.speed[:, 0] + np.minimum(np.maximum(target_u - self.speed[:, 0], -du), du)
        w = self.speed[:, 1] + np.minimum(np.maximum(target_w - self.speed[:, 1], -dw), dw)
        u[~self.active] = 0.0
        w[~self.active] = 0.0
        self.speed[:, 0], self.speed[:, 1] = u, w
        # Midpoint rule: exact for straight motion, second order on arcs.
        mid = self.pose[:, 2] + 0.5 * w * dt
        self.pose[:, 0] += u * dt * np.cos(mid)
        self.pose[:, 1] += u * dt * np.sin(mid)
        self.pose[:, 2] = wrap(self.pose[:, 2] + w * dt)

    def _separate_robots(self, iterations: int = SEPARATION_PASSES) -> None:
        """Push robots out of walls, posts and each other until nothing overlaps."""
        idx = np.flatnonzero(self.active)
        self.bumper[:] = False
        if not len(idx):
            return
        r, touch = self.radius, BUMPER_RANGE
        p = self.pose[idx, :2]
        touching = np.zeros(len(idx), dtype=bool)
        pinned = np.zeros(len(idx), dtype=bool)  # held by a wall, directly or through robots
        rows = np.flatnonzero(self._robot_capsules.near(p))
        for _ in range(iterations):
            how = 0
            if len(rows):
                q = p[rows]
                how, near_static = self._robot_capsules.push_out(q, r, touch)
                p[rows] = q
                touching[rows] |= near_static
                pinned[rows] |= near_static
            pushed, near_robot, pinned = separate_pairs(p, r, touch, pinned)
            touching |= near_robot
            if not pushed and how < 2:
                break  # nothing moved, or one wall each and no robot: no overlap is left
            if pushed:  # robots pushed by others may have come near a wall
                rows = np.flatnonzero(self._robot_capsules.near(p))
        self.pose[idx, :2] = p
        self.bumper[idx] = touching

    def _kick(self, pressed: Bools) -> None:
        rising = pressed & ~self.kick_held & self.active
        self.kick_held = pressed.copy()
        if not rising.any():
            return
        b = self.body
        dx, dy = self.ball[0] - self.pose[:, 0], self.ball[1] - self.pose[:, 1]
        gap = np.hypot(dx, dy) - self.radius - self.physics.radius
        bearing = np.abs(wrap(np.arctan2(dy, dx) - self.pose[:, 2]))
        can = rising & (gap <= b.kick_reach) & (bearing <= KICK_CONE)
        if can.any():
            i = int(np.flatnonzero(can)[np.argmin(gap[can])])
            phi = self.pose[i, 2]
            self.ball[2:] = (b.kick_speed * math.cos(phi), b.kick_speed * math.sin(phi))
            self.touched[i] = True

    def _robot_velocity(self, i: int) -> Floats:
        u, phi = self.speed[i, 0], self.pose[i, 2]
        return np.array([u * math.cos(phi), u * math.sin(phi)])

    def _move_ball(self) -> None:
        ph, dt = self.physics, self.dt
        rb = ph.radius
        reach = self.radius + rb
        if self._free_roll(reach):
            # Plain floats: the same IEEE operations as the array expressions, without their overhead.
            x, y, vx, vy = self.ball.tolist()
            speed = math.hypot(vx, vy)
            if speed > 0.0:
                scale = max(speed - ph.rolling_decel * dt, 0.0) / speed
                vx, vy = vx * scale, vy * scale
                self.ball[:] = (x + vx * dt, y + vy * dt, vx, vy)
            return
        pos, vel = self.ball[:2].copy(), self.ball[2:].copy()
        idx = np.flatnonzero(self.active)
        robots = self.pose[idx, :2]
        # Robots that moved into the ball push it out in front of them.
        d = np.hypot(robots[:, 0] - pos[0], robots[:, 1] - pos[1])
        for j in np.flatnonzero(d < reach):
            i = idx[j]
            n = (
                (pos - robots[j]) / d[j]
                if d[j] > 1e-12
                else np.array([math.cos(self.pose[i, 2]), math.sin(self.pose[i, 2])])
            )
            pos = robots[j] + n * reach
            vel = _bounce(vel, n, self._robot_velocity(i), ph.soft_restitution)
            self.touched[i] = True
        pos = self._out_of_walls(pos, rb)
        # Rolling friction.
        speed = math.hypot(vel[0], vel[1])
        if speed > 0.0:
            vel *= max(speed - ph.rolling_decel * dt, 0.0) / speed
        # Swept motion with bounces.
        left = 1.0
        for _ in range(ph.max_bounces):
            move = vel * dt * left
            if not move.any():
                break
            end = pos + move
            lo, hi = np.minimum(pos, end) - 1e-9, np.maximum(pos, end) + 1e-9
            # all(axis=1) of a 2-d array is an array; numpy's stubs also allow a scalar for any axis.
            near = cast(Bools, ((self._static_lo <= hi) & (self._static_hi >= lo)).all(axis=1))
            ns = len(self.segments)
            seg_idx = np.flatnonzero(near[:ns])
            post_idx = np.flatnonzero(near[ns:])
            dist = _point_segment_distance(robots, pos, end)
            rob_idx = np.flatnonzero(dist < reach + 1e-9)
            if not (len(seg_idx) or len(post_idx) or len(rob_idx)):
                pos = end
                break
            circles = np.concatenate(
                [self.posts[post_idx], np.column_stack([robots[rob_idx], np.full(len(rob_idx), self.radius)])]
            )
            hit = sweep_point(pos, move, self.segments[seg_idx], self.normals[seg_idx], circles, rb)
            if hit is None:
                pos = end
                break
            t, n, which = hit
            pos = pos + move * t + n * 1e-9
            if which < 0:
                vel = _bounce(vel, n, np.zeros(2), self.segment_restitution[seg_idx[-1 - which]])
            elif which < len(post_idx):
                vel = _bounce(vel, n, np.zeros(2), ph.soft_restitution)
            else:
                i = idx[rob_idx[which - len(post_idx)]]
                vel = _bounce(vel, n, self._robot_velocity(i), ph.soft_restitution)
                self.touched[i] = True
            left *= 1.0 - t
        else:
            vel[:] = 0.0  # trapped: too many bounces in one step
        self.ball[:2], self.ball[2:] = pos, vel

    def _free_roll(self, reach: float) -> bool:
        robots = self.pose[self.active, :2]
        return self._rolls_freely(self.ball[:2], self.ball[2:], robots, reach)

    def _rolls_freely(self, pos: Floats, vel: Floats, robots: Floats, reach: float) -> bool:
        """Nothing within reach of the ball's path in this step (the common case: one quick test)."""
        end = pos + vel * self.dt
        lo, hi = np.minimum(pos, end) - 1e-9, np.maximum(pos, end) + 1e-9
        if ((self._static_lo <= hi) & (self._static_hi >= lo)).all(axis=1).any():
            return False
        return not len(robots) or _point_segment_distance(robots, pos, end).min() > reach + 1e-6

    def _out_of_walls(self, pos: Floats, rb: float) -> Floats:
        """A ball pushed into a wall or post by a robot is put back on the field side."""
        p = pos.reshape(1, 2).copy()
        if self._ball_capsules.near(p)[0]:
            for _ in range(4):  # a corner may need more than one push
                if self._ball_capsules.push_out(p, rb)[0] < 2:
                    break
        ball: Floats = p[0]
        return ball


def _bounce(vel: Floats, n: Floats, surface: Floats, restitution: float) -> Floats:
    """Velocity after hitting a surface with normal n moving at `surface` velocity (no friction)."""
    rel = vel - surface
    vn = float(rel @ n)
    if vn >= 0.0:
        return vel
    return vel - (1.0 + restitution) * vn * n


def _point_segment_distance(points: Floats, a: Floats, b: Floats) -> Floats:
    e = b - a
    length2 = float(e @ e)
    w = points - a
    s = np.clip((w @ e) / length2, 0.0, 1.0) if length2 > 0 else np.zeros(len(points))
    distance: Floats = np.hypot(w[:, 0] - s * e[0], w[:, 1] - s * e[1])
    return distance
