"""Overlap resolution against the static field (walls, goal walls, posts) and between robots.

Walls and posts are one list of capsules (a segment with a radius; a post is a segment of
length 0), so that a point is tested against all of them in one numpy pass, and only points
near some obstacle (a box test) are tested at all.
"""

from typing import cast

import numpy as np

from sim.arrays import Bools, Floats
from sim.field import Obstacles

SLOP = 1e-7  # m: pushed-apart bodies end this far beyond touching


class StaticCapsules:
    """Walls and posts as capsules (start a, direction e, radius), with boxes grown by a margin."""

    def __init__(self, obstacles: Obstacles, margin: float) -> None:
        seg, posts = obstacles.segments, obstacles.circles
        self.a = np.concatenate([seg[:, 0:2], posts[:, 0:2]])
        self.e = np.concatenate([seg[:, 2:4] - seg[:, 0:2], np.zeros((len(posts), 2))])
        self.radius = np.concatenate([np.zeros(len(seg)), posts[:, 2]])
        length2 = (self.e * self.e).sum(axis=1)
        self.inv_length2 = np.where(length2 > 0, 1.0 / np.where(length2 > 0, length2, 1.0), 0.0)
        # The way out for a centre exactly on a capsule's axis: the segment's left normal (+x for a post).
        length = np.sqrt(length2)
        self.fallback = np.where(
            (length > 0)[:, None],
            np.column_stack([-self.e[:, 1], self.e[:, 0]]) / np.maximum(length, 1e-300)[:, None],
            [1.0, 0.0],
        )
        end = self.a + self.e
        grow = (self.radius + margin)[:, None]
        self.lo = np.minimum(self.a, end) - grow
        self.hi = np.maximum(self.a, end) + grow

    def near(self, p: Floats) -> Bools:
        """Points (N, 2) within `margin` (of the constructor) plus their radius of some capsule."""
        inside: Bools = ((p[:, None, :] >= self.lo) & (p[:, None, :] <= self.hi)).all(axis=2).any(axis=1)
        return inside

    def push_out(self, p: Floats, radius: float, touch: float = 0.0) -> tuple[int, Bools]:
        """Move points p (M, 2) of circles with `radius` out of every capsule, in place.

        Returns (how: 0 nothing moved, 1 moved and settled, 2 moved and to be checked again;
        touching: within `touch` of a capsule, per point). "Settled": every moved point was pushed
        out of one capsule only and no other one is within the push distance, so that the push
        cannot have made a new overlap with a wall or post.
        """
        wx = p[:, 0:1] - self.a[:, 0]
        wy = p[:, 1:2] - self.a[:, 1]
        s = np.minimum(np.maximum((wx * self.e[:, 0] + wy * self.e[:, 1]) * self.inv_length2, 0.0), 1.0)
        dx = wx - s * self.e[:, 0]  # from the closest point to the centre
        dy = wy - s * self.e[:, 1]
        d = np.hypot(dx, dy)
        reach = radius + self.radius
        touching = (d < reach + touch).any(axis=1)
        pen = reach - d
        if not (pen > 1e-12).any():
            return 0, touching
        # Out to a hair beyond contact (SLOP), so that pushes from several sides settle quickly.
        k = np.where(pen > 0.0, pen + SLOP, 0.0) / np.maximum(d, 1e-12)
        on_axis = d < 1e-12
        if on_axis.any():  # the direction (dx, dy) is lost: use the fallback, unit length
            k = np.where(on_axis, np.maximum(pen, 0.0) + SLOP, k)
            dx = np.where(on_axis, self.fallback[:, 0], dx)
            dy = np.where(on_axis, self.fallback[:, 1], dy)
        p[:, 0] += (k * dx).sum(axis=1)
        p[:, 1] += (k * dy).sum(axis=1)
        deepest = np.maximum(pen.max(axis=1, keepdims=True), 0.0)
        close = (pen > -deepest - 1e-9).sum(axis=1)  # capsules within the push distance
        settled = (close[deepest[:, 0] > 1e-12] <= 1).all()
        return (1 if settled else 2), touching


def separate_pairs(
    p: Floats, radius: float, touch: float = 0.0, pinned: Bools | None = None
) -> tuple[bool, Bools, Bools]:
    """Push circles of equal `radius` at p (N, 2) apart, in place.

    A pinned circle (one held by a wall) does not give way to an unpinned one, which then moves
    the whole way; otherwise both move half. Without this, a robot pushed against a wall by
    another would bounce between wall and robot, closing the gap by half per pass only.
    Returns (moved, touching per circle, pinned: also those touching a pinned one).
    """
    dx = p[:, None, 0] - p[None, :, 0]
    dy = p[:, None, 1] - p[None, :, 1]
    d = np.hypot(dx, dy)
    np.fill_diagonal(d, np.inf)
    contact = d < 2 * radius + touch
    # any(axis=1) of a 2-d array is an array; numpy's stubs also allow a scalar for any axis.
    touching = cast(Bools, contact.any(axis=1))
    if pinned is None:
        pinned = np.zeros(len(p), dtype=bool)
    held = pinned | (contact & pinned[None, :]).any(axis=1)
    pen = 2 * radius - d
    if not (pen > 1e-12).any():
        return False, touching, held
    share = np.where(pinned[:, None] == pinned[None, :], 0.5, np.where(pinned[:, None], 0.0, 1.0))
    k = share * np.where(pen > 0.0, pen + SLOP, 0.0) / np.maximum(d, 1e-12)
    together = d < 1e-12
    if together.any():  # two at the same place: apart along x, the higher index to +x
        order = np.sign(np.arange(len(p))[:, None] - np.arange(len(p))[None, :])
        k = np.where(together, share * (pen + SLOP), k)
        dx = np.where(together, order, dx)
    p[:, 0] += (k * dx).sum(axis=1)
    p[:, 1] += (k * dy).sum(axis=1)
    return True, touching, held
