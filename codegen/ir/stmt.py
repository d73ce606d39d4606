"""Target-independent statements of a processor body. Each keeps the source line it came from."""

from __future__ import annotations

from dataclasses import dataclass

from codegen.ir.expr import Expr, RefKind
from codegen.lang.types import Type


@dataclass(frozen=True, slots=True)
class Stmt:
    line: int


@dataclass(frozen=True, slots=True)
class Target:
    """Where an assignment stores: a state, local or static, or (`derivative`) the derivative slot of
    an integrated state or static, which the Euler step adds to it after all processors ran."""

    kind: RefKind  # STATE, LOCAL or STATIC: the variable itself, or the one the derivative integrates
    name: str
    indices: tuple[Expr, ...]
    type: Type  # of the stored element
    derivative: bool = False


@dataclass(frozen=True, slots=True)
class Assign(Stmt):
    """target = value. Stores through an index outside the array are ignored."""

    target: Target
    value: Expr


@dataclass(frozen=True, slots=True)
class Local(Stmt):
    """A local variable, zero (false) unless `init` is given, fresh every cycle."""

    name: str
    type: Type
    init: Expr | None


@dataclass(frozen=True, slots=True)
class If(Stmt):
    cond: Expr
    then: tuple[Stmt, ...]
    otherwise: tuple[Stmt, ...]


@dataclass(frozen=True, slots=True)
class For(Stmt):
    """for (var = start; var <cmp> stop; var += step): bounds known at compile time, `trips` iterations."""

    var: str
    start: int
    stop: int
    step: int
    inclusive: bool
    trips: int
    body: tuple[Stmt, ...]


@dataclass(frozen=True, slots=True)
class While(Stmt):
    """Runs the body while cond holds, at most `bound` times (then the loop ends, as if cond were false)."""

    cond: Expr
    bound: int
    body: tuple[Stmt, ...]


@dataclass(frozen=True, slots=True)
class Break(Stmt):
    pass


@dataclass(frozen=True, slots=True)
class Continue(Stmt):
    pass
