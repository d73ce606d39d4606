"""Processor bodies as MathML (browsers render it natively, no script needed), printed from the IR.

Derivatives are dotted variables, division a fraction, sqrt a radical, abs bars, a ternary a
piecewise brace; `a_keep` reads as a with subscript keep and `phi` as the Greek letter.
Every text that reaches the markup goes through `escape`.
"""

from __future__ import annotations

import math as libm

from markupsafe import Markup, escape

from codegen import ir
from codegen.ir import RefKind

GREEK = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε", "zeta": "ζ", "eta": "η",
    "theta": "θ", "iota": "ι", "kappa": "κ", "lambda": "λ", "mu": "μ", "nu": "ν", "xi": "ξ",
    "rho": "ρ", "sigma": "σ", "tau": "τ", "upsilon": "υ", "phi": "φ", "chi": "χ", "psi": "ψ",
    "omega": "ω",
}  # fmt: skip
CONSTANTS = {
    "PI": "<mi>π</mi>",
    "E": '<mi mathvariant="normal">e</mi>',
    "INF": "<mi>∞</mi>",
    "CYCLE": '<mrow><mi mathvariant="normal">Δ</mi><mi>t</mi></mrow>',
    "TEAM_SIZE": "<msub><mi>N</mi><mtext>team</mtext></msub>",
}
# (symbol, precedence); higher binds tighter. Division is a fraction and needs no precedence.
BINARY = {
    "or": ("∨", 1),
    "and": ("∧", 2),
    "eq": ("=", 3),
    "ne": ("≠", 3),
    "lt": ("&lt;", 4),
    "le": ("≤", 4),
    "gt": ("&gt;", 4),
    "ge": ("≥", 4),
    "add": ("+", 5),
    "sub": ("−", 5),
    "mul": ("⋅", 6),
    "mod": ("mod", 6),
}
UNARY_PREC = 7
ATOM = 9
BRACKETS = {"abs": ("|", "|"), "floor": ("⌊", "⌋"), "ceil": ("⌈", "⌉")}


def _mi(text: str) -> str:
    return f"<mi>{escape(text)}</mi>"


def _paren(markup: str) -> str:
    return f"<mrow><mo>(</mo>{markup}<mo>)</mo></mrow>"


def name_parts(name: str) -> tuple[str, str | None]:
    """`"a_keep"` -> ("<mi>a</mi>", "keep"); `"phi"` -> φ; `"home_dist"` stays one identifier."""
    base, _, sub = name.partition("_")
    if base in GREEK:
        return f"<mi>{GREEK[base]}</mi>", sub or None
    if len(base) == 1 and sub:
        return _mi(base), sub
    return _mi(name), None


def identifier(name: str, indices: list[str] | tuple[str, ...] = (), *, dot: bool = False) -> str:
    """A variable with its subscripts (name suffix, then indices), dotted for a derivative."""
    head, sub = name_parts(name)
    if dot:
        single = sub is not None or name in GREEK or len(name) == 1
        head = (
            f'<mover accent="true">{head}<mo>˙</mo></mover>' if single else f"<msup>{head}<mo>′</mo></msup>"
        )
    subs = ([_mi(sub)] if sub else []) + list(indices)
    if not subs:
        return head
    return f"<msub>{head}<mrow>{'<mo>,</mo>'.join(subs)}</mrow></msub>"


def number(value: int | float | bool) -> tuple[str, int]:
    if isinstance(value, bool):
        return f"<mi>{'true' if value else 'false'}</mi>", ATOM
    if isinstance(value, float):
        if libm.isnan(value):
            return "<mi>NaN</mi>", ATOM
        if libm.isinf(value):
            return ("<mi>∞</mi>", ATOM) if value > 0 else ("<mrow><mo>−</mo><mi>∞</mi></mrow>", UNARY_PREC)
        text = str(int(value)) if value.is_integer() and abs(value) < 1e15 else repr(value)
    else:
        text = str(value)
    if text.startswith("-"):
        return f"<mrow><mo>−</mo><mn>{escape(text[1:])}</mn></mrow>", UNARY_PREC
    return f"<mn>{escape(text)}</mn>", ATOM


def mates(state: str) -> str:
    return f"<mrow><mi>mates</mi><mo>.</mo>{identifier(state)}</mrow>"


def expr(e: ir.Expr) -> tuple[str, int]:
    """The MathML of an expression and its precedence (for parenthesizing by the caller)."""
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
        return (
            f"<msub>{_paren(inner) if prec < ATOM else inner}<mrow>{'<mo>,</mo>'.join(indices)}</mrow></msub>",
            ATOM,
        )
    if isinstance(e, ir.Convert):
        return expr(e.operand)  # conversions are exact or defined in the language docs: not shown
    if isinstance(e, ir.Unary):
        inner, prec = expr(e.operand)
        if prec < UNARY_PREC:
            inner = _paren(inner)
        return f"<mrow><mo>{'−' if e.op == 'neg' else '¬'}</mo>{inner}</mrow>", UNARY_PREC
    if isinstance(e, ir.Binary):
        return _binary(e)
    if isinstance(e, ir.Call):
        return _call(e)
    if isinstance(e, ir.Select):
        return _piecewise(e), 0
    if isinstance(e, ir.MatesCount):
        return f"<mrow><mo>|</mo>{mates(e.state)}<mo>|</mo></mrow>", ATOM
    if isinstance(e, ir.MatesReduce):
        return f"<mrow><mi>{escape(e.op)}</mi><mo>&#x2061;</mo>{_paren(mates(e.state))}</mrow>", ATOM
    if isinstance(e, ir.MatesIndex):
        return f"<msub>{_paren(mates(e.state))}{expr(e.index)[0]}</msub>", ATOM
    raise TypeError(f"no MathML for {type(e).__name__}")


def _binary(e: ir.Binary) -> tuple[str, int]:
    left, lp = expr(e.left)
    right, rp = expr(e.right)
    if e.op == "div":
        frac = f"<mfrac><mrow>{left}</mrow><mrow>{right}</mrow></mfrac>"
        if e.type.base == "int":  # integer division truncates toward zero
            return f"<mrow><mi>trunc</mi><mo>&#x2061;</mo>{_paren(frac)}</mrow>", ATOM
        return frac, ATOM - 1
    symbol, prec = BINARY[e.op]
    # Left-associative: the right operand needs parentheses at equal precedence unless the operator
    # is associative (+, ⋅); comparisons never chain.
    if lp < prec or (lp == prec and prec in (3, 4)):
        left = _paren(left)
    associative = e.op in ("add", "mul", "and", "or")
    negated = rp == UNARY_PREC and prec >= 5  # a ⋅ (−2.5), a + (−b)
    if rp < prec or (rp == prec and not associative) or negated:
        right = _paren(right)
    return f"<mrow>{left}<mo>{symbol}</mo>{right}</mrow>", prec


def _call(e: ir.Call) -> tuple[str, int]:
    args = [expr(a) for a in e.args]
    if not e.extension:
        if e.func == "sqrt":
            return f"<msqrt>{args[0][0]}</msqrt>", ATOM
        if e.func in BRACKETS:
            left, right = BRACKETS[e.func]
            return f"<mrow><mo>{left}</mo>{args[0][0]}<mo>{right}</mo></mrow>", ATOM
        if e.func == "pow":
            base, bp = args[0]
            return f"<msup>{base if bp >= ATOM else _paren(base)}<mrow>{args[1][0]}</mrow></msup>", ATOM
        if e.func == "exp":
            return f'<msup><mi mathvariant="normal">e</mi><mrow>{args[0][0]}</mrow></msup>', ATOM
    inner = "<mo>,</mo>".join(a for a, _ in args)
    return f"<mrow><mi>{escape(e.func)}</mi><mo>&#x2061;</mo>{_paren(inner)}</mrow>", ATOM


def _piecewise(select: ir.Select) -> str:
    rows = []
    e: ir.Expr = select
    while isinstance(e, ir.Select):
        rows.append((expr(e.then)[0], "<mtext>if&#xA0;</mtext>" + expr(e.cond)[0]))
        e = e.otherwise
    rows.append((expr(e)[0], "<mtext>otherwise</mtext>"))
    table = "".join(f"<mtr><mtd>{v}</mtd><mtd>{c}</mtd></mtr>" for v, c in rows)
    return f'<mrow><mo>{{</mo><mtable columnalign="left left">{table}</mtable></mrow>'


def target(t: ir.Target) -> str:
    indices = [expr(i)[0] for i in t.indices]
    return identifier(t.name, indices, dot=t.derivative)


def _math(markup: str, display: bool = True) -> str:
    mode = ' display="block"' if display else ""
    return f'<math xmlns="http://www.w3.org/1998/Math/MathML"{mode}>{markup}</math>'


def math(markup: str, display: bool = True) -> Markup:
    return Markup(_math(markup, display))


def equation(left: str, right: str, relation: str = "=") -> Markup:
    return math(f"<mrow>{left}<mo>{relation}</mo>{right}</mrow>")


def body(stmts: tuple[ir.Stmt, ...]) -> Markup:
    """A processor body as an HTML list: one block equation per assignment, control flow in words."""
    return Markup(_body(stmts))


# Plain strings from here on (Markup.format is slow on a 1,000-processor model): every text
# from the IR is a number or goes through escape() on its way in.
def _body(stmts: tuple[ir.Stmt, ...]) -> str:
    return '<ol class="eqs">' + "".join(_stmt(s) for s in stmts) + "</ol>" if stmts else ""


def _kw(word: str) -> str:
    return f'<span class="kw">{word}</span> '


def _stmt(s: ir.Stmt) -> str:
    line = int(s.line)
    item = f'<li data-line="{line}"><span class="ln" title="line {line} of the code">{line}</span>'
    if isinstance(s, ir.Assign):
        return f"{item}{_math(f'<mrow>{target(s.target)}<mo>=</mo>{expr(s.value)[0]}</mrow>')}</li>"
    if isinstance(s, ir.Local):
        value = expr(s.init)[0] if s.init is not None else number(False if s.type.base == "bool" else 0)[0]
        eq = _math(f"<mrow>{identifier(s.name)}<mo>=</mo>{value}</mrow>")
        return f'{item}{eq}<span class="note">local {escape(str(s.type))}</span></li>'
    if isinstance(s, ir.If):
        out = item + _kw("if") + _math(expr(s.cond)[0], display=False) + _body(s.then)
        otherwise = s.otherwise
        while len(otherwise) == 1 and isinstance(otherwise[0], ir.If):
            inner = otherwise[0]
            out += _kw("else if") + _math(expr(inner.cond)[0], display=False) + _body(inner.then)
            otherwise = inner.otherwise
        if otherwise:
            out += _kw("else") + _body(otherwise)
        return out + "</li>"
    if isinstance(s, ir.For):
        cmp = "≤" if s.inclusive else "&lt;"
        var = f"<mi>{escape(s.var)}</mi>"
        head = f"<mrow>{var}<mo>=</mo>{number(s.start)[0]}<mo>;</mo>"
        head += f"{var}<mo>{cmp}</mo>{number(s.stop)[0]}<mo>;</mo>{var}<mo>+=</mo>{number(s.step)[0]}</mrow>"
        note = f'<span class="note">{int(s.trips)} iterations</span>'
        return item + _kw("for") + _math(head, display=False) + note + _body(s.body) + "</li>"
    if isinstance(s, ir.While):
        note = f'<span class="note">at most {int(s.bound)} iterations</span>'
        return item + _kw("while") + _math(expr(s.cond)[0], display=False) + note + _body(s.body) + "</li>"
    if isinstance(s, ir.Break):
        return item + '<span class="kw">break</span></li>'
    if isinstance(s, ir.Continue):
        return item + '<span class="kw">continue</span></li>'
    raise TypeError(f"no MathML for {type(s).__name__}")


def euler_step(i: ir.Integration) -> Markup:
    """The difference equation a derivative was lowered to: x ← x + Δt ⋅ ẋ (explicit Euler)."""
    x = identifier(i.name)
    step = f"<mrow>{x}<mo>+</mo>{CONSTANTS['CYCLE']}<mo>⋅</mo>{identifier(i.name, dot=True)}</mrow>"
    return equation(x, step, "←")


def superposition(s: ir.Superposition) -> Markup:
    """u = a_1 ⋅ u_1 + a_2 ⋅ u_2 + ..., clamped to the actuator's range."""
    terms = "<mo>+</mo>".join(
        f"<mrow>{identifier(t.activation)}<mo>⋅</mo>{identifier(t.target)}</mrow>" for t in s.terms
    )
    total = f"<mrow>{terms}</mrow>" if s.terms else "<mn>0</mn>"
    if s.range is not None and s.terms:
        lo, hi = (number(v)[0] for v in s.range)
        total = (
            f"<mrow><mi>clamp</mi><mo>&#x2061;</mo>{_paren(f'{total}<mo>,</mo>{lo}<mo>,</mo>{hi}')}</mrow>"
        )
    return equation(identifier(s.actuator), total)
