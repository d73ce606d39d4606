"""Python wrappers of the gmd-robot extension functions (see ../gmd-robot.yaml).

They must compute exactly what platform_ext.hpp computes, bit for bit.
"""

import math


def wrap_angle(a: float) -> float:
    # C's remainder(+-inf, y) is NaN where math.remainder raises.
    return math.remainder(a, 2.0 * math.pi) if not math.isinf(a) else math.nan


def deadband(x: float, d: float) -> float:
    return 0.0 if abs(x) <= d else x
