"""Typed, target-independent expressions. Every implicit conversion of the source is explicit here.

Expressions have no side effects, so targets may evaluate operands in any order; the
arithmetic of each operator is fixed by its `op` and operand type (see docs/language.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from codegen.lang.types import Type


class RefKind(StrEnum):
    STATE = "state"  # a model state, sensor or actuator (actuators: the previous cycle's value)
    PARAM = "param"
    LOCAL = "local"  # a processor-local variable, fresh each cycle
    STATIC = "static"  # a persistent processor-local variable (finite state machines)
    CONST = "const"  # PI, E, INF, CYCLE, TEAM_SIZE


@dataclass(frozen=True, slots=True)
class Expr:
    type: Type


@dataclass(frozen=True, slots=True)
class Const(Expr):
    value: int | float | bool


@dataclass(frozen=True, slots=True)
class Ref(Expr):
    kind: RefKind
    name: str


@dataclass(frozen=True, slots=True)
class Index(Expr):
    """base[index]; an index outside the array reads as zero (false), never traps."""

    base: Expr
    index: Expr


@dataclass(frozen=True, slots=True)
class Unary(Expr):
    op: str  # "neg", "not"
    operand: Expr


@dataclass(frozen=True, slots=True)
class Binary(Expr):
    """`op` is one of add sub mul div mod lt le gt ge eq ne and or; operands have equal types."""

    op: str
    left: Expr
    right: Expr


@dataclass(frozen=True, slots=True)
class Convert(Expr):
    """int -> float (exact), float -> int (toward zero, NaN -> 0, saturating), bool -> int/float."""

    operand: Expr


@dataclass(frozen=True, slots=True)
class Call(Expr):
    """A built-in (`extension` False, see builtins.py) or a platform extension function."""

    func: str
    args: tuple[Expr, ...]
    extension: bool = False


@dataclass(frozen=True, slots=True)
class Select(Expr):
    cond: Expr
    then: Expr
    otherwise: Expr


@dataclass(frozen=True, slots=True)
class MatesCount(Expr):
    state: str


@dataclass(frozen=True, slots=True)
class MatesReduce(Expr):
    """min, max, sum, any or all over the mates' values; empty: +inf, -inf, 0, false, true."""

    op: str
    state: str


@dataclass(frozen=True, slots=True)
class MatesIndex(Expr):
    """mates.NAME[i]; i outside 0 .. count-1 reads as zero (false)."""

    state: str
    index: Expr
