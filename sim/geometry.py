"""Ray casting and swept-circle tests against segments and circles, vectorised with numpy.

Rays are given by broadcastable arrays: origins of shape (..., 1) and unit directions of shape
(..., B), so that the laser's 181 beams of one robot share one origin and the per-origin terms
are computed once per robot, not once per beam.
"""

import numpy as np
import numpy.typing as npt

from sim.arrays import Floats, Ints

INF = np.inf
TWO_PI = 2.0 * np.pi

# A swept contact: the fraction of the step, the unit normal (2,), which obstacle (see sweep_point).
Hit = tuple[float, Floats, int]


def cast(
    ox: npt.ArrayLike,
    oy: npt.ArrayLike,
    dx: npt.ArrayLike,
    dy: npt.ArrayLike,
    segments: Floats,
    circles: Floats,
    max_range: float,
) -> Floats:
    """Distance along each ray to the first segment or circle, `max_range` when nothing is nearer.

    Example: a ray from (0, 0) along +x against the segment x = 2 gives 2.0.
    Origins inside a circle (a robot's own body) do not see that circle.
    """
    ox, oy, dx, dy = (np.asarray(a, dtype=np.float64)[..., None] for a in (ox, oy, dx, dy))
    best = np.full(np.broadcast_shapes(ox.shape, dx.shape)[:-1], max_range, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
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


def segment_normals(segments: Floats) -> Floats:
    """Unit normals (S, 2) of segments, pointing to the left of the direction p1 -> p2."""
    e = segments[:, 2:4] - segments[:, 0:2]
    n = np.stack([-e[:, 1], e[:, 0]], axis=1)
    normals: Floats = n / np.linalg.norm(n, axis=1, keepdims=True)
    return normals


def closest_on_segments(px: Floats, py: Floats, segments: Floats) -> tuple[Floats, Floats, Floats]:
    """For points (N,) and segments (S, 4): the closest points (N, S) as x, y and their distances."""
    ax, ay = segments[:, 0], segments[:, 1]
    ex, ey = segments[:, 2] - ax, segments[:, 3] - ay
    length2 = ex * ex + ey * ey
    s = np.clip(((px[:, None] - ax) * ex + (py[:, None] - ay) * ey) / length2, 0.0, 1.0)
    cx, cy = ax + s * ex, ay + s * ey
    return cx, cy, np.hypot(px[:, None] - cx, py[:, None] - cy)


def sweep_point(
    p: Floats, v: Floats, segments: Floats, normals: Floats, circles: Floats, radius: float
) -> Hit | None:
    """First contact of a circle of `radius` moving from p by v (one step) with segments or circles.

    Returns (fraction of the step in [0, 1], unit contact normal pointing toward the moving circle,
    index into circles or -1-index into segments), or None when nothing is hit. A circle that
    already touches and moves inward is hit at fraction 0; one moving away is not hit.
    """
    px, py = p
    vx, vy = v
    best, normal, which = INF, None, 0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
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


def _sweep_circles(
    px: float, py: float, vx: float, vy: float, cx: Floats, cy: Floats, r: Floats
) -> tuple[float, tuple[float, float], int] | None:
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


def cast_fans(
    ox: Floats,
    oy: Floats,
    centre: Floats,
    half: float,
    cos_beam: Floats,
    sin_beam: Floats,
    segments: Floats,
    normals: Floats,
    circles: Floats,
    max_range: float,
) -> Floats:
    """Distances (N, B) along fans of B beams evenly spread over [-half, half] about `centre` (N,).

    The same result as `cast`, but each (origin, obstacle) pair only visits the beams inside the
    angle the obstacle covers, so the work grows with the beams that can hit something rather
    than with beams x obstacles. Needs half <= pi / 2 (a fan of at most 180 degrees).
    `cos_beam`, `sin_beam` (N, B) are the world directions of the beams.
    """
    n, beams = cos_beam.shape
    ns = len(segments)
    ox, oy, centre = ox[:, None], oy[:, None], centre[:, None]
    # Segments: the angles of both ends from each origin, relative to the fan centre.
    ax, ay = segments[:, 0] - ox, segments[:, 1] - oy
    bx, by = segments[:, 2] - ox, segments[:, 3] - oy
    ends = _wrap(np.arctan2(np.concatenate([ay, by], axis=1), np.concatenate([ax, bx], axis=1)) - centre)
    lo, hi = np.minimum(ends[:, :ns], ends[:, ns:]), np.maximum(ends[:, :ns], ends[:, ns:])
    # A segment seen across the back (+-pi) covers [hi, pi] and [-pi, lo]; only one of the two
    # parts can reach a fan of at most 180 degrees.
    behind, front = hi - lo > np.pi, hi <= half
    lo, hi = (
        np.where(behind, np.where(front, hi, -np.pi), lo),
        np.where(behind, np.where(front, np.pi, lo), hi),
    )
    h = ax * normals[:, 0] + ay * normals[:, 1]  # signed distance of the segment's line
    lo[np.abs(h) < 1e-12] = 4.0  # seen edge-on: no beam (4 rad is outside any fan)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # h = 0: edge-on, not used
        # Along a beam d, the line is at t = h / (d . n) = 1 / (d . n / h).
        qx_s, qy_s = normals[:, 0] / h, normals[:, 1] / h
    # Circles: the angle they cover.
    wx, wy = circles[:, 0] - ox, circles[:, 1] - oy
    d2 = wx * wx + wy * wy
    c = d2 - circles[:, 2] ** 2
    spread = np.arcsin(np.minimum(circles[:, 2] / np.sqrt(d2), 1.0))
    middle = _wrap(np.arctan2(wy, wx) - centre)
    lo_c = np.where(c > 0.0, middle - spread, 4.0)  # an origin inside: its own body
    # Pairs in one flat list: first all (origin, segment), then all (origin, circle).
    first, count = _beam_range(
        np.concatenate([lo.ravel(), lo_c.ravel()]),
        np.concatenate([hi.ravel(), (middle + spread).ravel()]),
        half,
        beams,
    )
    origin = np.concatenate([np.repeat(np.arange(n), ns), np.repeat(np.arange(n), len(circles))])
    pair, ray = _enumerate(first, count, origin * beams)
    qx = np.concatenate([qx_s.ravel(), wx.ravel()])[pair]
    qy = np.concatenate([qy_s.ravel(), wy.ravel()])[pair]
    dot = qx * cos_beam.ravel()[ray] + qy * sin_beam.ravel()[ray]
    line = pair < n * ns
    cc = np.concatenate([np.zeros(n * ns), c.ravel()])[pair]
    with np.errstate(divide="ignore", over="ignore"):
        t = np.where(line, 1.0 / dot, dot - np.sqrt(np.maximum(dot * dot - cc, 0.0)))
    out = np.full(n * beams, max_range)
    np.minimum.at(out, ray, np.where(t >= 0.0, t, max_range))
    return out.reshape(n, beams)


def _wrap(a: Floats) -> Floats:
    # Faster than the floating-point modulo, and the same within rounding: angles into [-pi, pi].
    return a - TWO_PI * np.rint(a * (1.0 / TWO_PI))


def _beam_range(lo: Floats, hi: Floats, half: float, beams: int) -> tuple[Ints, Ints]:
    """First beam index and number of beams whose angle lies in [lo, hi] (angles from the fan centre)."""
    per_radian = (beams - 1) / (2.0 * half)
    eps = 1e-9  # in beams: a beam through a shared corner belongs to both segments
    with np.errstate(invalid="ignore"):
        first = np.ceil(np.maximum((lo + half) * per_radian - eps, 0.0))
        last = np.floor(np.minimum((hi + half) * per_radian + eps, beams - 1.0))
        count = np.maximum(last - first + 1.0, 0.0)
    return first.astype(np.int64), count.astype(np.int64)


def _enumerate(first: Ints, count: Ints, base: Ints) -> tuple[Ints, Ints]:
    """(pair, ray) for every beam of every pair with count > 0; ray = base[pair] + beam index."""
    pairs = np.flatnonzero(count)
    c = count[pairs]
    pair = np.repeat(pairs, c)
    # Within the run of one pair, the ray is base + first + the position in the run.
    shift = np.repeat(np.cumsum(c) - c - first[pairs] - base[pairs], c)
    return pair, np.arange(len(pair)) - shift
