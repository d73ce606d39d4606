"""Built-in functions of the equation language and their typing rules.

Each target implements them with the same libm function (or the same few operations), so that
Python and C++ compute identical doubles; the definitions are in docs/language.md.
"""

from __future__ import annotations

from codegen.lang.types import BOOL, FLOAT, INT, Type

# float -> float, each a C math library function of the same name (sinc and sign are defined in
# the language documentation: sinc(0) = 1, else sin(x)/x; sign gives -1.0, 0.0 or 1.0).
UNARY_FLOAT = frozenset(
    {"sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh"}
    | {"exp", "log", "log10", "sqrt", "floor", "ceil", "trunc", "sinc", "sign"}
)
BINARY_FLOAT = frozenset({"atan2", "pow", "fmod"})
NUMERIC = frozenset({"abs", "min", "max", "clamp"})  # int in, int out; otherwise float
CONVERSIONS = {"int": INT, "float": FLOAT}
MATES_REDUCTIONS = frozenset({"count", "min", "max", "sum", "any", "all"})

ALL = UNARY_FLOAT | BINARY_FLOAT | NUMERIC | set(CONVERSIONS) | MATES_REDUCTIONS

ARITY = {
    **dict.fromkeys(UNARY_FLOAT, 1),
    **dict.fromkeys(BINARY_FLOAT, 2),
    "abs": 1,
    "min": 2,
    "max": 2,
    "clamp": 3,
    "int": 1,
    "float": 1,
}


def numeric_result(types: list[Type]) -> Type:
    """The result type of abs/min/max/clamp: int when every argument is int, else float."""
    return INT if all(t == INT for t in types) else FLOAT


def mates_result(op: str, element: Type) -> Type | str:
    """The type of a reduction over a mates vector of `element`, or why it does not apply."""
    if op == "count":
        return INT
    if op in ("any", "all"):
        return BOOL if element == BOOL else f"{op}() needs a bool vector, mates values are {element}"
    if element == BOOL:
        return f"{op}() needs a numeric vector, mates values are bool"
    return element
