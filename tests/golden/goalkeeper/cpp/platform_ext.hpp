// C++ wrappers of the gmd-robot extension functions (see ../gmd-robot.yaml).
// They must compute exactly what platform_ext.py computes, bit for bit.
#pragma once
#include <cmath>

namespace dd_platform {

inline double wrap_angle(double a) { return std::remainder(a, 2.0 * 3.141592653589793); }

inline double deadband(double x, double d) { return std::fabs(x) <= d ? 0.0 : x; }

}  // namespace dd_platform
