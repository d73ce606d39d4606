// The robots' drive (World._drive) and the ball's step (World._move_ball: the free-rolling test,
// robots pushing it, swept bounces off walls, posts and robots), the same arithmetic as
// sim/world.py and sim/geometry.py (sweep_point) in one call each.
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact.hpp"

namespace {
constexpr double kPi = 3.14159265358979323846;
inline double wrap(double a) { return a - 2.0 * kPi * std::nearbyint(a * (0.5 / kPi)); }
inline double clamp(double v, double lo, double hi) { return std::fmin(std::fmax(v, lo), hi); }

struct Vec {
    double x, y;
};

// The first contact of the sweep: fraction t, unit normal toward the ball, what was hit.
struct Hit {
    double t = INFINITY;
    Vec normal{0.0, 0.0};
    int kind = -1;   // -1 none, 0 segment, 1 post, 2 robot
    int index = -1;  // segment, post or robot index
};

// _sweep_circles for one circle: sets t and normal when hit.
bool sweep_circle(Vec p, Vec v, double cx, double cy, double r, double& t, Vec& normal) {
    const double wx = p.x - cx, wy = p.y - cy;
    const double a = v.x * v.x + v.y * v.y;
    const double b = wx * v.x + wy * v.y;
    const double c = wx * wx + wy * wy - r * r;
    if (a == 0.0) return false;
    const double disc = b * b - a * c;
    double tt = (-b - std::sqrt(std::fmax(disc, 0.0))) / a;
    if (c <= 0.0) tt = 0.0;  // already touching
    if (!(disc >= 0.0 && b < 0.0 && tt >= 0.0 && tt <= 1.0)) return false;
    const double hx = p.x + tt * v.x - cx, hy = p.y + tt * v.y - cy;
    const double d = std::hypot(hx, hy);
    t = tt;
    normal = d > 0 ? Vec{hx / d, hy / d} : Vec{-v.x / std::sqrt(a), -v.y / std::sqrt(a)};
    return true;
}

Vec bounce(Vec vel, Vec n, Vec surface, double restitution) {
    const double rx = vel.x - surface.x, ry = vel.y - surface.y;
    const double vn = rx * n.x + ry * n.y;
    if (vn >= 0.0) return vel;
    return {vel.x - (1.0 + restitution) * vn * n.x, vel.y - (1.0 + restitution) * vn * n.y};
}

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

// Layout shared with sim/native/__init__.py (WorldConfig); the pointers stay valid between calls.
struct WorldConfig {
    int32_t n, n_segments, n_posts, max_bounces, n_capsules, iterations;
    double dt, robot_radius, ball_radius, rolling_decel, soft_restitution;
    double kick_reach, kick_speed, kick_cone, bumper_range;
    const double* limits;       // max_speed, max_turn, max_accel, max_turn_accel
    const double* segments;     // n_segments x 4
    const double* normals;      // n_segments x 2
    const double* restitution;  // n_segments
    const double* posts;        // n_posts x 3
    const double* boxes;        // static boxes grown by the ball radius: (S + P) lows, then highs
    // StaticCapsules of the field: shared parts, then the boxes for the ball and for robots
    const double *a, *e, *radius, *inv_length2, *fallback, *ball_lo_hi, *robot_lo_hi;
    // the world's arrays, updated in place
    double* pose;        // n x 3
    double* speed;       // n x 2
    const uint8_t* active;
    uint8_t* bumper;
    uint8_t* touched;
    uint8_t* kick_held;
    double* ball;        // 4
};

// World._move_ball: ball (x, y, vx, vy) in place, touched[i] set for robots that hit it.
void dds_move_ball(const WorldConfig* c, double* ball, const double* pose, const double* speed,
                   const uint8_t* active, uint8_t* touched) {
    const double dt = c->dt, rb = c->ball_radius, reach = c->robot_radius + rb;
    const int n = c->n, ns = c->n_segments, np_ = c->n_posts;
    if (dds_rolls_freely(ball, dt, c->boxes, ns + np_, pose, active, n, reach)) {
        const double vx = ball[2], vy = ball[3];
        const double speed_ = std::hypot(vx, vy);
        if (speed_ > 0.0) {
            const double scale = std::fmax(speed_ - c->rolling_decel * dt, 0.0) / speed_;
            ball[2] = vx * scale, ball[3] = vy * scale;
            ball[0] = ball[0] + ball[2] * dt, ball[1] = ball[1] + ball[3] * dt;
        }
        return;
    }
    auto robot_velocity = [&](int i) {
        const double u = speed[2 * i], phi = pose[3 * i + 2];
        return Vec{u * std::cos(phi), u * std::sin(phi)};
    };
    std::vector<int> idx;
    for (int i = 0; i < n; ++i)
        if (active[i]) idx.push_back(i);
    Vec pos{ball[0], ball[1]}, vel{ball[2], ball[3]};
    // Robots that moved into the ball push it out in front of them (distances from the
    // position before any push, as the reference computes them once).
    std::vector<double> d0(idx.size());
    for (size_t j = 0; j < idx.size(); ++j)
        d0[j] = std::hypot(pose[3 * idx[j]] - pos.x, pose[3 * idx[j] + 1] - pos.y);
    for (size_t j = 0; j < idx.size(); ++j) {
        if (!(d0[j] < reach)) continue;
        const int i = idx[j];
        const double rx = pose[3 * i], ry = pose[3 * i + 1];
        const Vec normal = d0[j] > 1e-12 ? Vec{(pos.x - rx) / d0[j], (pos.y - ry) / d0[j]}
                                         : Vec{std::cos(pose[3 * i + 2]), std::sin(pose[3 * i + 2])};
        pos = {rx + normal.x * reach, ry + normal.y * reach};
        vel = bounce(vel, normal, robot_velocity(i), c->soft_restitution);
        touched[i] = 1;
    }
    // A ball pushed into a wall or post by a robot is put back on the field side.
    const dds::Capsules caps{c->a, c->e, c->radius, c->inv_length2, c->fallback,
                             c->ball_lo_hi, c->ball_lo_hi + 2 * c->n_capsules, c->n_capsules};
    if (caps.near(pos.x, pos.y)) {
        std::vector<double> p{pos.x, pos.y};
        const std::vector<int> rows{0};
        std::vector<uint8_t> touching(1);
        for (int k = 0; k < 4; ++k)  // a corner may need more than one push
            if (dds::push_out(caps, p, rows, rb, 0.0, touching) < 2) break;
        pos = {p[0], p[1]};
    }
    // Rolling friction.
    const double speed_ = std::hypot(vel.x, vel.y);
    if (speed_ > 0.0) {
        const double scale = std::fmax(speed_ - c->rolling_decel * dt, 0.0) / speed_;
        vel = {vel.x * scale, vel.y * scale};
    }
    // Swept motion with bounces.
    double left = 1.0;
    int bounces = 0;
    for (; bounces < c->max_bounces; ++bounces) {
        const Vec move{vel.x * dt * left, vel.y * dt * left};
        if (move.x == 0.0 && move.y == 0.0) break;
        const Vec end{pos.x + move.x, pos.y + move.y};
        const double lo_x = std::fmin(pos.x, end.x) - 1e-9, lo_y = std::fmin(pos.y, end.y) - 1e-9;
        const double hi_x = std::fmax(pos.x, end.x) + 1e-9, hi_y = std::fmax(pos.y, end.y) + 1e-9;
        const double* box_hi = c->boxes + 2 * (ns + np_);
        auto near = [&](int k) {
            return c->boxes[2 * k] <= hi_x && c->boxes[2 * k + 1] <= hi_y && box_hi[2 * k] >= lo_x &&
                   box_hi[2 * k + 1] >= lo_y;
        };
        // Robots near the path (_point_segment_distance from pos to end).
        const double fx = end.x - pos.x, fy = end.y - pos.y, length2 = fx * fx + fy * fy;
        std::vector<int> robots;
        for (int i : idx) {
            const double wx = pose[3 * i] - pos.x, wy = pose[3 * i + 1] - pos.y;
            const double s = length2 > 0 ? clamp((wx * fx + wy * fy) / length2, 0.0, 1.0) : 0.0;
            if (std::hypot(wx - s * fx, wy - s * fy) < reach + 1e-9) robots.push_back(i);
        }
        Hit hit;
        bool any_near = !robots.empty();
        // Segments (sweep_point): the face, then the ends as circles of radius 0.
        for (int k = 0; k < ns; ++k) {
            if (!near(k)) continue;
            any_near = true;
            const double* sg = c->segments + 4 * k;
            const double n0 = c->normals[2 * k], n1 = c->normals[2 * k + 1];
            const double s0 = (pos.x - sg[0]) * n0 + (pos.y - sg[1]) * n1;
            const double vn = move.x * n0 + move.y * n1;
            const double side = s0 >= 0.0 ? 1.0 : -1.0;
            double t = (side * rb - s0) / vn;
            if (std::fabs(s0) < rb) t = 0.0;
            const bool moving_in = side * vn < 0.0;
            const double hx = pos.x + t * move.x, hy = pos.y + t * move.y;
            const double ex = sg[2] - sg[0], ey = sg[3] - sg[1];
            const double u = ((hx - sg[0]) * ex + (hy - sg[1]) * ey) / (ex * ex + ey * ey);
            if (moving_in && t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0 && t < hit.t)
                hit = {t, {n0 * side, n1 * side}, 0, k};
        }
        // The ends: all starts, then all ends, as the reference concatenates them.
        {
            double best = INFINITY;
            Vec normal{};
            int which = -1;
            for (int e = 0; e < 2; ++e)
                for (int k = 0; k < ns; ++k) {
                    if (!near(k)) continue;
                    double t;
                    Vec nn;
                    if (sweep_circle(pos, move, c->segments[4 * k + 2 * e], c->segments[4 * k + 2 * e + 1], rb,
                                     t, nn) &&
                        t < best)
                        best = t, normal = nn, which = k;
                }
            if (which >= 0 && best < hit.t) hit = {best, normal, 0, which};
        }
        // Posts and robots as circles, posts first.
        {
            double best = INFINITY;
            Vec normal{};
            int kind = -1, which = -1;
            for (int k = 0; k < np_; ++k) {
                if (!near(ns + k)) continue;
                any_near = true;
                double t;
                Vec nn;
                const double* q = c->posts + 3 * k;
                if (sweep_circle(pos, move, q[0], q[1], q[2] + rb, t, nn) && t < best)
                    best = t, normal = nn, kind = 1, which = k;
            }
            for (int i : robots) {
                double t;
                Vec nn;
                if (sweep_circle(pos, move, pose[3 * i], pose[3 * i + 1], c->robot_radius + rb, t, nn) &&
                    t < best)
                    best = t, normal = nn, kind = 2, which = i;
            }
            if (kind >= 0 && best < hit.t) hit = {best, normal, kind, which};
        }
        if (!any_near || hit.kind < 0) {
            pos = end;
            break;
        }
        const double t = hit.t;
        const Vec nn = hit.normal;
        pos = {pos.x + move.x * t + nn.x * 1e-9, pos.y + move.y * t + nn.y * 1e-9};
        if (hit.kind == 0) {
            vel = bounce(vel, nn, {0.0, 0.0}, c->restitution[hit.index]);
        } else if (hit.kind == 1) {
            vel = bounce(vel, nn, {0.0, 0.0}, c->soft_restitution);
        } else {
            vel = bounce(vel, nn, robot_velocity(hit.index), c->soft_restitution);
            touched[hit.index] = 1;
        }
        left *= 1.0 - t;
    }
    if (bounces == c->max_bounces) vel = {0.0, 0.0};  // trapped: too many bounces in one step
    ball[0] = pos.x, ball[1] = pos.y, ball[2] = vel.x, ball[3] = vel.y;
}

int32_t dds_separate(double* pose, const uint8_t* active, int32_t n, double radius, double touch,
                     int32_t iterations, const double* a, const double* e, const double* cap_radius,
                     const double* inv_length2, const double* fallback, int32_t m, const double* lo_hi,
                     uint8_t* bumper);

// World._kick: on the rising edge of kick > 0.5, the nearest robot with the ball within reach
// and within the cone about its heading kicks it.
void dds_kick(const WorldConfig* c, const double* command) {
    const int n = c->n;
    int best = -1;
    double best_gap = INFINITY;
    for (int i = 0; i < n; ++i) {
        const bool pressed = command[3 * i + 2] > 0.5;
        const bool rising = pressed && !c->kick_held[i] && c->active[i];
        c->kick_held[i] = pressed;
        if (!rising) continue;
        const double dx = c->ball[0] - c->pose[3 * i], dy = c->ball[1] - c->pose[3 * i + 1];
        const double gap = std::hypot(dx, dy) - c->robot_radius - c->ball_radius;
        const double bearing = std::fabs(wrap(std::atan2(dy, dx) - c->pose[3 * i + 2]));
        if (gap <= c->kick_reach && bearing <= c->kick_cone && gap < best_gap) best = i, best_gap = gap;
    }
    if (best >= 0) {
        const double phi = c->pose[3 * best + 2];
        c->ball[2] = c->kick_speed * std::cos(phi);
        c->ball[3] = c->kick_speed * std::sin(phi);
        c->touched[best] = 1;
    }
}

// World.step without the clock: drive, contacts, kick, ball (commands n x 3: u, w, kick).
void dds_step(const WorldConfig* c, const double* command) {
    for (int i = 0; i < c->n; ++i) c->touched[i] = 0;
    dds_drive(c->pose, c->speed, c->active, command, c->n, c->limits, c->dt);
    dds_separate(c->pose, c->active, c->n, c->robot_radius, c->bumper_range, c->iterations, c->a, c->e,
                 c->radius, c->inv_length2, c->fallback, c->n_capsules, c->robot_lo_hi, c->bumper);
    dds_kick(c, command);
    dds_move_ball(c, c->ball, c->pose, c->speed, c->active, c->touched);
}

}  // extern "C"
