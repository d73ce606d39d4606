"""The value types of the equation language: float (double), int (32-bit), bool, and static arrays.

A type is written `float`, `int`, `bool`, `float[8]` or `float[3][3]`; arrays have fixed sizes,
there is no dynamic allocation (paper 3.3: static arrays prepare a migration to FPGAs).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

BASES = ("float", "int", "bool")
MAX_ARRAY_ELEMENTS = 65536

_TYPE = re.compile(r"^\s*(float|int|bool)\s*((?:\[\s*\d+\s*\]\s*)*)$")
_DIM = re.compile(r"\[\s*(\d+)\s*\]")


@dataclass(frozen=True, slots=True, eq=False)
class Type:
    base: str
    dims: tuple[int, ...] = ()

    def __eq__(self, other: object) -> bool:
        # The checker compares types in every expression it types; most are the shared
        # instances of `canonical`, so identity answers first.
        if self is other:
            return True
        if not isinstance(other, Type):
            return NotImplemented
        return self.base == other.base and self.dims == other.dims

    def __hash__(self) -> int:
        return hash((self.base, self.dims))

    @property
    def is_array(self) -> bool:
        return bool(self.dims)

    @property
    def is_numeric(self) -> bool:
        return not self.dims and self.base in ("float", "int")

    @property
    def element(self) -> Type:
        """The type one index away: float[3][4] -> float[4]."""
        return canonical(self.base, self.dims[1:])

    @property
    def size(self) -> int:
        """Number of scalar slots, e.g. 12 for float[3][4]."""
        n = 1
        for d in self.dims:
            n *= d
        return n

    def __str__(self) -> str:
        return self.base + "".join(f"[{d}]" for d in self.dims)


@lru_cache(maxsize=4096)
def canonical(base: str, dims: tuple[int, ...]) -> Type:
    """The shared instance of a type: equal types built through here are one object."""
    return Type(base, dims)


FLOAT = canonical("float", ())
INT = canonical("int", ())
BOOL = canonical("bool", ())


@lru_cache(maxsize=4096)
def parse_type(text: str) -> Type:
    """`"float[3][3]"` -> Type("float", (3, 3)); raises ValueError naming what is wrong."""
    m = _TYPE.match(text) if isinstance(text, str) else None
    if not m:
        raise ValueError(f"expected a type such as float, int, bool, float[8] or float[3][3], got {text!r}")
    dims = tuple(int(d) for d in _DIM.findall(m.group(2)))
    t = canonical(m.group(1), dims)
    if any(d == 0 for d in dims):
        raise ValueError(f"array dimensions must be at least 1 in {text!r}")
    if t.size > MAX_ARRAY_ELEMENTS:
        raise ValueError(f"array {text!r} has {t.size} elements; the limit is {MAX_ARRAY_ELEMENTS}")
    return t
