// Capsules of the static field (walls and goal walls as segments, posts as segments of length 0)
// as StaticCapsules in sim/contact.py holds them, shared by contact.cpp and world.cpp.
#pragma once
#include <cstdint>
#include <vector>

namespace dds {

constexpr double kSlop = 1e-7;  // m: pushed-apart bodies end this far beyond touching (contact.py)

struct Capsules {
    const double *a, *e, *radius, *inv_length2, *fallback, *lo, *hi;
    int m;

    // Within the grown box of some capsule (StaticCapsules.near).
    bool near(double x, double y) const {
        for (int k = 0; k < m; ++k)
            if (x >= lo[2 * k] && y >= lo[2 * k + 1] && x <= hi[2 * k] && y <= hi[2 * k + 1]) return true;
        return false;
    }
};

// StaticCapsules.push_out for the points `rows` of p (x, y pairs), in place: 0 nothing moved,
// 1 moved and settled, 2 moved and to be checked again; touching[r] per row.
int push_out(const Capsules& c, std::vector<double>& p, const std::vector<int>& rows, double radius,
             double touch, std::vector<uint8_t>& touching);

}  // namespace dds
