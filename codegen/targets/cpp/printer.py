"""Prints IR expressions and statements as C++17, following docs/arithmetic.md exactly.

States, parameters and statics are members of the model's `State` (reached through `_st`);
locals are C++ locals. Integer arithmetic and the selections go through `ddrt::` (ddrt.hpp).
"""

from __future__ import annotations

import re

from codegen import ir
from codegen.lang.types import Type
from codegen.targets.printer import COMPARISONS, Printer, ident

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


def literal(value: int | float | bool, t: Type) -> str:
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


class CppPrinter(Printer):
    """C++ spellings; states, parameters and statics are members of the model's `State`."""

    def __init__(self, program: ir.Program, statics: dict[tuple[str, str], str]):
        super().__init__(program, statics)
        self.ext = {f.name: qualified(f.cpp) for f in program.platform.functions}

    def float_literal(self, v: float) -> str:
        return float_literal(v)

    def literal(self, value: int | float | bool, t: Type) -> str:
        return literal(value, t)

    def stored(self, member: str) -> str:
        return f"_st->{member}"

    # --- expressions -------------------------------------------------------------------------

    def _e_Index(self, e: ir.Index) -> str:
        base = self.expr(e.base)
        known = self.known_index(e.index, e.base.type.dims[0])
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
        if op in COMPARISONS:
            return f"({a} {COMPARISONS[op]} {b})"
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

    def spell_assign(self, s: ir.Assign, name: str, value: str, pad: str) -> list[str]:
        t, path = s.target, name
        if not t.indices:
            return [f"{pad}{path} = {value};"]
        dims = self.root_type(t).dims
        decls, conds = [], []
        for i, index in enumerate(t.indices):
            known = self.known_index(index, dims[i])
            if known is not None:
                path += f"[{known}]"
                continue
            tmp = self.fresh()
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

    def spell_local(self, s: ir.Local, init: str | None, pad: str) -> list[str]:
        value = zero(s.type) if init is None else init
        return [f"{pad}[[maybe_unused]] {cpp_type(s.type)} {ident(s.name)} = {value};"]

    def spell_if(self, cond: str, then: list[str], otherwise: list[str] | None, pad: str) -> list[str]:
        out = [f"{pad}if ({_unparen(cond)}) {{", *then]
        if otherwise is not None:
            out += [f"{pad}}} else {{", *otherwise]
        return [*out, f"{pad}}}"]

    def spell_for(self, s: ir.For, body: list[str], pad: str) -> list[str]:
        t = self.fresh("_t")
        return [
            f"{pad}for (std::int32_t {t} = 0; {t} < {s.trips}; ++{t}) {{  // line {s.line}",
            f"{pad}    [[maybe_unused]] const std::int32_t {ident(s.var)} = "
            f"static_cast<std::int32_t>({s.start} + static_cast<std::int64_t>({t}) * {s.step});",
            *body,
            f"{pad}}}",
        ]

    def spell_while(self, s: ir.While, counter: str, cond: str, body: list[str], pad: str) -> list[str]:
        return [
            f"{pad}for (std::int32_t {counter} = 0; {counter} < {s.bound}; ++{counter}) {{  // while, line {s.line}",
            f"{pad}    if (!{cond}) break;",
            *body,
            f"{pad}}}",
        ]

    def spell_break(self) -> str:
        return "break;"

    def spell_continue(self) -> str:
        return "continue;"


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
