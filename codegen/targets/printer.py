"""What every target's printer shares: the walk over a processor body, loop scoping and names.

A language's printer (python/printer.py, cpp/printer.py) subclasses `Printer` and only says how
each construct is spelled: the `_e_<Expr>` methods, the `spell_*` statement methods and its
literals. The walk here decides the order in which sub-expressions are printed, so fresh
temporaries are numbered the same way whichever language spells them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager

from codegen import ir
from codegen.ir import RefKind
from codegen.lang.types import Type
from codegen.model.names import IDENTIFIER
from codegen.targets.mangle import mangle

# The comparison operators are spelled alike in Python and C++.
COMPARISONS = {"lt": "<", "le": "<=", "gt": ">", "ge": ">=", "eq": "==", "ne": "!="}


def ident(name: str) -> str:
    """A model identifier, checked once more (defence in depth) and mangled."""
    if not IDENTIFIER.match(name) or "__" in name:
        raise ValueError(f"refusing to print {name!r} as an identifier")
    return mangle(name)


def parameter_value(p: ir.Parameter) -> int | float | bool:
    """A parameter's value as both targets hold it: ints beyond 32 bits saturate, as `int(x)` does
    (the checker does not bound int parameters; values set later go through the same rule)."""
    if p.type.base == "int" and not isinstance(p.value, bool):
        return max(-(2**31), min(2**31 - 1, int(p.value)))
    return p.value


def derivative_name(statics: dict[tuple[str, str], str], processor: str, kind: str, name: str) -> str:
    """The local that collects the derivative of an integrated state or static during a cycle."""
    return "_d" + statics[(processor, name)] if kind == RefKind.STATIC else f"_d_{ident(name)}"


class Printer:
    """Prints the processors of one program, in schedule order (temporaries count up across them)."""

    WHILE_COUNTER = "_w"  # the prefix of the counter that bounds a `while` loop

    def __init__(self, program: ir.Program, statics: dict[tuple[str, str], str]):
        self.program = program
        self.statics = statics
        self.processor = ""
        self.locals: dict[str, Type] = {}  # the latest declaration of each local name
        self.loop_ranges: dict[str, tuple[int, int]] = {}  # loop variable -> (min, max)
        self.temp = 0
        self.extensions: set[str] = set()  # extension functions printed so far

    # --- what a language says ----------------------------------------------------------------

    def float_literal(self, v: float) -> str:
        raise NotImplementedError

    def stored(self, member: str) -> str:
        """Where a state, parameter or static is read and written (`x` in Python, `_st->x` in C++)."""
        return member

    def value(self, e: ir.Expr) -> str:
        """An expression as the value of an assignment or a local's initial value."""
        return self.expr(e)

    # --- names -------------------------------------------------------------------------------

    def begin(self, processor: ir.Processor) -> None:
        """Start printing `processor`: its statics are in scope, no locals are."""
        self.processor = processor.name
        self.locals = {}

    def fresh(self, prefix: str = "_i") -> str:
        self.temp += 1
        return f"{prefix}{self.temp}"

    def constant(self, name: str) -> str:
        return {
            "PI": "3.141592653589793",
            "E": "2.718281828459045",
            "INF": self.float_literal(float("inf")),
            "CYCLE": self.float_literal(self.program.cycle),
            "TEAM_SIZE": str(self.program.team_size),
        }[name]

    def variable(self, kind: RefKind, name: str) -> str:
        if kind is RefKind.CONST:
            return self.constant(name)
        if kind is RefKind.STATIC:
            return self.stored(self.statics[(self.processor, name)])
        if kind in (RefKind.STATE, RefKind.PARAM):
            return self.stored(ident(name))
        return ident(name)

    def target_name(self, t: ir.Target) -> str:
        if t.derivative:
            return derivative_name(self.statics, self.processor, t.kind, t.name)
        return self.variable(t.kind, t.name)

    def root_type(self, t: ir.Target) -> Type:
        """The type of the variable an assignment stores into (before its indices)."""
        if t.kind is RefKind.STATIC:
            return next(
                st.type for st in self.program.statics if (st.processor, st.name) == (self.processor, t.name)
            )
        if t.kind is RefKind.STATE:
            return self.program.state(t.name).type
        return self.locals[t.name]

    @contextmanager
    def loop(self, s: ir.For) -> Iterator[None]:
        """Inside the loop its variable's range is known (indices in range need no check)."""
        values = [s.start, s.start + (s.trips - 1) * s.step] if s.trips else [0, -1]
        saved = self.loop_ranges.get(s.var)
        self.loop_ranges[s.var] = (min(values), max(values))
        try:
            yield
        finally:
            if saved is None:
                del self.loop_ranges[s.var]
            else:
                self.loop_ranges[s.var] = saved

    def known_index(self, index: ir.Expr, size: int) -> str | None:
        """The index's text when it is known to be inside 0 .. size-1, else None."""
        if isinstance(index, ir.Const) and 0 <= index.value < size:
            return str(index.value)
        if isinstance(index, ir.Ref) and index.kind is RefKind.LOCAL and index.name in self.loop_ranges:
            lo, hi = self.loop_ranges[index.name]
            if lo >= 0 and hi < size:
                return ident(index.name)
        return None

    # --- the walk ----------------------------------------------------------------------------

    def expr(self, e: ir.Expr) -> str:
        method: Callable[[ir.Expr], str] = getattr(self, "_e_" + type(e).__name__)
        return method(e)

    def _e_Const(self, e: ir.Const) -> str:
        return self.literal(e.value, e.type)

    def _e_Ref(self, e: ir.Ref) -> str:
        return self.variable(e.kind, e.name)

    def literal(self, value: int | float | bool, t: Type) -> str:
        raise NotImplementedError

    def block(self, stmts: Iterable[ir.Stmt], depth: int) -> list[str]:
        lines: list[str] = []
        for s in stmts:
            lines += self.stmt(s, depth)
        return lines

    def stmt(self, s: ir.Stmt, depth: int) -> list[str]:
        """The lines of one statement, indented `depth` levels."""
        pad = "    " * depth
        if isinstance(s, ir.Assign):
            return self.spell_assign(s, self.target_name(s.target), self.value(s.value), pad)
        if isinstance(s, ir.Local):
            init = None if s.init is None else self.value(s.init)
            self.locals[s.name] = s.type
            return self.spell_local(s, init, pad)
        if isinstance(s, ir.If):
            cond, then = self.expr(s.cond), self.block(s.then, depth + 1)
            otherwise = self.block(s.otherwise, depth + 1) if s.otherwise else None
            return self.spell_if(cond, then, otherwise, pad)
        if isinstance(s, ir.For):
            with self.loop(s):
                body = self.block(s.body, depth + 1)
            return self.spell_for(s, body, pad)
        if isinstance(s, ir.While):
            counter = self.fresh(self.WHILE_COUNTER)
            cond = self.expr(s.cond)
            return self.spell_while(s, counter, cond, self.block(s.body, depth + 1), pad)
        if isinstance(s, ir.Break):
            return [pad + self.spell_break()]
        if isinstance(s, ir.Continue):
            return [pad + self.spell_continue()]
        raise ValueError(f"unknown statement {type(s).__name__}")

    def spell_assign(self, s: ir.Assign, name: str, value: str, pad: str) -> list[str]:
        raise NotImplementedError

    def spell_local(self, s: ir.Local, init: str | None, pad: str) -> list[str]:
        raise NotImplementedError

    def spell_if(self, cond: str, then: list[str], otherwise: list[str] | None, pad: str) -> list[str]:
        raise NotImplementedError

    def spell_for(self, s: ir.For, body: list[str], pad: str) -> list[str]:
        raise NotImplementedError

    def spell_while(self, s: ir.While, counter: str, cond: str, body: list[str], pad: str) -> list[str]:
        raise NotImplementedError

    def spell_break(self) -> str:
        raise NotImplementedError

    def spell_continue(self) -> str:
        raise NotImplementedError
