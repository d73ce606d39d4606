"""The symbol table of a model: every state with its class and type, and what code can name.

Sensors and actuators come from the platform, sensor variables, activations and targets from
the document. The table is what a processor body is elaborated against (`Environment`) and its
key, which changes exactly when a body could type-check differently.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

from codegen import ir
from codegen.diagnostics import Diagnostic, Location, error
from codegen.lang.elaborate import Environment
from codegen.lang.types import BOOL, FLOAT, INT, Type, canonical, parse_type
from codegen.model.document import ModelDocument, StateClass, StateDecl, Value
from codegen.model.platform import Platform


@dataclass(frozen=True)
class Symbols:
    platform: Platform
    states: dict[str, tuple[StateClass, Type]]
    public: frozenset[str]
    env: Environment
    env_key: str  # changes when a processor body could elaborate differently
    diagnostics: tuple[Diagnostic, ...]


def build_symbols(doc: ModelDocument, platform: Platform) -> Symbols:
    problems: list[Diagnostic] = []
    states: dict[str, tuple[StateClass, Type]] = {}
    taken: dict[str, str] = {}
    for sensor in platform.sensors:
        states[sensor.name] = (StateClass.SENSOR, sensor.value_type)
        taken[sensor.name] = "a sensor"
    for a in platform.actuators:
        states[a.name] = (StateClass.ACTUATOR, a.value_type)
        taken[a.name] = "an actuator"
        if a.value_type != FLOAT:
            problems.append(
                error("E025", f"actuator {a.name!r} must be a float (a sum of targets)", state=a.name)
            )
    for name, value in doc.parameters.items():
        if name in taken:
            problems.append(error("E011", f"parameter {name!r} has the name of {taken[name]}"))
        taken[name] = "a parameter"
        if isinstance(value, int) and not isinstance(value, bool) and not -(2**31) <= value < 2**31:
            problems.append(
                error(
                    "E027",
                    f"parameter {name!r} = {value} does not fit a 32-bit int; write {value}.0 for a float",
                )
            )
    actuators = {a.name for a in platform.actuators}
    for s in doc.states:
        if s.name in taken:
            if taken[s.name] == "a state":
                problems.append(error("E010", f"state {s.name!r} is declared twice", state=s.name))
            else:
                problems.append(
                    error("E011", f"state {s.name!r} has the name of {taken[s.name]}", state=s.name)
                )
            continue
        taken[s.name] = "a state"
        t = s.value_type
        states[s.name] = (s.state_class, t)
        problems += _state_problems(s, t, actuators)
    for f in platform.functions:
        if any(parse_type(t).is_array for t in (*f.params, f.returns)):
            problems.append(error("E026", f"extension function {f.name!r} takes and returns scalars only"))

    public = frozenset(s.name for s in doc.states if s.public)
    params = {n: value_type(v) for n, v in doc.parameters.items()}
    functions = {
        f.name: (tuple(parse_type(t) for t in f.params), parse_type(f.returns)) for f in platform.functions
    }
    env = Environment(states, params, functions, public, doc.team_size)
    key = repr(
        (
            sorted((n, str(c), str(t)) for n, (c, t) in states.items()),
            sorted((n, str(t)) for n, t in params.items()),
            sorted((n, str(v)) for n, v in functions.items()),
            sorted(public),
            doc.team_size,
        )
    )
    return Symbols(platform, states, public, env, hashlib.sha1(key.encode()).hexdigest(), tuple(problems))


def _state_problems(s: StateDecl, t: Type, actuators: set[str]) -> list[Diagnostic]:
    problems = []
    where: Location = {"state": s.name}
    if s.state_class in (StateClass.ACTIVATION, StateClass.TARGET) and t != FLOAT:
        problems.append(error("E022", f"{s.class_} {s.name!r} must be a float, not {t}", **where))
    if s.state_class is StateClass.TARGET:
        if s.actuator is None:
            problems.append(
                error("E020", f"target {s.name!r} names no actuator: add `actuator: NAME`", **where)
            )
        elif s.actuator not in actuators:
            known = ", ".join(sorted(actuators)) or "none"
            problems.append(
                error(
                    "E021",
                    f"target {s.name!r} names actuator {s.actuator!r}, the platform has {known}",
                    **where,
                )
            )
    if s.public and t.is_array:
        problems.append(error("E023", f"public state {s.name!r} must be a scalar, not {t}", **where))
    if s.init is not None and (why := init_problem(s.init, t)):
        problems.append(error("E024", f"state {s.name!r}: {why}", **where))
    return problems


def value_type(v: bool | int | float) -> Type:
    """The type of a parameter, from its YAML value."""
    if isinstance(v, bool):
        return BOOL
    return INT if isinstance(v, int) else FLOAT


def init_problem(init: Value, t: Type) -> str | None:
    """Why `init` cannot start a state of type `t`: one value of its base type, or a flat list."""

    def scalar_ok(v: object) -> bool:
        if t.base == "bool":
            return isinstance(v, bool)
        if t.base == "int":
            return isinstance(v, int) and not isinstance(v, bool) and -(2**31) <= v < 2**31
        return isinstance(v, int | float) and not isinstance(v, bool)

    if isinstance(init, list):
        if not t.is_array:
            return f"the initial value of a {t} is a single value, not a list"
        if len(init) != t.size or not all(scalar_ok(v) for v in init):
            return f"the initial value of a {t} is one {t.base} or a flat list of {t.size} of them"
        return None
    return None if scalar_ok(init) else f"the initial value must be a {t.base}, got {init!r}"


def init_const(init: Value | None, t: Type) -> ir.Const | tuple[ir.Const, ...] | None:
    """The IR constant(s) of a checked initial value; arrays get one per element."""
    if init is None:
        return None
    base = canonical(t.base, ())

    def c(v: bool | int | float) -> ir.Const:
        return ir.Const(base, float(v) if t.base == "float" else v)

    if isinstance(init, list):
        return tuple(c(v) for v in init)
    return tuple(c(init) for _ in range(t.size)) if t.is_array else c(init)
