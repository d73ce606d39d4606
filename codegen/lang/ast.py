"""The syntax tree of processor bodies. Every node keeps the line and column it starts at."""

from __future__ import annotations

from dataclasses import dataclass, field

MAX_DEPTH = 150  # nesting of expressions and statements; later passes recurse over the tree


@dataclass(slots=True)
class Node:
    line: int = field(kw_only=True)
    column: int = field(kw_only=True)
    # Nesting depth of the subtree, set by the parser: later passes recurse, so it is bounded.
    depth: int = field(default=1, kw_only=True, compare=False, repr=False)


# Expressions


@dataclass(slots=True)
class Number(Node):
    value: int | float
    text: str


@dataclass(slots=True)
class Bool(Node):
    value: bool


@dataclass(slots=True)
class Name(Node):
    id: str


@dataclass(slots=True)
class Mates(Node):
    """`mates.NAME`: the team mates' values of a public state, a dynamic vector."""

    id: str


@dataclass(slots=True)
class Index(Node):
    base: Node
    index: Node


@dataclass(slots=True)
class Call(Node):
    func: str
    args: list[Node]


@dataclass(slots=True)
class Unary(Node):
    op: str
    operand: Node


@dataclass(slots=True)
class Binary(Node):
    op: str
    left: Node
    right: Node


@dataclass(slots=True)
class Conditional(Node):
    cond: Node
    then: Node
    otherwise: Node


# Statements


@dataclass(slots=True)
class LValue(Node):
    name: str
    indices: list[Node]


@dataclass(slots=True)
class Decl(Node):
    static: bool
    base: str
    dims: tuple[int, ...]
    name: str
    init: Node | None


@dataclass(slots=True)
class Assign(Node):
    target: LValue
    op: str  # "=", "+=", ...
    value: Node


@dataclass(slots=True)
class Derivative(Node):
    """`x' = expr;`: a differential equation, integrated by the model's cycle."""

    target: LValue
    value: Node


@dataclass(slots=True)
class If(Node):
    cond: Node
    then: Node
    otherwise: Node | None


@dataclass(slots=True)
class For(Node):
    declares: bool
    var: str
    start: Node
    cond: Node
    step_var: str
    step_op: str  # "++", "--", "+=", "-="
    step: Node | None
    body: Node


@dataclass(slots=True)
class While(Node):
    cond: Node
    bound: Node | None
    body: Node


@dataclass(slots=True)
class Break(Node):
    pass


@dataclass(slots=True)
class Continue(Node):
    pass


@dataclass(slots=True)
class Block(Node):
    body: list[Node]


@dataclass(slots=True)
class Program(Node):
    body: list[Node]
