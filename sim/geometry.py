"""Ray casting and swept-circle tests against segments and circles, vectorised with numpy.

Rays are given by broadcastable arrays: origins of shape (..., 1) and unit directions of shape
(..., B), so that the laser's 181 beams of one robot share one origin and the per-origin terms
are computed once per robot, not once per beam.
"""

import numpy as np

INF = np.inf


def cast(ox, oy, dx, dy, segments: np.ndarray, circles: np.ndarray, max_range: float) -> np.ndarray:
    """Distance along each ray to the first segment or circle, `max_range` when nothing is nearer.

    Example: a ray from (0, 0) along +x against the segment x = 2 gives 2.0.
    Origins inside a circle (a robot's own body) do not see that circle.
    """
    ox, oy, dx, dy = (np.asarray(a, dtype=np.float64)[..., None] for a in (ox, oy, dx, dy))
    best = np.full(np.broadcast_shapes(ox.shape, dx.shape)[:-1], max_range, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        if len(segments):
            ax, ay = segments[:, 0], segments[:, 1]
            ex, ey = segments[:, 2] - ax, segments[:, 3] - ay
            wx, wy = ax - ox, ay - oy  # per origin and segment only
            denom = dx * ey - dy * ex
            t = (wx * ey - wy * ex) / denom
            s = (wx * dy - wy * dx) / denom
            hit = (s >= 0.0) & (s <= 1.0) & (t >= 0.0)
            np.minimum(best, np.where(hit, t, INF).min(axis=-1), out=best)
        if len(circles):
            wx, wy = circles[:, 0] - ox, circles[:, 1] - oy
            c = wx * wx + wy * wy - circles[:, 2] ** 2
            b = wx * dx + wy * dy
            # An origin inside a circle gives a negative t (its own body is not seen).
            t = b - np.sqrt(b * b - c)
            np.minimum(best, np.where(t >= 0.0, t, INF).min(axis=-1), out=best)
    return best


def segment_normals(segments: np.ndarray) -> np.ndarray:
    """Unit normals (S, 2) of segments, pointing to the left of the direction p1 -> p2."""
    e = segments[:, 2:4] - segments[:, 0:2]
    n = np.stack([-e[:, 1], e[:, 0]], axis=1)
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def closest_on_segments(px, py, segments: np.ndarray):
    """For points (N,) and segments (S, 4): the closest points (N, S) as x, y and their distances."""
    ax, ay = segments[:, 0], segments[:, 1]
    ex, ey = segments[:, 2] - ax, segments[:, 3] - ay
    length2 = ex * ex + ey * ey
    s = np.clip(((px[:, None] - ax) * ex + (py[:, None] - ay) * ey) / length2, 0.0, 1.0)
    cx, cy = ax + s * ex, ay + s * ey
    return cx, cy, np.hypot(px[:, None] - cx, py[:, None] - cy)


def sweep_point(p, v, segments: np.ndarray, normals: np.ndarray, circles: np.ndarray, radius: float):
    """First contact of a circle of `radius` moving from p by v (one step) with segments or circles.

    Returns (fraction of the step in [0, 1], unit contact normal pointing toward the moving circle,
    index into circles or -1-index into segments), or None when nothing is hit. A circle that
    already touches and moves inward is hit at fraction 0; one moving away is not hit.
    """
    px, py = p
    vx, vy = v
    best, normal, which = INF, None, 0
    with np.errstate(divide="ignore", invalid="ignore"):
        if len(segments):
            s0 = (px - segments[:, 0]) * normals[:, 0] + (py - segments[:, 1]) * normals[:, 1]
            vn = vx * normals[:, 0] + vy * normals[:, 1]
            side = np.where(s0 >= 0.0, 1.0, -1.0)
            t = (side * radius - s0) / vn
            t = np.where(np.abs(s0) < radius, 0.0, t)
            moving_in = side * vn < 0.0
            hx, hy = px + t * vx, py + t * vy
            ex, ey = segments[:, 2] - segments[:, 0], segments[:, 3] - segments[:, 1]
            u = ((hx - segments[:, 0]) * ex + (hy - segments[:, 1]) * ey) / (ex * ex + ey * ey)
            ok = moving_in & (t >= 0.0) & (t <= 1.0) & (u >= 0.0) & (u <= 1.0)
            if ok.any():
                i = int(np.argmin(np.where(ok, t, INF)))
                best, normal, which = float(t[i]), normals[i] * side[i], -1 - i
            # The segment ends are circles of radius 0.
            ends = np.concatenate([segments[:, 0:2], segments[:, 2:4]])
            hit = _sweep_circles(px, py, vx, vy, ends[:, 0], ends[:, 1], np.full(len(ends), radius))
            if hit is not None and hit[0] < best:
                best, normal, which = hit[0], hit[1], -1 - (hit[2] % len(segments))
        if len(circles):
            hit = _sweep_circles(px, py, vx, vy, circles[:, 0], circles[:, 1], circles[:, 2] + radius)
            if hit is not None and hit[0] < best:
                best, normal, which = hit
    return None if normal is None else (best, np.asarray(normal, dtype=np.float64), which)


def _sweep_circles(px, py, vx, vy, cx, cy, r):
    wx, wy = px - cx, py - cy
    a = vx * vx + vy * vy
    b = wx * vx + wy * vy
    c = wx * wx + wy * wy - r * r
    if a == 0.0:
        return None
    disc = b * b - a * c
    t = (-b - np.sqrt(np.maximum(disc, 0.0))) / a
    t = np.where(c <= 0.0, 0.0, t)  # already touching
    ok = (disc >= 0.0) & (b < 0.0) & (t >= 0.0) & (t <= 1.0)
    if not ok.any():
        return None
    i = int(np.argmin(np.where(ok, t, INF)))
    hx, hy = px + t[i] * vx - cx[i], py + t[i] * vy - cy[i]
    d = np.hypot(hx, hy)
    normal = (hx / d, hy / d) if d > 0 else (-vx / np.sqrt(a), -vy / np.sqrt(a))
    return float(t[i]), normal, i
