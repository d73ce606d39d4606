"""The simulator's native kernel: the per-cycle work in C++ (the `*.cpp` files here): the sensors
(laser, infrared, vision, odometry) in one call, the world step (drive, contacts, kick, ball) in another,
and the team blackboard with each team's compiled controllers (board.cpp) in a third.

`library()` compiles the sources on first use with g++ (-O2 -std=c++17, standard library only) in
a temporary folder with a time limit, caches the shared library by the hash of the sources and
flags, and loads it with ctypes. The numpy code in sim/sensors.py, sim/world.py, sim/contact.py
and sim/geometry.py and the Python blackboard (sim/blackboard.py) stay the reference;
`DD_SIM_NATIVE=0` selects them (tests/sim/test_native.py and tests/sim/test_blackboard.py compare).
"""

from __future__ import annotations

import ctypes
import os
import tempfile
from functools import cache
from pathlib import Path

from codegen.targets.cpp.build import CompileError, CompilerMissing, cpp_build

SOURCES = ("sensors.cpp", "contact.cpp", "world.cpp", "board.cpp")
HEADERS = ("contact.hpp",)
COMPILER = os.environ.get("DD_CXX", "g++")
# No fused multiply-add and no fast-math: the kernel rounds as the numpy reference does, step by
# step. -fno-math-errno only lets sqrt be the instruction (no errno for a negative argument); the
# vectoriser (not on by default at -O2 in g++ 12) packs the per-beam loops, same IEEE results.
# No -Werror here (a newer g++ must not stop the simulator); a test builds with it.
FLAGS = (
    "-O2", "-ftree-vectorize", "-fvect-cost-model=dynamic", "-std=c++17", "-fPIC", "-shared",
    "-ffp-contract=off", "-fno-math-errno", "-Wall", "-Wextra",
)  # fmt: skip
_HERE = Path(__file__).resolve().parent


class NativeBuildError(RuntimeError):
    """The kernel could not be compiled (no g++, a compile error or the time limit)."""


def enabled() -> bool:
    """Whether the simulator uses the kernel (the default) or the numpy reference (DD_SIM_NATIVE=0)."""
    return os.environ.get("DD_SIM_NATIVE", "1").strip().lower() not in ("0", "false", "no", "off")


def cache_dir() -> Path:
    """DD_SIM_NATIVE_CACHE, else $XDG_CACHE_HOME/dd-designer/sim-native (~/.cache by default)."""
    explicit = os.environ.get("DD_SIM_NATIVE_CACHE")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "dd-designer" / "sim-native"


def build() -> Path:
    """The shared library, compiled now unless the cache has it (codegen's `cpp_build`)."""
    folder = cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:  # a read-only home (a CI sandbox): the temporary folder still caches
        folder = Path(tempfile.gettempdir()) / f"dd-designer-{os.getuid()}" / "sim-native"
    sources = {name: (_HERE / name).read_bytes() for name in (*SOURCES, *HEADERS)}
    try:
        return cpp_build(sources, FLAGS, "libddsim.so", units=SOURCES, cache=folder, compiler=COMPILER).path
    except CompilerMissing as exc:
        raise NativeBuildError(
            f"the simulator's native kernel needs a C++ compiler: {COMPILER!r} not found "
            "(install g++, set DD_CXX, or run the numpy reference with DD_SIM_NATIVE=0)"
        ) from exc
    except CompileError as exc:
        raise NativeBuildError(f"{exc} (sim/native)") from exc


_P = ctypes.c_void_p
_D = ctypes.c_double
_I = ctypes.c_int32


def _fields(*groups: tuple[type, str]) -> list[tuple[str, type]]:
    """ctypes fields from (type, "name name ...") groups, in the order of the C struct."""
    return [(name, kind) for kind, names in groups for name in names.split()]


class SensorConfig(ctypes.Structure):
    """Mirror of `SensorConfig` in sensors.cpp (the pointers are numpy buffers kept alive by the owner)."""

    _fields_ = _fields(
        (_I, "n beams n_ir n_segments n_posts all_round"),
        (_P, "pose active ball beam_cos beam_sin ir_mounts ir_cos ir_sin segments normals posts goals"),
        (_D, "laser_mount_x laser_mount_y laser_mount_phi laser_half laser_max laser_noise"),
        (_D, "ir_min ir_max ir_noise radius ball_radius fov max_dist angle_noise dist_noise dropout"),
        (_P, "odo_start odo_cos odo_sin odo_error odo_last odo_scale"),
        (_D, "position_walk heading_walk heading_per_metre"),
    )


class WorldConfig(ctypes.Structure):
    """Mirror of `WorldConfig` in world.cpp (the pointers are numpy buffers kept alive by the world)."""

    _fields_ = _fields(
        (_I, "n n_segments n_posts max_bounces n_capsules iterations"),
        (_D, "dt robot_radius ball_radius rolling_decel soft_restitution"),
        (_D, "kick_reach kick_speed kick_cone bumper_range"),
        (_P, "limits segments normals restitution posts boxes"),
        (_P, "a e radius inv_length2 fallback ball_lo_hi robot_lo_hi"),
        (_P, "pose speed active bumper touched kick_held ball"),
    )


class TeamMember(ctypes.Structure):
    """Mirror of `TeamMember` in board.cpp: one robot as `dds_team_cycle` drives it."""

    _fields_ = _fields(
        (_P, "handle cycle inputs trace names mates counts actuators public_values"),
        (_I, "n_public team_size u w kick unused"),
    )


@cache
def library() -> ctypes.CDLL:
    """The loaded kernel with the argument types of its functions set."""
    lib = ctypes.CDLL(str(build()))
    lib.dds_read.argtypes = [ctypes.POINTER(SensorConfig), _P, _P, _P, _P]
    lib.dds_read.restype = None
    lib.dds_separate.argtypes = [_P, _P, _I, _D, _D, _I, _P, _P, _P, _P, _P, _I, _P, _P]
    lib.dds_separate.restype = ctypes.c_int
    lib.dds_drive.argtypes = [_P, _P, _P, _P, _I, _P, _D]
    lib.dds_drive.restype = None
    lib.dds_rolls_freely.argtypes = [_P, _D, _P, _I, _P, _P, _I, _D]
    lib.dds_rolls_freely.restype = ctypes.c_int
    lib.dds_move_ball.argtypes = [ctypes.POINTER(WorldConfig), _P, _P, _P, _P, _P]
    lib.dds_move_ball.restype = None
    lib.dds_step.argtypes = [ctypes.POINTER(WorldConfig), _P]
    lib.dds_step.restype = None
    for name, args, result in (
        ("dds_board_new", [_I, _I, _D, _I], _P),
        ("dds_board_free", [_P], None),
        ("dds_board_names", [_P, _I], None),
        ("dds_board_publish", [_P, _I, _I, _P, _P, _I], None),
        ("dds_board_undrawn", [_P], ctypes.c_long),
        ("dds_board_deliver", [_P, _I, _P], None),
        ("dds_board_mates", [_P, _I, _I, _P, _I, _I, _P, _P], None),
        ("dds_board_heard", [_P, _I, _I, _P, _P], _I),
        ("dds_board_message", [_P, _I, _I, _P, _P, _I], _I),
        ("dds_board_leave", [_P, _I], None),
        ("dds_board_join", [_P, _I], None),
        ("dds_team_cycle", [_P, _I, _P, _I, _P, ctypes.c_int64, _P], _I),
    ):
        f = getattr(lib, name)
        f.argtypes, f.restype = args, result
    return lib
