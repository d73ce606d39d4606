// Robots pushed out of walls, posts (capsules) and each other: the loop of
// World._separate_robots with StaticCapsules.push_out and separate_pairs (sim/contact.py),
// the same steps in the same order, for all active robots in one call.
#include <cmath>
#include <cstdint>
#include <vector>

#include "contact.hpp"

namespace dds {

// push_out over the points `rows` of p (x, y pairs); returns how (0, 1, 2) and sets touching.
int push_out(const Capsules& c, std::vector<double>& p, const std::vector<int>& rows, double radius,
             double touch, std::vector<uint8_t>& touching) {
    const int m = c.m;
    std::vector<double> dx(rows.size() * m), dy(rows.size() * m), pen(rows.size() * m), d(rows.size() * m);
    bool any = false;
    for (size_t r = 0; r < rows.size(); ++r) {
        const double px = p[2 * rows[r]], py = p[2 * rows[r] + 1];
        bool near_one = false;
        for (int k = 0; k < m; ++k) {
            const double wx = px - c.a[2 * k], wy = py - c.a[2 * k + 1];
            const double ex = c.e[2 * k], ey = c.e[2 * k + 1];
            const double s = std::fmin(std::fmax((wx * ex + wy * ey) * c.inv_length2[k], 0.0), 1.0);
            const size_t at = r * m + k;
            dx[at] = wx - s * ex;
            dy[at] = wy - s * ey;
            d[at] = std::hypot(dx[at], dy[at]);
            const double reach = radius + c.radius[k];
            near_one = near_one || d[at] < reach + touch;
            pen[at] = reach - d[at];
            any = any || pen[at] > 1e-12;
        }
        touching[r] = near_one;
    }
    if (!any) return 0;
    bool settled = true;
    for (size_t r = 0; r < rows.size(); ++r) {
        double sx = 0.0, sy = 0.0, deepest = 0.0;
        for (int k = 0; k < m; ++k) {
            const size_t at = r * m + k;
            double k_push, ux = dx[at], uy = dy[at];
            if (d[at] < 1e-12) {  // the direction is lost: the fallback, unit length
                k_push = std::fmax(pen[at], 0.0) + kSlop;
                ux = c.fallback[2 * k];
                uy = c.fallback[2 * k + 1];
            } else {
                k_push = (pen[at] > 0.0 ? pen[at] + kSlop : 0.0) / std::fmax(d[at], 1e-12);
            }
            sx += k_push * ux;
            sy += k_push * uy;
            deepest = std::fmax(deepest, pen[at]);
        }
        p[2 * rows[r]] += sx;
        p[2 * rows[r] + 1] += sy;
        if (deepest > 1e-12) {
            int close = 0;
            for (int k = 0; k < m; ++k) close += pen[r * m + k] > -deepest - 1e-9;
            settled = settled && close <= 1;
        }
    }
    return settled ? 1 : 2;
}

}  // namespace dds

namespace {

using dds::Capsules;
constexpr double kSlop = dds::kSlop;

// separate_pairs: returns whether anything moved; touching and pinned (becomes held) per circle.
bool separate_pairs(std::vector<double>& p, int n, double radius, double touch,
                    std::vector<uint8_t>& touching, std::vector<uint8_t>& pinned) {
    std::vector<double> d(n * n);
    std::vector<uint8_t> held(pinned);
    bool any = false;
    for (int i = 0; i < n; ++i) {
        bool contact_any = false;
        for (int j = 0; j < n; ++j) {
            const double v = i == j ? INFINITY : std::hypot(p[2 * i] - p[2 * j], p[2 * i + 1] - p[2 * j + 1]);
            d[i * n + j] = v;
            const bool contact = v < 2 * radius + touch;
            contact_any = contact_any || contact;
            if (contact && pinned[j]) held[i] = 1;
            any = any || 2 * radius - v > 1e-12;
        }
        touching[i] = contact_any;
    }
    if (!any) {
        pinned = held;
        return false;
    }
    std::vector<double> shift(2 * n, 0.0);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            if (i == j) continue;
            const double share = pinned[i] == pinned[j] ? 0.5 : (pinned[i] ? 0.0 : 1.0);
            const double v = d[i * n + j], pen = 2 * radius - v;
            double dx = p[2 * i] - p[2 * j];
            const double dy = p[2 * i + 1] - p[2 * j + 1];
            double k;
            if (v < 1e-12) {  // at the same place: apart along x, the higher index to +x
                k = share * (pen + kSlop);
                dx = i > j ? 1.0 : -1.0;
            } else {
                k = share * (pen > 0.0 ? pen + kSlop : 0.0) / std::fmax(v, 1e-12);
            }
            shift[2 * i] += k * dx;
            shift[2 * i + 1] += k * dy;
        }
    }
    for (int i = 0; i < 2 * n; ++i) p[i] += shift[i];
    pinned = held;
    return true;
}

}  // namespace

extern "C" {

// pose: n x 3 (x, y changed in place); capsules as in StaticCapsules; bumper: n, written.
// Returns the number of passes made.
int32_t dds_separate(double* pose, const uint8_t* active, int32_t n, double radius, double touch,
                 int32_t iterations, const double* a, const double* e, const double* cap_radius,
                 const double* inv_length2, const double* fallback, int32_t m, const double* lo_hi,
                 uint8_t* bumper) {
    const Capsules caps{a, e, cap_radius, inv_length2, fallback, lo_hi, lo_hi + 2 * m, m};
    std::vector<int> idx;
    for (int i = 0; i < n; ++i) {
        bumper[i] = 0;
        if (active[i]) idx.push_back(i);
    }
    const int na = static_cast<int>(idx.size());
    if (na == 0) return 0;
    std::vector<double> p(2 * na);
    for (int r = 0; r < na; ++r) p[2 * r] = pose[3 * idx[r]], p[2 * r + 1] = pose[3 * idx[r] + 1];
    std::vector<uint8_t> touching(na, 0), pinned(na, 0), near_static(na), near_robot(na);
    std::vector<int> rows;
    auto find_rows = [&]() {
        rows.clear();
        for (int r = 0; r < na; ++r)
            if (caps.near(p[2 * r], p[2 * r + 1])) rows.push_back(r);
    };
    find_rows();
    int passes = 0;
    for (; passes < iterations;) {
        ++passes;
        int how = 0;
        if (!rows.empty()) {
            how = dds::push_out(caps, p, rows, radius, touch, near_static);
            for (size_t r = 0; r < rows.size(); ++r) {
                touching[rows[r]] |= near_static[r];
                pinned[rows[r]] |= near_static[r];
            }
        }
        const bool pushed = separate_pairs(p, na, radius, touch, near_robot, pinned);
        for (int r = 0; r < na; ++r) touching[r] |= near_robot[r];
        if (!pushed && how < 2) break;  // nothing moved, or one wall each and no robot
        if (pushed) find_rows();  // robots pushed by others may have come near a wall
    }
    for (int r = 0; r < na; ++r) {
        pose[3 * idx[r]] = p[2 * r];
        pose[3 * idx[r] + 1] = p[2 * r + 1];
        bumper[idx[r]] = touching[r];
    }
    return passes;
}

}  // extern "C"
