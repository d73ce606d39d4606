// The robots' drive (World._drive) and the ball's quick free-rolling test (World._rolls_freely),
// the same arithmetic as sim/world.py for all robots in one call.
#include <cmath>
#include <cstdint>

namespace {
constexpr double kPi = 3.14159265358979323846;
inline double wrap(double a) { return a - 2.0 * kPi * std::nearbyint(a * (0.5 / kPi)); }
inline double clamp(double v, double lo, double hi) { return std::fmin(std::fmax(v, lo), hi); }
}  // namespace

extern "C" {

// limits: max_speed, max_turn, max_accel, max_turn_accel. command: n x 3 (u, w, kick).
void dds_drive(double* pose, double* speed, const uint8_t* active, const double* command, int32_t n,
               const double* limits, double dt) {
    const double du = limits[2] * dt, dw = limits[3] * dt;
    for (int i = 0; i < n; ++i) {
        const double target_u = clamp(command[3 * i], -limits[0], limits[0]);
        const double target_w = clamp(command[3 * i + 1], -limits[1], limits[1]);
        double u = speed[2 * i] + clamp(target_u - speed[2 * i], -du, du);
        double w = speed[2 * i + 1] + clamp(target_w - speed[2 * i + 1], -dw, dw);
        if (!active[i]) u = w = 0.0;
        speed[2 * i] = u;
        speed[2 * i + 1] = w;
        // Midpoint rule: exact for straight motion, second order on arcs.
        const double mid = pose[3 * i + 2] + 0.5 * w * dt;
        pose[3 * i] += u * dt * std::cos(mid);
        pose[3 * i + 1] += u * dt * std::sin(mid);
        pose[3 * i + 2] = wrap(pose[3 * i + 2] + w * dt);
    }
}

// 1 when nothing is within reach of the ball's path in this step: no static box (lo_hi: m lows
// then m highs, x, y) overlaps the path's box and every active robot is farther than reach.
int32_t dds_rolls_freely(const double* ball, double dt, const double* lo_hi, int32_t m,
                         const double* pose, const uint8_t* active, int32_t n, double reach) {
    const double px = ball[0], py = ball[1];
    const double ex = ball[2] * dt, ey = ball[3] * dt;
    const double end_x = px + ex, end_y = py + ey;
    const double lo_x = std::fmin(px, end_x) - 1e-9, lo_y = std::fmin(py, end_y) - 1e-9;
    const double hi_x = std::fmax(px, end_x) + 1e-9, hi_y = std::fmax(py, end_y) + 1e-9;
    const double* hi = lo_hi + 2 * m;
    for (int k = 0; k < m; ++k)
        if (lo_hi[2 * k] <= hi_x && lo_hi[2 * k + 1] <= hi_y && hi[2 * k] >= lo_x && hi[2 * k + 1] >= lo_y)
            return 0;
    // e = end - pos, as numpy computes it (not vel * dt: the rounding of the sum counts).
    const double fx = end_x - px, fy = end_y - py;
    const double length2 = fx * fx + fy * fy;
    for (int i = 0; i < n; ++i) {
        if (!active[i]) continue;
        const double wx = pose[3 * i] - px, wy = pose[3 * i + 1] - py;
        const double s = length2 > 0 ? clamp((wx * fx + wy * fy) / length2, 0.0, 1.0) : 0.0;
        if (!(std::hypot(wx - s * fx, wy - s * fy) > reach + 1e-6)) return 0;
    }
    return 1;
}

}  // extern "C"
