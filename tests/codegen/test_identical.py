"""Identical behavior: the Python and the C++ target compute the same states, bit for bit, every cycle.

The examples run 10,000 cycles of seeded random sensor values (with special values: inf, NaN,
-0, huge, tiny); hypothesis generates small random models with arrays, loops, ifs, derivatives,
finite state machines, int arithmetic and mates reductions, and each runs back to back too.
"""

from __future__ import annotations

import ctypes
import math
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from codegen.check import check_document
from codegen.targets.cpp.build import CompileError, build_library
from codegen.targets.cpp.controller import load_cpp_controller
from codegen.targets.cpp.verify import compare, same, verify
from codegen.targets.python import load_controller
from tests.codegen.models import example_program
from tests.codegen.random_models import models

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = ["goalkeeper", "field_player"]


def describe(report) -> str:
    f = report.first
    return f"first mismatch at cycle {f.cycle}, state {f.state}: python {f.python!r}, cpp {f.cpp!r}"


@pytest.mark.slow
@pytest.mark.parametrize("name", EXAMPLES)
def test_examples_identical_for_10000_cycles(name):
    if not (REPO / "examples" / f"{name}.yaml").exists():
        pytest.skip(f"examples/{name}.yaml is not there yet")
    program = example_program(name)
    report = verify(program, cycles=10_000, seed=20260)
    assert report.cycles == 10_000
    assert report.ok, describe(report)


def test_a_different_program_is_caught():
    """The comparison can fail: the goalkeeper with another gain differs from the original."""
    program = example_program("goalkeeper")
    python = load_controller(program)()
    cpp = load_cpp_controller(program)({"H": 2.0000000000000004})  # one ulp away
    report = compare(program, python, cpp, cycles=200, seed=3)
    assert not report.ok
    assert report.first is not None and report.first.cycle >= 1
    assert report.to_json()["first_mismatch"]["state"] in report.mismatched_states


def test_same_compares_bits_and_nan():
    assert same(0.0, 0.0) and same(math.nan, -math.nan) and same(math.inf, math.inf)
    assert not same(0.0, -0.0)
    assert not same(1.0, math.nextafter(1.0, 2.0))


_LIBM = ctypes.CDLL("libm.so.6")
SPECIALS = [0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.5, -2.5, 1e-310, -1e-310, 1e300, -1e300, 710.0, -745.5]
SPECIALS += [math.inf, -math.inf, math.nan, math.pi, 1e16 + 0.5, 4503599627370497.0]


def _c(name, *args):
    f = getattr(_LIBM, name)
    f.restype = ctypes.c_double
    f.argtypes = [ctypes.c_double] * len(args)
    return f(*args)


def test_python_helpers_are_the_c_library():
    """The generated module's math helpers give libm's doubles, where Python's math would raise."""
    program = example_program("goalkeeper")
    module = sys.modules[load_controller(program).__module__]
    for name in ["sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "exp", "log"]:
        for x in SPECIALS:
            ours = getattr(module, "_" + name)(x)
            assert same(ours, _c(name, x)), (name, x, ours)
    for name in ["log10", "sqrt", "floor", "ceil", "trunc"]:
        for x in SPECIALS:
            assert same(getattr(module, "_" + name)(x), _c(name, x)), (name, x)
    for name in ["atan2", "pow", "fmod"]:
        for x in SPECIALS:
            for y in SPECIALS:
                assert same(getattr(module, "_" + name)(x, y), _c(name, x, y)), (name, x, y)
    with np.errstate(all="ignore"):
        for x in SPECIALS:
            for y in SPECIALS:
                expected = float(np.float64(x) / np.float64(y))
                assert same(module._fdiv(x, y), expected), ("div", x, y)


def test_int_helpers_follow_c():
    module = sys.modules[load_controller(example_program("goalkeeper")).__module__]
    imin, imax = -(2**31), 2**31 - 1
    cases = [(7, 2, 3, 1), (-7, 2, -3, -1), (7, -2, -3, 1), (-7, -2, 3, -1), (5, 0, 0, 0)]
    cases += [(imin, -1, imin, 0), (imin, 1, imin, 0), (imax, -1, -imax, 0), (0, -3, 0, 0)]
    for a, b, q, r in cases:
        assert module._idiv(a, b) == q and module._imod(a, b) == r, (a, b)
    assert module._toint(math.nan) == 0 and module._toint(1e20) == imax and module._toint(-1e20) == imin
    assert module._toint(-2.9) == -2 and module._toint(2.9) == 2
    assert module._iabs(imin) == imin


@pytest.mark.slow
@settings(
    max_examples=5,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(st.lists(models(), min_size=5, max_size=5))
def test_random_models_identical(docs):
    """25 random models a run, 5 per example so that their C++ compiles run in parallel; new ones
    each run (the same ones where CI is set: tests/conftest.py)."""
    programs = []
    for doc in docs:
        result = check_document(yaml.safe_load(yaml.safe_dump(doc)))  # through the document text
        assert result.ok, [str(d) for d in result.diagnostics if d.severity == "error"]
        programs.append(result.program)
    with ThreadPoolExecutor(max_workers=4) as pool:
        builds = list(pool.map(_try_build, programs))
    for doc, program, error in zip(docs, programs, builds, strict=True):
        code = "\n---\n".join(p["code"] for p in doc["processors"])
        assert error is None, f"{error}\n{code}"
        report = verify(program, cycles=300, seed=11)
        assert report.ok, describe(report) + "\n" + code


def _try_build(program) -> str | None:
    try:
        build_library(program)
    except CompileError as exc:
        return str(exc)
    return None


def test_int_parameter_beyond_32_bits_is_refused_and_saturates_when_set():
    from codegen.targets.cpp.controller import load_cpp_controller
    from tests.codegen.models import base

    doc = base()
    doc["parameters"]["N"] = 10_000_000_000
    assert "E027" in {d.code for d in check_document(doc).diagnostics}
    doc["parameters"]["N"] = 3
    doc["processors"][3]["code"] = "t = s * 1e-12 * float(N) + float(N + 1);"
    result = check_document(doc)
    assert result.ok
    python, cpp = load_controller(result.program)(), load_cpp_controller(result.program)()
    for controller in (python, cpp):
        controller.set_param("N", 10_000_000_000)  # set at run time: saturates as int(x) does
    assert python.params["N"] == cpp.params["N"] == 2**31 - 1
    assert python.step({"ball_dist": 1.0}) == cpp.step({"ball_dist": 1.0})


def test_bool_and_int_mates_reductions_agree():
    from tests.codegen.models import base, processor

    doc = base()
    doc["states"] += [
        {"name": "sb", "class": "sensor_var", "type": "bool", "public": True},
        {"name": "si", "class": "sensor_var", "type": "int", "public": True},
    ]
    filt = processor(doc, "filt")
    filt["reads"] = ["ball_dist", "ball_seen", "robot_id"]
    filt["writes"] = ["s", "sb", "si"]
    filt["code"] = "s = ball_dist; sb = ball_seen; si = robot_id * 100000000;"
    tgt = processor(doc, "tgt")
    tgt["reads"] = ["s", "mates.sb", "mates.si"]
    tgt["code"] = (
        "int k = sum(mates.si) + min(mates.si) / 7 + max(mates.si) % 5 + count(mates.sb);\n"
        "t = (any(mates.sb) ? 1.0 : 0.0) + (all(mates.sb) ? 2.0 : 0.0) + float(k) + float(mates.si[1])"
        " + (mates.sb[2] ? 4.0 : 0.0);"
    )
    result = check_document(doc)
    assert result.ok, [str(d) for d in result.diagnostics]
    report = verify(result.program, cycles=500, seed=8)
    assert report.ok, describe(report)


def test_multidimensional_int_and_bool_arrays_agree():
    """2-D initialised arrays, bool and int arrays, whole-row copies, an integrated 2-D array."""
    from tests.codegen.models import base, processor

    doc = base()
    doc["states"] += [
        {"name": "m", "class": "sensor_var", "type": "float[2][3]", "init": [1, 2, 3, 4, 5, 6]},
        {"name": "bb", "class": "sensor_var", "type": "bool[3]", "init": True},
        {"name": "ii", "class": "sensor_var", "type": "int[2][2]", "init": [1, -2, 3, -2147483648]},
    ]
    filt = processor(doc, "filt")
    filt["reads"] = ["ball_dist", "robot_id"]
    filt["writes"] = ["s", "bb", "ii", "m"]
    filt["code"] = "\n".join(
        [
            "s = ball_dist;",
            "bb[robot_id % 4] = !bb[robot_id % 3];",
            "ii[robot_id % 3][1] = ii[1][1] - 1;",
            "int[2][2] cp = ii;",
            "ii[0] = cp[1];",
            "for (int i = 0; i < 2; i++) { for (int j = 0; j < 3; j++) {",
            "  m[i][j]' = -m[i][j] + s * float(i - j) + float(ii[i][j % 2]);",
            "} }",
            "float[3] row = m[1];",
            "m[0][0]' = row[2];",
            "m[robot_id % 3][robot_id % 4]' = 1.0;",
        ]
    )
    result = check_document(doc)
    assert result.ok, [str(d) for d in result.diagnostics]
    report = verify(result.program, cycles=300, seed=4)
    assert report.ok, describe(report)
    python = load_controller(result.program)()
    python.step({"ball_dist": 1.0, "robot_id": 2})
    assert python.get("ii") == [[3, -(2**31)], [3, -(2**31)]]  # ii[2][1] is outside: ignored; row 1 copied
    assert python.get("bb") == [True, True, False]
