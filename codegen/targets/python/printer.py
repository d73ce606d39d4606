"""Prints IR expressions and statements as Python, following docs/arithmetic.md exactly.

Straight-line code over local variables: states, parameters and statics are locals of `step`
(loaded from the controller at the start, stored back at the end). Helpers with a leading `_`
(defined in the module template) implement what Python's operators do differently from C.
"""

from __future__ import annotations

from codegen import ir
from codegen.ir import RefKind
from codegen.mangle import mangle
from codegen.names import IDENTIFIER
from codegen.types import Type

_INT_WRAP = "((({}) + 0x80000000) & 0xFFFFFFFF) - 0x80000000"
_CMP = {"lt": "<", "le": "<=", "gt": ">", "ge": ">=", "eq": "==", "ne": "!="}
_UNARY_CALLS = {"sinc": "_sinc", "sign": "_sign", "floor": "_floor", "ceil": "_ceil", "trunc": "_trunc"}


def ident(name: str) -> str:
    """A model identifier, checked once more (defence in depth) and mangled."""
    if not IDENTIFIER.match(name) or "__" in name:
        raise ValueError(f"refusing to print {name!r} as an identifier")
    return mangle(name)


def float_literal(v: float) -> str:
    if v != v:
        return "_NAN"
    if v in (float("inf"), float("-inf")):
        return "_INF" if v > 0 else "(-_INF)"
    return repr(float(v))


def literal(value, t: Type) -> str:
    if t.base == "bool":
        return "True" if value else "False"
    if t.base == "int":
        return f"({int(value)})" if value < 0 else str(int(value))
    return float_literal(float(value))


def parameter_value(p: ir.Parameter):
    """A parameter's value as both targets hold it: ints beyond 32 bits saturate, as `int(x)` does
    (the checker does not bound int parameters; values set later go through the same rule)."""
    if p.type.base == "int" and not isinstance(p.value, bool):
        return max(-(2**31), min(2**31 - 1, int(p.value)))
    return p.value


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


class PythonPrinter:
    def __init__(self, program: ir.Program, statics: dict[tuple[str, str], str]):
        self.program = program
        self.statics = statics
        self.processor = ""
        self.loop_ranges: dict[str, tuple[int, int]] = {}  # loop variable -> (min, max)
        self.temp = 0
        self.locals: dict[str, Type] = {}  # the latest declaration of each local name
        self.extensions: set[str] = set()  # extension functions printed so far

    # --- expressions -------------------------------------------------------------------------

    def expr(self, e: ir.Expr) -> str:
        return getattr(self, "_e_" + type(e).__name__)(e)

    def _e_Const(self, e: ir.Const) -> str:
        return literal(e.value, e.type)

    def _e_Ref(self, e: ir.Ref) -> str:
        if e.kind is RefKind.CONST:
            return {
                "PI": "3.141592653589793",
                "E": "2.718281828459045",
                "INF": "_INF",
                "CYCLE": float_literal(self.program.cycle),
                "TEAM_SIZE": str(self.program.team_size),
            }[e.name]
        if e.kind is RefKind.STATIC:
            return self.statics[(self.processor, e.name)]
        return ident(e.name)

    def _fresh(self) -> str:
        self.temp += 1
        return f"_i{self.temp}"

    def _checked_index(self, index: ir.Expr, size: int) -> tuple[str, str | None]:
        """(index text, bounds condition or None when the index is known to be inside)."""
        if isinstance(index, ir.Const):
            return str(index.value), None if 0 <= index.value < size else "False"
        if isinstance(index, ir.Ref) and index.kind is RefKind.LOCAL and index.name in self.loop_ranges:
            lo, hi = self.loop_ranges[index.name]
            if lo >= 0 and hi < size:
                return ident(index.name), None
        if _simple(index):
            text = self.expr(index)
            return text, f"0 <= {text} < {size}"
        tmp = self._fresh()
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
        if op in _CMP:
            return f"({a} {_CMP[op]} {b})"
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
        tmp = self._fresh()
        return f"({vec}[{tmp}] if 0 <= ({tmp} := {self.expr(e.index)}) < len({vec}) else {zero(e.type)})"

    # --- statements --------------------------------------------------------------------------

    def target_name(self, t: ir.Target) -> str:
        if t.kind == "deriv":
            if t.of is RefKind.STATIC:
                return "_d" + self.statics[(self.processor, t.name)]
            return f"_d_{ident(t.name)}"
        if t.kind is RefKind.STATIC:
            return self.statics[(self.processor, t.name)]
        return ident(t.name)

    def block(self, stmts, depth: int) -> list[str]:
        lines: list[str] = []
        for s in stmts:
            lines += self.stmt(s, depth)
        return lines or ["    " * depth + "pass"]

    def stmt(self, s: ir.Stmt, depth: int) -> list[str]:
        pad = "    " * depth
        if isinstance(s, ir.Assign):
            return self._assign(s, pad)
        if isinstance(s, ir.Local):
            init = zero(s.type) if s.init is None else self._value(s.init)
            self.locals[s.name] = s.type
            return [f"{pad}{ident(s.name)} = {init}"]
        if isinstance(s, ir.If):
            out = [f"{pad}if {self.expr(s.cond)}:", *self.block(s.then, depth + 1)]
            if s.otherwise:
                out += [f"{pad}else:", *self.block(s.otherwise, depth + 1)]
            return out
        if isinstance(s, ir.For):
            end = s.start + s.trips * s.step
            values = [s.start, s.start + (s.trips - 1) * s.step] if s.trips else [0, -1]
            saved = self.loop_ranges.get(s.var)
            self.loop_ranges[s.var] = (min(values), max(values))
            body = self.block(s.body, depth + 1)
            if saved is None:
                del self.loop_ranges[s.var]
            else:
                self.loop_ranges[s.var] = saved
            step = f", {s.step}" if s.step != 1 else ""
            return [f"{pad}for {ident(s.var)} in range({s.start}, {end}{step}):  # line {s.line}", *body]
        if isinstance(s, ir.While):
            tmp = self._fresh()
            return [
                f"{pad}for {tmp} in range({s.bound}):  # while, line {s.line}",
                f"{pad}    if not {self.expr(s.cond)}:",
                f"{pad}        break",
                *self.block(s.body, depth + 1),
            ]
        if isinstance(s, ir.Break):
            return [f"{pad}break"]
        if isinstance(s, ir.Continue):
            return [f"{pad}continue"]
        raise ValueError(f"unknown statement {type(s).__name__}")

    def _value(self, e: ir.Expr) -> str:
        text = self.expr(e)
        return copy_of(text, e.type) if e.type.is_array else text

    def _assign(self, s: ir.Assign, pad: str) -> list[str]:
        t = s.target
        name = self.target_name(t)
        value = self._value(s.value)
        if not t.indices:
            return [f"{pad}{name} = {value}"]
        root = self._root_type(t)
        conds, path, dims = [], name, root.dims
        for i, index in enumerate(t.indices):
            idx, cond = self._checked_index(index, dims[i])
            if cond is not None:
                conds.append(cond)
            path += f"[{idx}]"
        if not conds:
            return [f"{pad}{path} = {value}"]
        # A store outside the array does nothing.
        return [f"{pad}if {' and '.join(conds)}:", f"{pad}    {path} = {value}"]

    def _root_type(self, t: ir.Target) -> Type:
        if (t.kind == "deriv" and t.of is RefKind.STATIC) or t.kind is RefKind.STATIC:
            return next(
                st.type for st in self.program.statics if (st.processor, st.name) == (self.processor, t.name)
            )
        if t.kind == "deriv" or t.kind is RefKind.STATE:
            return self.program.state(t.name).type
        return self.locals[t.name]
