"""Prints IR expressions and statements as C++17, following docs/arithmetic.md exactly.

States, parameters and statics are members of the model's `State` (reached through `_st`);
locals are C++ locals. Integer arithmetic and the selections go through `ddrt::` (ddrt.hpp).
"""

from __future__ import annotations

import re

from codegen import ir
from codegen.ir import RefKind
from codegen.targets.python.printer import ident
from codegen.types import Type

_CMP = {"lt": "<", "le": "<=", "gt": ">", "ge": ">=", "eq": "==", "ne": "!="}
_QUALIFIED = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(::[A-Za-z_][A-Za-z0-9_]*)*$")
_STD = {
    **{f: f"std::{f}" for f in ("sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh")},
    **{f: f"std::{f}" for f in ("exp", "log", "log10", "sqrt", "floor", "ceil", "trunc", "atan2", "pow")},
    "fmod": "std::fmod",
    "sinc": "ddrt::sinc",
    "sign": "ddrt::sign",
}
_BASE = {"float": "double", "int": "std::int32_t", "bool": "bool"}


def cpp_type(t: Type) -> str:
    text = _BASE[t.base]
    for d in reversed(t.dims):
        text = f"std::array<{text}, {d}>"
    return text


def float_literal(v: float) -> str:
    if v != v:
        return "ddrt::NaN"
    if v in (float("inf"), float("-inf")):
        return "ddrt::INF" if v > 0 else "(-ddrt::INF)"
    text = repr(float(v))  # the shortest text that reads back as the same double
    return f"({text})" if text.startswith("-") else text


def literal(value, t: Type) -> str:
    if t.base == "bool":
        return "true" if value else "false"
    if t.base == "int":
        v = int(value)
        if v == -(2**31):
            return "(-2147483647 - 1)"
        return f"({v})" if v < 0 else str(v)
    return float_literal(float(value))


def zero(t: Type) -> str:
    if t.dims:
        return f"{cpp_type(t)}{{}}"
    return {"float": "0.0", "int": "0", "bool": "false"}[t.base]


def qualified(name: str) -> str:
    if not _QUALIFIED.match(name) or "__" in name:
        raise ValueError(f"{name!r} is not a C++ qualified name")
    return name


class CppPrinter:
    def __init__(self, program: ir.Program, statics: dict[tuple[str, str], str]):
        self.program = program
        self.statics = statics
        self.processor = ""
        self.loop_ranges: dict[str, tuple[int, int]] = {}
        self.locals: dict[str, Type] = {}
        self.temp = 0
        self.extensions: set[str] = set()  # extension functions printed so far
        self.ext = {f.name: qualified(f.cpp) for f in program.platform.functions}

    def _fresh(self, prefix: str = "_i") -> str:
        self.temp += 1
        return f"{prefix}{self.temp}"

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
                "INF": "ddrt::INF",
                "CYCLE": float_literal(self.program.cycle),
                "TEAM_SIZE": str(self.program.team_size),
            }[e.name]
        if e.kind is RefKind.STATIC:
            return f"_st->{self.statics[(self.processor, e.name)]}"
        if e.kind in (RefKind.STATE, RefKind.PARAM):
            return f"_st->{ident(e.name)}"
        return ident(e.name)

    def _known_index(self, index: ir.Expr, size: int) -> str | None:
        if isinstance(index, ir.Const) and 0 <= index.value < size:
            return str(index.value)
        if isinstance(index, ir.Ref) and index.kind is RefKind.LOCAL and index.name in self.loop_ranges:
            lo, hi = self.loop_ranges[index.name]
            if lo >= 0 and hi < size:
                return ident(index.name)
        return None

    def _e_Index(self, e: ir.Index) -> str:
        base = self.expr(e.base)
        known = self._known_index(e.index, e.base.type.dims[0])
        if known is not None:
            return f"{base}[{known}]"
        return f"ddrt::at({base}, {self.expr(e.index)})"

    def _e_Unary(self, e: ir.Unary) -> str:
        v = self.expr(e.operand)
        if e.op == "not":
            return f"(!{v})"
        return f"ddrt::ineg({v})" if e.type.base == "int" else f"(-{v})"

    def _e_Binary(self, e: ir.Binary) -> str:
        a, b = self.expr(e.left), self.expr(e.right)
        op = e.op
        if op == "and":
            return f"({a} && {b})"
        if op == "or":
            return f"({a} || {b})"
        if op in _CMP:
            return f"({a} {_CMP[op]} {b})"
        if e.type.base == "int":
            return f"ddrt::i{op}({a}, {b})"
        if op == "mod":
            return f"std::fmod({a}, {b})"
        return f"({a} {({'add': '+', 'sub': '-', 'mul': '*', 'div': '/'})[op]} {b})"

    def _e_Convert(self, e: ir.Convert) -> str:
        src, dst = e.operand.type.base, e.type.base
        if src == dst:
            return self.expr(e.operand)
        if isinstance(e.operand, ir.Const) and src == "int" and dst == "float":
            return float_literal(float(e.operand.value))
        v = self.expr(e.operand)
        if dst == "float":
            return f"static_cast<double>({v})" if src == "int" else f"({v} ? 1.0 : 0.0)"
        if dst == "int":
            return f"ddrt::toint({v})" if src == "float" else f"({v} ? 1 : 0)"
        return f"({v} != 0)"

    def _e_Call(self, e: ir.Call) -> str:
        args = ", ".join(self.expr(a) for a in e.args)
        if e.extension:
            self.extensions.add(e.func)
            return f"{self.ext[e.func]}({args})"
        f = e.func
        if f == "abs":
            return f"ddrt::iabs({args})" if e.type.base == "int" else f"std::fabs({args})"
        if f in ("min", "max", "clamp"):
            return f"ddrt::{f}({args})"
        return f"{_STD[f]}({args})"

    def _e_Select(self, e: ir.Select) -> str:
        return f"({self.expr(e.cond)} ? {self.expr(e.then)} : {self.expr(e.otherwise)})"

    def _e_MatesCount(self, e: ir.MatesCount) -> str:
        return f"_st->_mn_{ident(e.state)}"

    def _e_MatesReduce(self, e: ir.MatesReduce) -> str:
        n = ident(e.state)
        return f"ddrt::mates_{e.op}(_st->_m_{n}, _st->_mn_{n})"

    def _e_MatesIndex(self, e: ir.MatesIndex) -> str:
        n = ident(e.state)
        return f"ddrt::mates_at(_st->_m_{n}, _st->_mn_{n}, {self.expr(e.index)})"

    # --- statements --------------------------------------------------------------------------

    def target_name(self, t: ir.Target) -> str:
        if t.kind == "deriv":
            if t.of is RefKind.STATIC:
                return "_d" + self.statics[(self.processor, t.name)]
            return f"_d_{ident(t.name)}"
        if t.kind is RefKind.STATIC:
            return f"_st->{self.statics[(self.processor, t.name)]}"
        if t.kind is RefKind.STATE:
            return f"_st->{ident(t.name)}"
        return ident(t.name)

    def block(self, stmts, depth: int) -> list[str]:
        lines: list[str] = []
        for s in stmts:
            lines += self.stmt(s, depth)
        return lines

    def stmt(self, s: ir.Stmt, depth: int) -> list[str]:
        pad = "    " * depth
        if isinstance(s, ir.Assign):
            return self._assign(s, pad)
        if isinstance(s, ir.Local):
            init = zero(s.type) if s.init is None else self.expr(s.init)
            self.locals[s.name] = s.type
            return [f"{pad}[[maybe_unused]] {cpp_type(s.type)} {ident(s.name)} = {init};"]
        if isinstance(s, ir.If):
            out = [f"{pad}if ({_unparen(self.expr(s.cond))}) {{", *self.block(s.then, depth + 1)]
            if s.otherwise:
                out += [f"{pad}}} else {{", *self.block(s.otherwise, depth + 1)]
            return [*out, f"{pad}}}"]
        if isinstance(s, ir.For):
            values = [s.start, s.start + (s.trips - 1) * s.step] if s.trips else [0, -1]
            saved = self.loop_ranges.get(s.var)
            self.loop_ranges[s.var] = (min(values), max(values))
            body = self.block(s.body, depth + 1)
            if saved is None:
                del self.loop_ranges[s.var]
            else:
                self.loop_ranges[s.var] = saved
            t = self._fresh("_t")
            return [
                f"{pad}for (std::int32_t {t} = 0; {t} < {s.trips}; ++{t}) {{  // line {s.line}",
                f"{pad}    [[maybe_unused]] const std::int32_t {ident(s.var)} = "
                f"static_cast<std::int32_t>({s.start} + static_cast<std::int64_t>({t}) * {s.step});",
                *body,
                f"{pad}}}",
            ]
        if isinstance(s, ir.While):
            t = self._fresh("_w")
            return [
                f"{pad}for (std::int32_t {t} = 0; {t} < {s.bound}; ++{t}) {{  // while, line {s.line}",
                f"{pad}    if (!{self.expr(s.cond)}) break;",
                *self.block(s.body, depth + 1),
                f"{pad}}}",
            ]
        if isinstance(s, ir.Break):
            return [f"{pad}break;"]
        if isinstance(s, ir.Continue):
            return [f"{pad}continue;"]
        raise ValueError(f"unknown statement {type(s).__name__}")

    def _assign(self, s: ir.Assign, pad: str) -> list[str]:
        t = s.target
        path = self.target_name(t)
        value = self.expr(s.value)
        if not t.indices:
            return [f"{pad}{path} = {value};"]
        dims = self._root_type(t).dims
        decls, conds = [], []
        for i, index in enumerate(t.indices):
            known = self._known_index(index, dims[i])
            if known is not None:
                path += f"[{known}]"
                continue
            tmp = self._fresh()
            decls.append(f"const std::int32_t {tmp} = {self.expr(index)};")
            conds.append(f"{tmp} >= 0 && {tmp} < {dims[i]}")
            path += f"[static_cast<std::size_t>({tmp})]"
        if not conds:
            return [f"{pad}{path} = {value};"]
        # A store outside the array does nothing.
        return [
            f"{pad}{{",
            *(f"{pad}    {d}" for d in decls),
            f"{pad}    if ({' && '.join(conds)}) {path} = {value};",
            f"{pad}}}",
        ]

    def _root_type(self, t: ir.Target) -> Type:
        if (t.kind == "deriv" and t.of is RefKind.STATIC) or t.kind is RefKind.STATIC:
            return next(
                st.type for st in self.program.statics if (st.processor, st.name) == (self.processor, t.name)
            )
        if t.kind == "deriv" or t.kind is RefKind.STATE:
            return self.program.state(t.name).type
        return self.locals[t.name]


def _unparen(text: str) -> str:
    """`(a < b)` -> `a < b` when the outer parentheses enclose the whole text."""
    if not (text.startswith("(") and text.endswith(")")):
        return text
    depth = 0
    for i, ch in enumerate(text):
        depth += ch == "("
        depth -= ch == ")"
        if depth == 0 and i < len(text) - 1:
            return text
    return text[1:-1]
