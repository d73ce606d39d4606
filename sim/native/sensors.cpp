// Sensors of all robots in one call: laser fans, infrared rays, vision, odometry.
// The same arithmetic as the numpy reference in sim/sensors.py and sim/geometry.py (cast_fans,
// cast), in the same order of operations where that matters; noise arrives drawn by Python.
#include <cmath>
#include <cstdint>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// Round to the nearest integer, ties to even, as np.rint does (|x| < 2^51; a library call otherwise).
inline double rint(double x) {
    constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52: the sum's rounding does it
    if (!(std::fabs(x) < 2251799813685248.0)) return std::nearbyint(x);
    return (x + kShift) - kShift;  // not folded: no -ffast-math
}
inline double wrap(double a) { return a - kTwoPi * rint(a * (1.0 / kTwoPi)); }
// Plain comparisons (no NaN reaches these): std::fmin/fmax are library calls at -O2.
inline double min(double a, double b) { return b < a ? b : a; }
inline double max(double a, double b) { return b > a ? b : a; }

struct Circle {
    double x, y, r;
};

}  // namespace

extern "C" {

// Layout shared with sim/native/__init__.py (SensorConfig); pointers stay valid between calls.
struct SensorConfig {
    int32_t n, beams, n_ir, n_segments, n_posts, all_round;
    const double* pose;            // n x 3
    const uint8_t* active;         // n
    const double* ball;            // 4
    const double* beam_cos;        // beams: robot-frame beam directions
    const double* beam_sin;
    const double* ir_mounts;       // n_ir x 3
    const double* ir_cos;          // n_ir
    const double* ir_sin;
    const double* segments;        // n_segments x 4
    const double* normals;         // n_segments x 2
    const double* posts;           // n_posts x 3
    const double* goals;           // n x 4: opponent goal x, y, own goal x, y
    double laser_mount_x, laser_mount_y, laser_mount_phi, laser_half, laser_max, laser_noise;
    double ir_min, ir_max, ir_noise;
    double radius, ball_radius;
    double fov, max_dist, angle_noise, dist_noise, dropout;
    // odometry state, updated in place
    const double* odo_start;       // n x 3
    const double* odo_cos;         // n
    const double* odo_sin;
    double* odo_error;             // n x 3
    double* odo_last;              // n x 3
    const double* odo_scale;       // n
    double position_walk, heading_walk, heading_per_metre;
};

// noise: n x (beams + n_ir + 11) standard normals or null (exact sensors); uniform: n x 4 or null.
// floats: laser n x beams, ir n x n_ir, then 11 rows of n: angle[4], dist[4], odo x, y, phi.
// seen: 4 rows of n.
void dds_read(const SensorConfig* c, const double* noise, const double* uniform, double* floats,
              uint8_t* seen) {
    const int n = c->n, beams = c->beams, nir = c->n_ir, ns = c->n_segments;
    const int stride = beams + nir + 11;
    double* laser_out = floats;
    double* ir_out = floats + n * beams;
    double* angle_out = ir_out + n * nir;
    double* dist_out = angle_out + 4 * n;
    double* odo_out = dist_out + 4 * n;

    // Posts, active robots and the ball.
    std::vector<Circle> circles;
    circles.reserve(c->n_posts + n + 1);
    for (int k = 0; k < c->n_posts; ++k)
        circles.push_back({c->posts[3 * k], c->posts[3 * k + 1], c->posts[3 * k + 2]});
    for (int i = 0; i < n; ++i)
        if (c->active[i]) circles.push_back({c->pose[3 * i], c->pose[3 * i + 1], c->radius});
    circles.push_back({c->ball[0], c->ball[1], c->ball_radius});
    const int nc = static_cast<int>(circles.size());

    const double half = c->laser_half;
    const double per_radian = (beams - 1) / (2.0 * half);
    const double eps = 1e-9;  // in beams: a beam through a shared corner belongs to both segments
    std::vector<double> wcos(beams), wsin(beams), line_dot(beams);

    for (int i = 0; i < n; ++i) {
        const double x = c->pose[3 * i], y = c->pose[3 * i + 1], phi = c->pose[3 * i + 2];
        const double cp = std::cos(phi), sp = std::sin(phi);
        double* laser = laser_out + i * beams;
        double* ir = ir_out + i * nir;
        if (!c->active[i]) {
            for (int b = 0; b < beams; ++b) laser[b] = c->laser_max;
            for (int m = 0; m < nir; ++m) ir[m] = c->ir_max;
            continue;
        }
        // ----- laser: each obstacle visits only the beams inside the angle it covers
        const double mx = c->laser_mount_x, my = c->laser_mount_y;
        const double ox = x + cp * mx - sp * my, oy = y + sp * mx + cp * my;
        const double centre = phi + c->laser_mount_phi;
        // The fan (at most 180 degrees) lies in the half plane ahead of its centre direction:
        // what is wholly behind it, by a margin far above rounding, has no beam and is skipped
        // before its atan2 (the reference finds an empty beam range for it).
        const double fc = std::cos(centre), fs = std::sin(centre);
        auto behind = [&](double wx, double wy, double reach) {
            const double along = wx * fc + wy * fs + reach;
            return along < 0.0 && along * along > 1e-12 * (wx * wx + wy * wy + reach * reach);
        };
        for (int b = 0; b < beams; ++b) {
            wcos[b] = cp * c->beam_cos[b] - sp * c->beam_sin[b];
            wsin[b] = sp * c->beam_cos[b] + cp * c->beam_sin[b];
            line_dot[b] = 0.0;
        }
        // The beams [first, last] inside the angle [lo, hi] from the fan centre; false if none.
        auto beam_range = [&](double lo, double hi, int& first, int& last) {
            const double f = std::ceil(max((lo + half) * per_radian - eps, 0.0));
            const double l = std::floor(min((hi + half) * per_radian + eps, beams - 1.0));
            first = static_cast<int>(f), last = static_cast<int>(l);
            return l >= f;
        };
        for (int k = 0; k < ns; ++k) {
            const double* s = c->segments + 4 * k;
            const double ax = s[0] - ox, ay = s[1] - oy, bx = s[2] - ox, by = s[3] - oy;
            if (half <= 0.5 * kPi + 1e-9 && behind(ax, ay, 0.0) && behind(bx, by, 0.0)) continue;
            const double ea = wrap(std::atan2(ay, ax) - centre), eb = wrap(std::atan2(by, bx) - centre);
            double lo = min(ea, eb), hi = max(ea, eb);
            // Seen across the back (+-pi): only one of [hi, pi] and [-pi, lo] can reach the fan.
            if (hi - lo > kPi) {
                if (hi <= half) {
                    lo = hi;
                    hi = kPi;
                } else {
                    hi = lo;
                    lo = -kPi;
                }
            }
            const double h = ax * c->normals[2 * k] + ay * c->normals[2 * k + 1];
            if (std::fabs(h) < 1e-12) continue;  // seen edge-on
            const double qx = c->normals[2 * k] / h, qy = c->normals[2 * k + 1] / h;
            // Along a beam the line is at t = 1 / (d . q); the nearest line has the largest
            // positive d . q, and 1/x is monotonic in rounding too, so one division per beam
            // at the end gives exactly the minimum of the reference's t = 1 / dot.
            int first, last;
            if (!beam_range(lo, hi, first, last)) continue;
            for (int b = first; b <= last; ++b) line_dot[b] = max(line_dot[b], qx * wcos[b] + qy * wsin[b]);
        }
        for (int b = 0; b < beams; ++b) laser[b] = min(c->laser_max, 1.0 / line_dot[b]);  // 1/0: no line
        for (int k = 0; k < nc; ++k) {
            const double wx = circles[k].x - ox, wy = circles[k].y - oy, r = circles[k].r;
            const double d2 = wx * wx + wy * wy;
            const double cc = d2 - r * r;
            if (!(cc > 0.0)) continue;  // an origin inside: its own body
            if (half <= 0.5 * kPi + 1e-9 && behind(wx, wy, r)) continue;
            const double spread = std::asin(min(r / std::sqrt(d2), 1.0));
            const double middle = wrap(std::atan2(wy, wx) - centre);
            int first, last;
            if (!beam_range(middle - spread, middle + spread, first, last)) continue;
            for (int b = first; b <= last; ++b) {
                const double dot = wx * wcos[b] + wy * wsin[b];
                const double t = dot - std::sqrt(max(dot * dot - cc, 0.0));
                if (t >= 0.0 && t < laser[b]) laser[b] = t;
            }
        }
        // ----- infrared: every ray against every obstacle (few rays)
        for (int m = 0; m < nir; ++m) {
            const double* mount = c->ir_mounts + 3 * m;
            const double rx = x + cp * mount[0] - sp * mount[1], ry = y + sp * mount[0] + cp * mount[1];
            const double dx = cp * c->ir_cos[m] - sp * c->ir_sin[m];
            const double dy = sp * c->ir_cos[m] + cp * c->ir_sin[m];
            double best = c->ir_max;
            for (int k = 0; k < ns; ++k) {
                const double* s = c->segments + 4 * k;
                const double ex = s[2] - s[0], ey = s[3] - s[1];
                const double wx = s[0] - rx, wy = s[1] - ry;
                const double denom = dx * ey - dy * ex;
                const double t = (wx * ey - wy * ex) / denom;
                const double u = (wx * dy - wy * dx) / denom;
                if (u >= 0.0 && u <= 1.0 && t >= 0.0 && t < best) best = t;
            }
            for (int k = 0; k < nc; ++k) {
                const double wx = circles[k].x - rx, wy = circles[k].y - ry;
                const double cc = wx * wx + wy * wy - circles[k].r * circles[k].r;
                const double b = wx * dx + wy * dy;
                const double t = b - std::sqrt(b * b - cc);  // NaN for a miss, negative from inside
                if (t >= 0.0 && t < best) best = t;
            }
            ir[m] = best;
        }
        // ----- noise ("no echo" stays exactly the maximum range) and clipping
        if (noise != nullptr) {
            const double* row = noise + i * stride;
            for (int b = 0; b < beams; ++b) {
                double v = laser[b];
                if (v < c->laser_max) v = v + c->laser_noise * row[b];
                laser[b] = min(max(v, 0.0), c->laser_max);
            }
            for (int m = 0; m < nir; ++m) {
                double v = ir[m];
                if (v < c->ir_max) v = v + c->ir_noise * row[beams + m];
                ir[m] = min(v, c->ir_max);
            }
        }
        for (int m = 0; m < nir; ++m) ir[m] = max(ir[m], c->ir_min);
    }

    // ----- vision: ball, opponent goal, own goal, nearest other robot in view
    for (int i = 0; i < n; ++i) {
        const double x = c->pose[3 * i], y = c->pose[3 * i + 1], phi = c->pose[3 * i + 2];
        int nearest = -1;
        double nearest_d = INFINITY;
        for (int j = 0; j < n; ++j) {
            if (j == i || !c->active[i] || !c->active[j]) continue;
            const double dx = c->pose[3 * j] - x, dy = c->pose[3 * j + 1] - y;
            if (!c->all_round && !(std::fabs(wrap(std::atan2(dy, dx) - phi)) <= c->fov)) continue;
            const double d = std::hypot(dx, dy);
            if (d < nearest_d) nearest_d = d, nearest = j;
        }
        const int target_of = nearest < 0 ? 0 : nearest;
        const double tx[4] = {c->ball[0] - x, c->goals[4 * i] - x, c->goals[4 * i + 2] - x,
                              c->pose[3 * target_of] - x};
        const double ty[4] = {c->ball[1] - y, c->goals[4 * i + 1] - y, c->goals[4 * i + 3] - y,
                              c->pose[3 * target_of + 1] - y};
        // The ball is hidden when its line of sight passes through another robot's body.
        bool hidden = false;
        const double length2 = max(tx[0] * tx[0] + ty[0] * ty[0], 1e-12);
        for (int j = 0; j < n && !hidden; ++j) {
            if (j == i || !c->active[j]) continue;
            const double dx = c->pose[3 * j] - x, dy = c->pose[3 * j + 1] - y;
            const double s = min(max((dx * tx[0] + dy * ty[0]) / length2, 0.0), 1.0);
            hidden = std::hypot(dx - s * tx[0], dy - s * ty[0]) < c->radius;
        }
        for (int k = 0; k < 4; ++k) {
            double d = std::hypot(tx[k], ty[k]);
            double a = wrap(std::atan2(ty[k], tx[k]) - phi);
            bool ok = d <= c->max_dist && c->active[i];
            if (!c->all_round) ok = ok && std::fabs(a) <= c->fov;
            if (k == 0) ok = ok && !hidden;
            if (k == 3) ok = ok && nearest >= 0;
            if (noise != nullptr) {
                const double* row = noise + i * stride + beams + nir;
                a = wrap(a + c->angle_noise * row[k]);
                d = d * (1.0 + c->dist_noise * row[4 + k]);
                ok = ok && uniform[4 * i + k] >= c->dropout;
            }
            seen[k * n + i] = ok;
            angle_out[k * n + i] = ok ? a : 0.0;
            dist_out[k * n + i] = ok ? d : 0.0;
        }
    }

    // ----- odometry in the frame of the start pose, with scale error and random-walk drift
    for (int i = 0; i < n; ++i) {
        const double* p = c->pose + 3 * i;
        const double* start = c->odo_start + 3 * i;
        const double dx = p[0] - start[0], dy = p[1] - start[1];
        const double co = c->odo_cos[i], so = c->odo_sin[i];
        double forward = co * dx + so * dy, left = co * dy - so * dx, turned = p[2] - start[2];
        if (noise != nullptr) {
            const double* row = noise + i * stride + beams + nir + 8;
            double* last = c->odo_last + 3 * i;
            double* error = c->odo_error + 3 * i;
            const double ds = std::sqrt(std::hypot(p[0] - last[0], p[1] - last[1]));
            error[0] += row[0] * (c->position_walk * ds);
            error[1] += row[1] * (c->position_walk * ds);
            error[2] += row[2] * c->heading_walk * std::sqrt(std::fabs(wrap(p[2] - last[2]))) +
                        c->heading_per_metre * ds * ds;
            last[0] = p[0], last[1] = p[1], last[2] = p[2];
            const double scale = 1.0 + c->odo_scale[i];
            forward = forward * scale + error[0];
            left = left * scale + error[1];
            turned = turned + error[2];
        }
        odo_out[i] = forward;
        odo_out[n + i] = left;
        odo_out[2 * n + i] = wrap(turned);
    }
}

}  // extern "C"
