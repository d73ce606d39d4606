"""The compiled C++ model behind the Python controller API, through its C ABI and ctypes.

`load_cpp_controller(program)` compiles the model once (cached) and returns a class with the same
interface as the generated Python `Controller`: `(params)`, `reset()`, `step(sensors, mates)`,
`get`/`set`, `set_param`/`params`, `public()`, `trace()`, `MONITOR`, `cycle_count`.

For the simulator it also offers what the engine's native team stage needs (docs/simulator.md,
Controllers): `INPUT_LAYOUT` (the sensors as one flat float64 row) and `native_member()` (the
handle, the address of `ddc_cycle_out` and the buffers), so that the simulator's kernel runs the
cycles itself: no Python work per robot and cycle.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, SupportsFloat

from codegen import ir
from codegen.model.document import StateClass
from codegen.targets.cpp.build import build_library
from codegen.targets.printer import parameter_value
from codegen.targets.python import MonitorEntry, monitor_table

if TYPE_CHECKING:
    from typing_extensions import TypeIs

# What `set` takes for a slot: a number, or nested sequences of numbers (lists, tuples, numpy arrays).
Reading = SupportsFloat | Iterable["Reading"]
# What `get` gives back: a number (float, int or bool by the slot's type), or nested lists of them.
Value = float | list["Value"]
Scalar = float | int | bool
# A base type's Python conversion: what a double of the C++ model becomes when read back.
_CONVERSIONS: dict[str, Callable[[float], Scalar]] = {"float": float, "int": int, "bool": bool}

_D = ctypes.c_double
_PD = ctypes.POINTER(ctypes.c_double)
_SIGNATURES = {
    "ddc_create": ([], ctypes.c_void_p),
    "ddc_destroy": ([ctypes.c_void_p], None),
    "ddc_reset": ([ctypes.c_void_p], None),
    "ddc_step": ([ctypes.c_void_p], None),
    "ddc_step_n": ([ctypes.c_void_p, ctypes.c_long], None),
    "ddc_cycle_count": ([ctypes.c_void_p], ctypes.c_ulonglong),
    "ddc_slot": ([ctypes.c_char_p], ctypes.c_int),
    "ddc_slot_count": ([], ctypes.c_int),
    "ddc_slot_name": ([ctypes.c_int], ctypes.c_char_p),
    "ddc_slot_size": ([ctypes.c_int], ctypes.c_int),
    "ddc_slot_offset": ([ctypes.c_int], ctypes.c_int),
    "ddc_get": ([ctypes.c_void_p, ctypes.c_int, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_set": ([ctypes.c_void_p, ctypes.c_int, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_trace": ([ctypes.c_void_p, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_trace_size": ([], ctypes.c_int),
    "ddc_param": ([ctypes.c_char_p], ctypes.c_int),
    "ddc_get_param": ([ctypes.c_void_p, ctypes.c_int], _D),
    "ddc_set_param": ([ctypes.c_void_p, ctypes.c_int, _D], ctypes.c_int),
    "ddc_set_mates": ([ctypes.c_void_p, ctypes.c_int, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_public_values": ([ctypes.c_void_p, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_get_actuators": ([ctypes.c_void_p, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_sensor_values": ([], ctypes.c_int),
    "ddc_get_state": ([ctypes.c_void_p, ctypes.c_char_p, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_set_state": ([ctypes.c_void_p, ctypes.c_char_p, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_set_sensor": ([ctypes.c_void_p, ctypes.c_int, _PD, ctypes.c_int], ctypes.c_int),
    "ddc_time_steps": ([ctypes.c_void_p, ctypes.c_long, _PD], None),
    "ddc_cycle": ([ctypes.c_void_p, _PD, _PD, ctypes.POINTER(ctypes.c_int), _PD], ctypes.c_int),
}


def open_library(path: Path) -> ctypes.CDLL:
    """The shared library with the argument and result types of every `ddc_` function set."""
    lib = ctypes.CDLL(str(path))
    for name, (args, result) in _SIGNATURES.items():
        f = getattr(lib, name)
        f.argtypes = args
        f.restype = result
    return lib


def _is_array(value: Reading) -> TypeIs[Iterable[Reading]]:
    """Whether `value` is an array's value: a sequence, or anything with a length that is not text."""
    return isinstance(value, Sequence) or (hasattr(value, "__len__") and not isinstance(value, str | bytes))


def _flat(value: Reading) -> list[float]:
    """The doubles of a value in row-major order: `[[1, 2], [3, 4]]` -> `[1.0, 2.0, 3.0, 4.0]`."""
    if _is_array(value):
        out: list[float] = []
        for v in value:
            out += _flat(v)
        return out
    return [float(value)]


def _unflat(values: list[float], dims: tuple[int, ...], base: str) -> Value:
    """The value of a slot of type `base` with `dims` from its doubles (the inverse of `_flat`)."""
    conv = _CONVERSIONS[base]
    if not dims:
        return conv(values[0])
    step = len(values) // dims[0]
    if len(dims) == 1:
        return [conv(v) for v in values]
    return [_unflat(values[i * step : (i + 1) * step], dims[1:], base) for i in range(dims[0])]


class CppController:
    """Base class; `load_cpp_controller` makes a subclass bound to one compiled model."""

    # Set by controller_class for one compiled model.
    _lib: ctypes.CDLL
    _program: ir.Program
    MODEL: str
    REVISION: str
    CYCLE: float
    TEAM_SIZE: int
    SENSORS: tuple[str, ...]
    ACTUATORS: tuple[str, ...]
    PUBLIC: tuple[str, ...]
    PARAMETERS: dict[str, Scalar]
    TRACE_SIZE: int
    MONITOR: list[MonitorEntry]
    INPUT_LAYOUT: tuple[tuple[str, int, int], ...]
    FAST: bool
    _SLOTS: dict[str, int]
    _SENSOR_SLOTS: dict[str, int]
    _SENSOR_SPANS: dict[str, tuple[int, int]]
    _NESTED: dict[str, bool]
    _N_SENSOR_VALUES: int
    _SIZES: list[int]
    _TYPES: list[tuple[str, tuple[int, ...]]]
    _PARAMS: dict[str, tuple[int, str]]
    _PUBLIC_TYPES: list[str]
    _PUBLIC_CONV: tuple[Callable[[float], Scalar], ...]
    _PUBLIC_FLOAT: bool
    _CYCLE_OUT: int  # the address of a symbol of the library: never null
    _UWK: tuple[int, int, int]
    # ddc_public_values with plain addresses: (handle, values buffer, count) -> count.
    _fast_public: Callable[[int, int, int], int]

    def __init__(self, params: Mapping[str, Scalar] | None = None):
        handle = self._lib.ddc_create()
        if not handle:
            raise MemoryError("ddc_create failed")
        self._h: int = handle
        self._trace = (_D * self.TRACE_SIZE)()
        self._act = (_D * max(1, len(self.ACTUATORS)))()
        self._sensors = (_D * max(1, self._N_SENSOR_VALUES))()
        self._mates = (_D * max(1, len(self.PUBLIC) * self.TEAM_SIZE))()
        self._counts = (ctypes.c_int * max(1, len(self.PUBLIC)))()
        self._public = (_D * max(1, len(self.PUBLIC)))()
        self._mirrored = 0  # the cycle count at which _sensors mirrored the model's sensors
        self._get_sensors()
        for name, value in (params or {}).items():
            self.set_param(name, value)

    def __del__(self) -> None:
        h = getattr(self, "_h", None)
        if h:
            self._lib.ddc_destroy(h)
            self._h = 0  # null: destroyed

    def reset(self) -> None:
        self._lib.ddc_reset(self._h)
        self._get_sensors()

    def _get_sensors(self) -> None:
        # The sensor buffer mirrors the model's sensors, so that a missing sensor keeps its value.
        base = ctypes.addressof(self._sensors)
        for name, (offset, size) in self._SENSOR_SPANS.items():
            at = ctypes.cast(base + 8 * offset, _PD)
            self._lib.ddc_get(self._h, self._SLOTS[name], at, size)
        self._mirrored = self.cycle_count

    @property
    def cycle_count(self) -> int:
        count: int = self._lib.ddc_cycle_count(self._h)
        return count

    def _put(self, slot: int, value: Reading) -> None:
        flat = _flat(value)
        n = self._SIZES[slot]
        flat = (flat + [0.0] * n)[:n]
        if self._lib.ddc_set(self._h, slot, (_D * n)(*flat), n) != 0:
            raise ValueError(f"cannot set slot {slot}")

    # Any: a reading is a number or (for an array sensor) a sequence by its sensor's type, which the
    # loop below takes on trust rather than test each cycle; the generated Python Controller too.
    def step(
        self, sensors: Mapping[str, Any], mates: Mapping[str, Sequence[float]] | None = None
    ) -> dict[str, float]:
        if self.cycle_count != self._mirrored:  # cycles ran without step (native_member)
            self._get_sensors()
        buf, spans = self._sensors, self._SENSOR_SPANS
        for name, value in sensors.items():
            span = spans.get(name)
            if span is None:
                continue
            offset, size = span
            if size == 1:
                buf[offset] = value
            else:
                flat = _flat(value) if self._NESTED[name] else list(value)
                if len(flat) != size:
                    flat = (flat + [0.0] * size)[:size]
                # mypy's ctypes plugin wants exactly a list[c_double | float] here (lists are
                # invariant); ctypes itself takes any sequence of numbers.
                buf[offset : offset + size] = flat  # type: ignore[assignment]
        self._put_mates(mates)
        self._lib.ddc_cycle(self._h, buf, self._mates, self._counts, self._act)
        self._mirrored += 1
        act = self._act
        return {name: act[i] for i, name in enumerate(self.ACTUATORS)}

    def _put_mates(self, mates: Mapping[str, Sequence[float]] | None) -> None:
        counts = self._counts
        if mates is None:
            for i in range(len(self.PUBLIC)):
                counts[i] = 0
        else:
            team, mbuf = self.TEAM_SIZE, self._mates
            for i, name in enumerate(self.PUBLIC):
                values = mates.get(name)
                if not values:
                    counts[i] = 0
                    continue
                if type(values) is not list or len(values) > team:
                    values = list(values)[:team]
                counts[i] = len(values)
                # (as in step: the plugin wants exactly a list[c_double | float])
                mbuf[i * team : i * team + len(values)] = values  # type: ignore[assignment]

    def native_member(self) -> dict[str, int]:
        """What the simulator's kernel needs to run this controller's cycles itself (`TeamMember` of
        sim/native/board.cpp): the handle, the address of the library's `ddc_cycle_out`, the
        buffers for the mates' values (public state i at i * TEAM_SIZE), their counts, the
        actuators and the public values, and the actuator indices of u, w and kick. Only for
        models with those three actuators (`FAST`); the next `step` sees those cycles."""
        u, w, kick = self._UWK
        return {
            "handle": self._h,
            "cycle": self._CYCLE_OUT,
            "mates": ctypes.addressof(self._mates),
            "counts": ctypes.addressof(self._counts),
            "actuators": ctypes.addressof(self._act),
            "public_values": ctypes.addressof(self._public),
            "n_public": len(self.PUBLIC),
            "team_size": self.TEAM_SIZE,
            "u": u,
            "w": w,
            "kick": kick,
        }

    def get(self, name: str) -> Value:
        slot = self._SLOTS[name]
        n = self._SIZES[slot]
        buf = (_D * n)()
        self._lib.ddc_get(self._h, slot, buf, n)
        base, dims = self._TYPES[slot]
        return _unflat(list(buf), dims, base)

    def set(self, name: str, value: Reading) -> None:
        self._put(self._SLOTS[name], value)
        if name in self._SENSOR_SPANS:
            self._get_sensors()

    @property
    def params(self) -> dict[str, Scalar]:
        out: dict[str, Scalar] = {}
        for name, (i, base) in self._PARAMS.items():
            v = self._lib.ddc_get_param(self._h, i)
            out[name] = _CONVERSIONS[base](v)
        return out

    def set_param(self, name: str, value: Scalar) -> None:
        i, _ = self._PARAMS[name]
        self._lib.ddc_set_param(self._h, i, float(value))

    def public(self) -> dict[str, Scalar]:
        n, buf = len(self.PUBLIC), self._public
        self._fast_public(self._h, ctypes.addressof(buf), n)
        if self._PUBLIC_FLOAT:
            return dict(zip(self.PUBLIC, buf, strict=False))
        # (what _unflat gives for a scalar: float, int or bool of the value)
        return {name: conv(v) for name, conv, v in zip(self.PUBLIC, self._PUBLIC_CONV, buf, strict=False)}

    def trace(self) -> list[float]:
        self._lib.ddc_trace(self._h, self._trace, self.TRACE_SIZE)
        return self._trace[:]

    def step_n(self, n: int) -> None:
        """n cycles inside C++ without new inputs (for timing the step itself)."""
        self._lib.ddc_step_n(self._h, n)

    def time_steps(self, n: int) -> list[float]:
        """n cycles inside C++ with the current inputs, each timed: nanoseconds per cycle."""
        out = (_D * max(1, n))()
        self._lib.ddc_time_steps(self._h, n, out)
        return out[:n]


def controller_class(program: ir.Program, library: Path) -> type[CppController]:
    """A CppController subclass for `program` compiled into `library`."""
    lib = open_library(library)
    # public() takes plain addresses (ints): no ctypes conversions per call.
    fast_public = lib["ddc_public_values"]
    fast_public.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int]
    fast_public.restype = ctypes.c_int
    layout = program.trace_layout()
    slots = {t.name: i for i, t in enumerate(layout)}
    sensors = {s.name for s in program.states_of(StateClass.SENSOR)}
    actuators = tuple(sp.actuator for sp in program.superposition)
    fast = all(a in actuators for a in ("u", "w", "kick"))
    attrs: dict[str, object] = {
        "_lib": lib,
        "_program": program,
        "MODEL": program.name,
        "REVISION": program.revision,
        "CYCLE": program.cycle,
        "TEAM_SIZE": program.team_size,
        "SENSORS": tuple(s.name for s in program.states_of(StateClass.SENSOR)),
        "ACTUATORS": actuators,
        "PUBLIC": tuple(s.name for s in program.public),
        "PARAMETERS": {p.name: parameter_value(p) for p in program.parameters},
        "TRACE_SIZE": sum(t.type.size for t in layout),
        "MONITOR": monitor_table(program),
        "_SLOTS": slots,
        "_SENSOR_SLOTS": {n: i for n, i in slots.items() if n in sensors},
        "_SENSOR_SPANS": {t.name: (t.offset, t.type.size) for t in layout if t.name in sensors},
        "_NESTED": {t.name: len(t.type.dims) > 1 for t in layout if t.name in sensors},
        "_N_SENSOR_VALUES": sum(t.type.size for t in layout if t.name in sensors),
        "_SIZES": [t.type.size for t in layout],
        "_TYPES": [(t.type.base, t.type.dims) for t in layout],
        "_PARAMS": {p.name: (i, p.type.base) for i, p in enumerate(program.parameters)},
        "_PUBLIC_TYPES": [s.type.base for s in program.public],
        "_PUBLIC_CONV": tuple(_CONVERSIONS[s.type.base] for s in program.public),
        "_PUBLIC_FLOAT": all(s.type.base == "float" for s in program.public),
        "_CYCLE_OUT": ctypes.cast(lib["ddc_cycle_out"], ctypes.c_void_p).value,
        "_fast_public": staticmethod(fast_public),
    }
    # Sensors in slot order, (name, offset, size): the flat row ddc_cycle reads.
    attrs["INPUT_LAYOUT"] = tuple(
        (t.name, t.offset, t.type.size) for t in sorted(layout, key=lambda t: t.offset) if t.name in sensors
    )
    attrs["FAST"] = fast
    attrs["_UWK"] = tuple(actuators.index(a) for a in ("u", "w", "kick")) if fast else (0, 0, 0)
    return type(f"{program.name}_cpp", (CppController,), attrs)


def load_cpp_controller(program: ir.Program) -> type[CppController]:
    """Compiles (once, cached) and loads the C++ model; the class has the Python Controller's API."""
    return controller_class(program, build_library(program).path)
