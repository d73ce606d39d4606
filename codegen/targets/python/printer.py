"""Prints IR expressions and statements as Python, following docs/arithmetic.md exactly.

Straight-line code over local variables: states, parameters and statics are locals of `step`
(loaded from the controller at the start, stored back at the end). Helpers with a leading `_`
(runtime.py, copied into every controller) implement what Python's operators do differently from C.
"""

from __future__ import annotations

from collections.abc import Iterable

from codegen import ir
from codegen.lang.types import Type
from codegen.targets.printer import COMPARISONS, Printer, ident

_INT_WRAP = "((({}) + 0x80000000) & 0xFFFFFFFF) - 0x80000000"
_UNARY_CALLS = {"sinc": "_sinc", "sign": "_sign", "floor": "_floor", "ceil": "_ceil", "trunc": "_trunc"}


def float_literal(v: float) -> str:
    if v != v:
        return "_NAN"
    if v in (float("inf"), float("-inf")):
        return "_INF" if v > 0 else "(-_INF)"
    return repr(float(v))


def literal(value: int | float | bool, t: Type) -> str:
    if t.base == "bool":
        return "True" if value else "False"
    if t.base == "int":
        return f"({int(value)})" if value < 0 else str(int(value))
    return float_literal(float(value))


def zero(t: Type) -> str:
    """A fresh zero (false) value of type t; arrays as (nested) lists."""
    z = {"float": "0.0", "int": "0", "bool": "False"}[t.base]
    if not t.dims:
        return z
    inner = f"[{z}] * {t.dims[-1]}"
    for d in reversed(t.dims[:-1]):
        inner = f"[{inner} for _ in range({d})]"
    return inner


def copy_of(text: str, t: Type) -> str:
    """A copy of an array value (value semantics, as C++ std::array)."""
    if len(t.dims) == 1:
        return f"list({text})"
    return f"_deepcopy({text})"


def _simple(e: ir.Expr) -> bool:
    return isinstance(e, ir.Ref | ir.Const)


class PythonPrinter(Printer):
    """Python spellings; statements go into the body of `step`, so blocks need at least `pass`."""

    WHILE_COUNTER = "_i"

    def float_literal(self, v: float) -> str:
        return float_literal(v)

    def literal(self, value: int | float | bool, t: Type) -> str:
        return literal(value, t)

    def value(self, e: ir.Expr) -> str:
        text = self.expr(e)
        return copy_of(text, e.type) if e.type.is_array else text

    # --- expressions -------------------------------------------------------------------------

    def _checked_index(self, index: ir.Expr, size: int) -> tuple[str, str | None]:
        """(index text, bounds condition or None when the index is known to be inside)."""
        known = self.known_index(index, size)
        if known is not None:
            return known, None
        if isinstance(index, ir.Const):
            return str(index.value), "False"
        if _simple(index):
            text = self.expr(index)
            return text, f"0 <= {text} < {size}"
        tmp = self.fresh()
        return tmp, f"0 <= ({tmp} := {self.expr(index)}) < {size}"

    def _e_Index(self, e: ir.Index) -> str:
        base = self.expr(e.base)
        idx, cond = self._checked_index(e.index, e.base.type.dims[0])
        if cond is None:
            return f"{base}[{idx}]"
        return f"({base}[{idx}] if {cond} else {zero(e.type)})"

    def _e_Unary(self, e: ir.Unary) -> str:
        operand = self.expr(e.operand)
        if e.op == "not":
            return f"(not {operand})"
        if e.type.base == "int":
            return "(" + _INT_WRAP.format(f"-{operand}") + ")"
        return f"(-{operand})"

    def _e_Binary(self, e: ir.Binary) -> str:
        a, b = self.expr(e.left), self.expr(e.right)
        op = e.op
        if op in ("and", "or"):
            return f"({a} {op} {b})"
        if op in COMPARISONS:
            return f"({a} {COMPARISONS[op]} {b})"
        if e.type.base == "int":
            if op in ("add", "sub", "mul"):
                sym = {"add": "+", "sub": "-", "mul": "*"}[op]
                return "(" + _INT_WRAP.format(f"{a} {sym} {b}") + ")"
            return f"{'_idiv' if op == 'div' else '_imod'}({a}, {b})"
        if op in ("add", "sub", "mul"):
            return f"({a} {({'add': '+', 'sub': '-', 'mul': '*'})[op]} {b})"
        if op == "div":
            # Python raises on x / 0.0 where IEEE gives inf or NaN.
            right = e.right.operand if isinstance(e.right, ir.Convert) else e.right
            if isinstance(right, ir.Const) and right.value != 0:
                return f"({a} / {b})"
            if _simple(e.right):
                return f"({a} / {b} if {b} else _fdiv0({a}, {b}))"
            return f"_fdiv({a}, {b})"
        if op == "mod":
            return f"_fmod({a}, {b})"
        raise ValueError(f"unknown operator {op!r}")

    def _e_Convert(self, e: ir.Convert) -> str:
        src, dst = e.operand.type.base, e.type.base
        if src == dst:
            return self.expr(e.operand)
        if isinstance(e.operand, ir.Const) and src == "int" and dst == "float":
            return float_literal(float(e.operand.value))  # exact
        v = self.expr(e.operand)
        if dst == "float":
            return f"float({v})" if src == "int" else f"(1.0 if {v} else 0.0)"
        if dst == "int":
            return f"_toint({v})" if src == "float" else f"(1 if {v} else 0)"
        return f"({v} != 0)"

    def _e_Call(self, e: ir.Call) -> str:
        args = [self.expr(a) for a in e.args]
        if e.extension:
            self.extensions.add(e.func)
            return f"_x_{ident(e.func)}({', '.join(args)})"
        f = e.func
        if f == "abs":
            return f"_iabs({args[0]})" if e.type.base == "int" else f"abs({args[0]})"
        if f in ("min", "max"):
            a, b = args
            if all(_simple(x) for x in e.args):
                return f"({b} if {b} < {a} else {a})" if f == "min" else f"({b} if {a} < {b} else {a})"
            return f"_{f}({a}, {b})"
        if f == "clamp":
            return f"_clamp({', '.join(args)})"
        return f"{_UNARY_CALLS.get(f, '_' + f)}({', '.join(args)})"

    def _e_Select(self, e: ir.Select) -> str:
        return f"({self.expr(e.then)} if {self.expr(e.cond)} else {self.expr(e.otherwise)})"

    def _e_MatesCount(self, e: ir.MatesCount) -> str:
        return f"len(_m_{ident(e.state)})"

    def _e_MatesReduce(self, e: ir.MatesReduce) -> str:
        kind = "i" if e.type.base == "int" else ""
        return f"_mates_{kind}{e.op}(_m_{ident(e.state)})"

    def _e_MatesIndex(self, e: ir.MatesIndex) -> str:
        vec = f"_m_{ident(e.state)}"
        if _simple(e.index):
            i = self.expr(e.index)
            return f"({vec}[{i}] if 0 <= {i} < len({vec}) else {zero(e.type)})"
        tmp = self.fresh()
        return f"({vec}[{tmp}] if 0 <= ({tmp} := {self.expr(e.index)}) < len({vec}) else {zero(e.type)})"

    # --- statements --------------------------------------------------------------------------

    def block(self, stmts: Iterable[ir.Stmt], depth: int) -> list[str]:
        return super().block(stmts, depth) or ["    " * depth + "pass"]

    def spell_assign(self, s: ir.Assign, name: str, value: str, pad: str) -> list[str]:
        t = s.target
        if not t.indices:
            return [f"{pad}{name} = {value}"]
        conds, path, dims = [], name, self.root_type(t).dims
        for i, index in enumerate(t.indices):
            idx, cond = self._checked_index(index, dims[i])
            if cond is not None:
                conds.append(cond)
            path += f"[{idx}]"
        if not conds:
            return [f"{pad}{path} = {value}"]
        # A store outside the array does nothing.
        return [f"{pad}if {' and '.join(conds)}:", f"{pad}    {path} = {value}"]

    def spell_local(self, s: ir.Local, init: str | None, pad: str) -> list[str]:
        return [f"{pad}{ident(s.name)} = {zero(s.type) if init is None else init}"]

    def spell_if(self, cond: str, then: list[str], otherwise: list[str] | None, pad: str) -> list[str]:
        out = [f"{pad}if {cond}:", *then]
        if otherwise is not None:
            out += [f"{pad}else:", *otherwise]
        return out

    def spell_for(self, s: ir.For, body: list[str], pad: str) -> list[str]:
        end = s.start + s.trips * s.step
        step = f", {s.step}" if s.step != 1 else ""
        return [f"{pad}for {ident(s.var)} in range({s.start}, {end}{step}):  # line {s.line}", *body]

    def spell_while(self, s: ir.While, counter: str, cond: str, body: list[str], pad: str) -> list[str]:
        return [
            f"{pad}for {counter} in range({s.bound}):  # while, line {s.line}",
            f"{pad}    if not {cond}:",
            f"{pad}        break",
            *body,
        ]

    def spell_break(self) -> str:
        return "break"

    def spell_continue(self) -> str:
        return "continue"
