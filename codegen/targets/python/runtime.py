"""The arithmetic every generated Python controller carries: copied into it below its imports.

A module of its own so that ruff and mypy check it as they check any code here; the controller
template imports what it needs (the generated golden files are type-checked too). Its code, from
the first section comment on, is copied: only imports go above that line.
"""

import ctypes as _ctypes
import ctypes.util as _ctypes_util
import math as _math
from collections.abc import Callable, Sequence
from typing import Any

# --- the arithmetic of docs/arithmetic.md where Python differs from C ----------------------------
# Python's math functions call the C library but raise where C returns inf or NaN, and Python's
# float division raises on a zero divisor: these helpers give the C result instead (the rare
# cases call libm itself through ctypes, so they are the very function the C++ program calls).

_INF = _math.inf
_NAN = _math.nan
_LIBM: dict[str, Any] = {}


def _libm(name: str) -> Any:
    f = _LIBM.get(name)
    if f is None:
        try:
            lib = _ctypes.CDLL("libm.so.6")
        except OSError:
            lib = _ctypes.CDLL(_ctypes_util.find_library("m"))
        f = getattr(lib, name)
        arity = 2 if name in ("atan2", "pow", "fmod") else 1
        f.restype = _ctypes.c_double
        f.argtypes = [_ctypes.c_double] * arity
        _LIBM[name] = f
    return f


def _wrap1(name: str) -> Callable[[float], float]:
    fast: Callable[[float], float] = getattr(_math, name)

    def call(x: float) -> float:
        try:
            return fast(x)
        except (ValueError, OverflowError):
            return float(_libm(name)(x))

    call.__name__ = "_" + name
    return call


def _wrap2(name: str) -> Callable[[float, float], float]:
    fast: Callable[[float, float], float] = getattr(_math, name)

    def call(x: float, y: float) -> float:
        try:
            return fast(x, y)
        except (ValueError, OverflowError):
            return float(_libm(name)(x, y))

    call.__name__ = "_" + name
    return call


_sin, _cos, _tan = _wrap1("sin"), _wrap1("cos"), _wrap1("tan")
_asin, _acos, _atan = _wrap1("asin"), _wrap1("acos"), _wrap1("atan")
_sinh, _cosh, _tanh = _wrap1("sinh"), _wrap1("cosh"), _wrap1("tanh")
_exp, _log, _log10, _sqrt = _wrap1("exp"), _wrap1("log"), _wrap1("log10"), _wrap1("sqrt")
_atan2, _pow, _fmod = _wrap2("atan2"), _wrap2("pow"), _wrap2("fmod")


def _floor(x: float) -> float:
    # math.floor returns an int: keep the sign of zero (floor(-0.0) is -0.0) and inf/NaN as C does.
    return _math.copysign(float(_math.floor(x)), x) if x - x == 0.0 else x


def _ceil(x: float) -> float:
    return _math.copysign(float(_math.ceil(x)), x) if x - x == 0.0 else x


def _trunc(x: float) -> float:
    return _math.copysign(float(_math.trunc(x)), x) if x - x == 0.0 else x


def _sinc(x: float) -> float:
    return 1.0 if x == 0.0 else _sin(x) / x


def _sign(x: float) -> float:
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


def _fdiv0(a: float, b: float) -> float:
    # IEEE division by a zero: NaN for 0/0 and NaN/0, else an infinity with the sign of a*b.
    if a != a or a == 0.0:
        return _NAN
    return _INF if _math.copysign(1.0, a) == _math.copysign(1.0, b) else -_INF


def _fdiv(a: float, b: float) -> float:
    return a / b if b else _fdiv0(a, b)


def _toint(x: float) -> int:
    # float -> int: toward zero, NaN -> 0, saturating at the 32-bit range.
    if x != x:
        return 0
    if x >= 2147483647.0:
        return 2147483647
    if x <= -2147483648.0:
        return -2147483648
    return int(x)


def _idiv(a: int, b: int) -> int:
    # C division: truncates toward zero; x / 0 == 0; INT_MIN / -1 wraps to INT_MIN.
    if b == 0:
        return 0
    q = abs(a) // abs(b)
    if (a < 0) != (b < 0):
        q = -q
    return ((q + 0x80000000) & 0xFFFFFFFF) - 0x80000000


def _imod(a: int, b: int) -> int:
    # C remainder: the sign of the dividend; x % 0 == 0.
    if b == 0:
        return 0
    r = abs(a) % abs(b)
    return -r if a < 0 else r


def _iabs(a: int) -> int:
    return (((-a) + 0x80000000) & 0xFFFFFFFF) - 0x80000000 if a < 0 else a


def _min(a: float, b: float) -> float:
    return b if b < a else a


def _max(a: float, b: float) -> float:
    return b if a < b else a


def _clamp(x: float, lo: float, hi: float) -> float:
    m = lo if x < lo else x
    return hi if hi < m else m


def _mates_min(v: list[float]) -> float:
    r = _INF
    for x in v:
        r = x if x < r else r
    return r


def _mates_max(v: list[float]) -> float:
    r = -_INF
    for x in v:
        r = x if r < x else r
    return r


def _mates_sum(v: list[float]) -> float:
    # Left to right from 0.0 (not the builtin sum, which compensates rounding since Python 3.12).
    r = 0.0
    for x in v:
        r = r + x
    return r


def _mates_imin(v: list[int]) -> int:
    r = 2147483647
    for x in v:
        r = x if x < r else r
    return r


def _mates_imax(v: list[int]) -> int:
    r = -2147483648
    for x in v:
        r = x if r < x else r
    return r


def _mates_isum(v: list[int]) -> int:
    r = 0
    for x in v:
        r = ((r + x + 0x80000000) & 0xFFFFFFFF) - 0x80000000
    return r


_mates_any = any
_mates_all = all


def _euler(x: list[Any], d: list[Any], c: float) -> list[Any]:
    return [_euler(a, b, c) if type(a) is list else a + c * b for a, b in zip(x, d, strict=True)]


def _deepcopy(x: list[Any]) -> list[Any]:
    return [_deepcopy(r) if type(r) is list else r for r in x]


# --- conversion of values from outside (sensors, mates, set) -------------------------------------


def _as_float(v: Any) -> float:
    return float(v)


def _as_int(v: Any) -> int:
    # As the C ABI does, which carries every value as a double.
    return _toint(float(v))


def _as_bool(v: Any) -> bool:
    return bool(v)


def _array(v: Any, dims: Sequence[int], conv: Callable[[Any], Any]) -> list[Any]:
    """A (nested) list of exactly dims, from any sequence; missing elements are zero."""
    n = dims[0]
    if len(dims) == 1:
        out = list(map(conv, v))
    else:
        out = [_array(row, dims[1:], conv) for row in v]
    if len(out) != n:
        pad = conv(0) if len(dims) == 1 else None
        out = out[:n] + [pad if pad is not None else _array([], dims[1:], conv) for _ in range(n - len(out))]
    return out


def _flat(v: list[Any]) -> list[float]:
    return [float(x) for row in v for x in (_flat(row) if type(row) is list else (row,))]
