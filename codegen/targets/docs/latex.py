"""Processor bodies as LaTeX for model.md, printed from the IR with the notation of mathml.py.

The Markdown wraps each formula as $`...`$, which GitHub and GitLab render as mathematics and
every other renderer shows as code. Only checked identifiers and numbers reach a formula, so
the one character to escape is `_` inside upright names.
"""

from __future__ import annotations

import math as libm

from codegen import ir
from codegen.ir import RefKind
from codegen.targets.docs.mathml import ATOM, GREEK, UNARY_PREC

CONSTANTS = {
    "PI": r"\pi",
    "E": r"\mathrm{e}",
    "INF": r"\infty",
    "CYCLE": r"\Delta t",
    "TEAM_SIZE": r"N_{\mathrm{team}}",
}
BINARY = {
    "or": (r"\lor", 1),
    "and": (r"\land", 2),
    "eq": ("=", 3),
    "ne": (r"\neq", 3),
    "lt": ("<", 4),
    "le": (r"\le", 4),
    "gt": (">", 4),
    "ge": (r"\ge", 4),
    "add": ("+", 5),
    "sub": ("-", 5),
    "mul": (r"\cdot", 6),
    "mod": (r"\bmod", 6),
}
BRACKETS = {
    "abs": (r"\left|", r"\right|"),
    "floor": (r"\lfloor ", r" \rfloor"),
    "ceil": (r"\lceil ", r" \rceil"),
}
_LATEX_GREEK = {name: "\\var" + name if name in ("phi", "epsilon") else "\\" + name for name in GREEK}


def _text(name: str) -> str:
    return name.replace("_", r"\_")


def _paren(s: str) -> str:
    return rf"\left({s}\right)"


def identifier(name: str, indices: list[str] | tuple[str, ...] = (), *, dot: bool = False) -> str:
    """`a_keep` -> a_{\\mathrm{keep}}, `phi` -> \\varphi, `home_dist` -> \\mathit{home\\_dist}."""
    base, _, rest = name.partition("_")
    sub: str | None = rest
    if base in GREEK:
        head, sub = _LATEX_GREEK[base], sub or None
    elif len(base) == 1 and sub:
        head = base
    else:
        head, sub = (name if len(name) == 1 else rf"\mathit{{{_text(name)}}}"), None
    if dot:
        head = rf"\dot{{{head}}}" if sub is not None or base in GREEK or len(name) == 1 else head + "'"
    subs = ([rf"\mathrm{{{_text(sub)}}}"] if sub else []) + list(indices)
    return f"{head}_{{{','.join(subs)}}}" if subs else head


def number(value: int | float | bool) -> tuple[str, int]:
    if isinstance(value, bool):
        return rf"\mathrm{{{'true' if value else 'false'}}}", ATOM
    if isinstance(value, float):
        if libm.isnan(value):
            return r"\mathrm{NaN}", ATOM
        if libm.isinf(value):
            return (r"\infty", ATOM) if value > 0 else (r"-\infty", UNARY_PREC)
        text = str(int(value)) if value.is_integer() and abs(value) < 1e15 else repr(value)
    else:
        text = str(value)
    if "e" in text:
        mantissa, _, exponent = text.partition("e")
        text = rf"{mantissa} \cdot 10^{{{int(exponent)}}}"
    return text, (UNARY_PREC if text.startswith("-") else ATOM)


def mates(state: str) -> str:
    return rf"\mathrm{{mates}}.{identifier(state)}"


def expr(e: ir.Expr) -> tuple[str, int]:
    if isinstance(e, ir.Const):
        return number(e.value)
    if isinstance(e, ir.Ref):
        if e.kind is RefKind.CONST and e.name in CONSTANTS:
            return CONSTANTS[e.name], ATOM
        return identifier(e.name), ATOM
    if isinstance(e, ir.Index):
        base: ir.Expr = e
        indices: list[str] = []
        while isinstance(base, ir.Index):
            indices.insert(0, expr(base.index)[0])
            base = base.base
        if isinstance(base, ir.Ref) and base.kind is not RefKind.CONST:
            return identifier(base.name, indices), ATOM
        inner, prec = expr(base)
        return f"{{{_paren(inner) if prec < ATOM else inner}}}_{{{','.join(indices)}}}", ATOM
    if isinstance(e, ir.Convert):
        return expr(e.operand)
    if isinstance(e, ir.Unary):
        inner, prec = expr(e.operand)
        return ("-" if e.op == "neg" else r"\lnot ") + (
            _paren(inner) if prec < UNARY_PREC else inner
        ), UNARY_PREC
    if isinstance(e, ir.Binary):
        return _binary(e)
    if isinstance(e, ir.Call):
        return _call(e)
    if isinstance(e, ir.Select):
        rows = []
        while isinstance(e, ir.Select):
            rows.append(rf"{expr(e.then)[0]} & \text{{if }} {expr(e.cond)[0]}")
            e = e.otherwise
        rows.append(rf"{expr(e)[0]} & \text{{otherwise}}")
        return r"\begin{cases} " + r" \\ ".join(rows) + r" \end{cases}", 0
    if isinstance(e, ir.MatesCount):
        return rf"\left|{mates(e.state)}\right|", ATOM
    if isinstance(e, ir.MatesReduce):
        return rf"\operatorname{{{e.op}}}{_paren(mates(e.state))}", ATOM
    if isinstance(e, ir.MatesIndex):
        return f"{{{_paren(mates(e.state))}}}_{{{expr(e.index)[0]}}}", ATOM
    raise TypeError(f"no LaTeX for {type(e).__name__}")


def _binary(e: ir.Binary) -> tuple[str, int]:
    left, lp = expr(e.left)
    right, rp = expr(e.right)
    if e.op == "div":
        frac = rf"\frac{{{left}}}{{{right}}}"
        if e.type.base == "int":
            return rf"\operatorname{{trunc}}{_paren(frac)}", ATOM
        return frac, ATOM - 1
    symbol, prec = BINARY[e.op]
    if lp < prec or (lp == prec and prec in (3, 4)):
        left = _paren(left)
    associative = e.op in ("add", "mul", "and", "or")
    if rp < prec or (rp == prec and not associative) or (rp == UNARY_PREC and prec >= 5):
        right = _paren(right)
    return f"{left} {symbol} {right}", prec


def _call(e: ir.Call) -> tuple[str, int]:
    args = [expr(a) for a in e.args]
    if not e.extension:
        if e.func == "sqrt":
            return rf"\sqrt{{{args[0][0]}}}", ATOM
        if e.func in BRACKETS:
            left, right = BRACKETS[e.func]
            return f"{left}{args[0][0]}{right}", ATOM
        if e.func == "pow":
            base, bp = args[0]
            return f"{{{base if bp >= ATOM else _paren(base)}}}^{{{args[1][0]}}}", ATOM
        if e.func == "exp":
            return rf"\mathrm{{e}}^{{{args[0][0]}}}", ATOM
    return rf"\operatorname{{{_text(e.func)}}}{_paren(', '.join(a for a, _ in args))}", ATOM


def target(t: ir.Target) -> str:
    return identifier(t.name, [expr(i)[0] for i in t.indices], dot=t.derivative)


def _m(formula: str) -> str:
    return f"$`{formula}`$"


def body(stmts: tuple[ir.Stmt, ...], depth: int = 0) -> list[str]:
    """A processor body as Markdown list lines: one formula per assignment, control flow in words."""
    pad = "  " * depth
    lines = []
    for s in stmts:
        at = f"{pad}- ({s.line}) "
        if isinstance(s, ir.Assign):
            lines.append(at + _m(f"{target(s.target)} = {expr(s.value)[0]}"))
        elif isinstance(s, ir.Local):
            value = (
                expr(s.init)[0] if s.init is not None else number(False if s.type.base == "bool" else 0)[0]
            )
            lines.append(at + _m(f"{identifier(s.name)} = {value}") + f" (local {s.type})")
        elif isinstance(s, ir.If):
            lines.append(at + "if " + _m(expr(s.cond)[0]) + ":")
            lines += body(s.then, depth + 1)
            otherwise = s.otherwise
            while len(otherwise) == 1 and isinstance(otherwise[0], ir.If):
                lines.append(f"{pad}- else if " + _m(expr(otherwise[0].cond)[0]) + ":")
                lines += body(otherwise[0].then, depth + 1)
                otherwise = otherwise[0].otherwise
            if otherwise:
                lines.append(f"{pad}- else:")
                lines += body(otherwise, depth + 1)
        elif isinstance(s, ir.For):
            cmp = r"\le" if s.inclusive else "<"
            v = identifier(s.var)
            head = f"{v} = {s.start};\\ {v} {cmp} {s.stop};\\ {v} \\mathrel{{+}}= {s.step}"
            lines.append(at + "for " + _m(head) + f" ({s.trips} iterations):")
            lines += body(s.body, depth + 1)
        elif isinstance(s, ir.While):
            lines.append(at + "while " + _m(expr(s.cond)[0]) + f" (at most {s.bound} iterations):")
            lines += body(s.body, depth + 1)
        elif isinstance(s, ir.Break):
            lines.append(at + "break")
        elif isinstance(s, ir.Continue):
            lines.append(at + "continue")
        else:
            raise TypeError(f"no LaTeX for {type(s).__name__}")
    return lines


def euler_step(i: ir.Integration) -> str:
    x = identifier(i.name)
    return _m(rf"{x} \leftarrow {x} + \Delta t \cdot {identifier(i.name, dot=True)}")


def superposition(s: ir.Superposition) -> str:
    terms = " + ".join(rf"{identifier(t.activation)} \cdot {identifier(t.target)}" for t in s.terms) or "0"
    if s.range is not None and s.terms:
        lo, hi = (number(v)[0] for v in s.range)
        terms = rf"\operatorname{{clamp}}\left({terms}, {lo}, {hi}\right)"
    return _m(f"{identifier(s.actuator)} = {terms}")
