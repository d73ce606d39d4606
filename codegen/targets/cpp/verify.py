"""The back-to-back test: the Python and the C++ target of one model, driven by the same inputs.

Both get the same seeded random sensor stream (values within each sensor's range, occasionally a
special value: 0, -0, the range ends, huge, tiny, inf, -inf, NaN) and random mates vectors; after
every cycle the whole trace vectors are compared. Two doubles are the same when their bits are
equal or both are NaN (NaN payloads are not part of the language, docs/arithmetic.md).
"""

from __future__ import annotations

import math
import random
import struct
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from codegen import ir
from codegen.lang.types import Type
from codegen.model.document import StateClass

if TYPE_CHECKING:
    from codegen.targets.cpp.controller import Scalar, Value

SPECIALS = (0.0, -0.0, 1e300, -1e300, 5e-324, -5e-324, math.inf, -math.inf, math.nan)
SPECIAL_RATE = 0.02


@dataclass
class Mismatch:
    cycle: int
    state: str
    python: float
    cpp: float

    def to_json(self) -> dict[str, int | float | str]:
        return {"cycle": self.cycle, "state": self.state, "python": _num(self.python), "cpp": _num(self.cpp)}


@dataclass
class Report:
    cycles: int
    states: int
    mismatches: int = 0
    first: Mismatch | None = None
    mismatched_states: dict[str, int] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.mismatches == 0

    def to_json(self) -> dict[str, int | dict[str, int | float | str] | None]:
        """The contract of `dd-designer verify --json`."""
        return {
            "cycles": self.cycles,
            "states": self.states,
            "mismatches": self.mismatches,
            "first_mismatch": self.first.to_json() if self.first else None,
        }


def _num(v: float) -> float | str:
    return v if math.isfinite(v) else repr(v)  # JSON has no inf or NaN


def same(a: float, b: float) -> bool:
    return struct.pack("<d", a) == struct.pack("<d", b) or (a != a and b != b)


class Driven(Protocol):
    """What `compare` drives: the step and the trace of the Controller API (Python or C++)."""

    # Any: a sensor's reading is a number or an array by its type, as in the Controller API.
    def step(self, sensors: Mapping[str, Any], mates: Mapping[str, Sequence[float]] | None) -> object: ...

    def trace(self) -> Sequence[float]: ...


class Stimulus:
    """The seeded random inputs of a model: `sensors()` and `mates()` give one cycle's worth."""

    def __init__(self, program: ir.Program, seed: int, special_rate: float = SPECIAL_RATE):
        self.rng = random.Random(seed)
        self.special_rate = special_rate
        self.sensors_of = [(s.name, s.type, s.range) for s in program.states_of(StateClass.SENSOR)]
        self.public = [(s.name, s.type, s.range) for s in program.public]
        self.team_size = program.team_size

    def _scalar(self, base: str, rng_: tuple[float, float] | None) -> float:
        """A random value of type `base` (a bool, an int or a float) within `rng_`."""
        r = self.rng
        if base == "bool":
            return r.random() < 0.5
        lo, hi = rng_ if rng_ is not None else ((-100.0, 100.0) if base == "float" else (-1000, 1000))
        if base == "int":
            if r.random() < self.special_rate:
                return r.choice((0, -1, 1, -(2**31), 2**31 - 1, int(lo), int(hi)))
            return r.randint(math.ceil(lo), math.floor(hi))
        if r.random() < self.special_rate:
            return r.choice((*SPECIALS, lo, hi))
        return r.uniform(lo, hi)

    def _value(self, t: Type, rng_: tuple[float, float] | None) -> Value:
        if not t.dims:
            return self._scalar(t.base, rng_)
        return self._array(t.base, t.dims, rng_)

    def _array(self, base: str, dims: tuple[int, ...], rng_: tuple[float, float] | None) -> list[Value]:
        if len(dims) == 1:
            return [self._scalar(base, rng_) for _ in range(dims[0])]
        return [self._array(base, dims[1:], rng_) for _ in range(dims[0])]

    def sensors(self) -> dict[str, Value]:
        return {name: self._value(t, r) for name, t, r in self.sensors_of}

    def mates(self) -> dict[str, list[float]]:
        out = {}
        for name, t, r in self.public:
            n = self.rng.randint(0, self.team_size)
            out[name] = [self._scalar(t.base, r) for _ in range(n)]
        return out


def slot_names(program: ir.Program) -> list[str]:
    """The name of every entry of the trace vector: `phi`, `ir[3]`, `goalie.mode`, `m[1][2]`."""
    names: list[str] = []
    for slot in program.trace_layout():
        if not slot.type.dims:
            names.append(slot.name)
            continue
        index: list[list[int]] = [[]]
        for d in slot.type.dims:
            index = [[*i, k] for i in index for k in range(d)]
        names += [slot.name + "".join(f"[{k}]" for k in i) for i in index]
    return names


def compare(
    program: ir.Program,
    python_ctl: Driven,
    cpp_ctl: Driven,
    cycles: int,
    seed: int,
    stop_after: int | None = None,
) -> Report:
    """Drives two controllers (any objects with the Controller API) and compares their traces."""
    names = slot_names(program)
    report = Report(cycles=0, states=len(program.trace_layout()))
    stim = Stimulus(program, seed)

    def check(cycle: int) -> None:
        a, b = python_ctl.trace(), cpp_ctl.trace()
        if a == b and struct.pack(f"<{len(a)}d", *a) == struct.pack(f"<{len(b)}d", *b):
            return
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            if not same(x, y):
                report.mismatches += 1
                report.mismatched_states[names[i]] = report.mismatched_states.get(names[i], 0) + 1
                if report.first is None:
                    report.first = Mismatch(cycle, names[i], x, y)

    check(0)
    for cycle in range(1, cycles + 1):
        sensors, mates = stim.sensors(), stim.mates()
        python_ctl.step(sensors, mates)
        cpp_ctl.step(sensors, mates)
        check(cycle)
        report.cycles = cycle
        if stop_after is not None and report.mismatches >= stop_after:
            break
    return report


def verify(
    program: ir.Program, cycles: int = 1000, seed: int = 0, params: Mapping[str, Scalar] | None = None
) -> Report:
    """Generates, compiles and loads both targets of `program` and compares them for `cycles`."""
    from codegen.targets.cpp.controller import load_cpp_controller
    from codegen.targets.python import load_controller

    python_ctl = load_controller(program)(params)
    cpp_ctl = load_cpp_controller(program)(params)
    return compare(program, python_ctl, cpp_ctl, cycles, seed)
