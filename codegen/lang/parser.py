"""Parsing processor bodies into syntax trees, with positioned diagnostics.

The grammar is grammar.lark (lark, LALR); its tree is built by callbacks during the parse, so no
pass over lark's own tree is needed. Well-formed code is read by descent.py, which builds the
same trees faster. Trees are not kept: the checker keeps what it makes of them (checker.py).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any, TypeVar, cast

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from codegen.diagnostics import Diagnostic, error
from codegen.lang import ast, descent
from codegen.lang.ast import MAX_DEPTH

MAX_CODE_CHARS = 65536

_TOKEN_TEXT = {
    "SEMICOLON": "';'",
    "LPAR": "'('",
    "RPAR": "')'",
    "LBRACE": "'{'",
    "RBRACE": "'}'",
    "LSQB": "'['",
    "RSQB": "']'",
    "COMMA": "','",
    "COLON": "':'",
    "QMARK": "'?'",
    "DOT": "'.'",
    "EQUAL": "'='",
    "QUOTE": '"\'"',
    "NAME": "a name",
    "INT": "a number",
    "FLOAT": "a number",
    "ASSIGN_OP": "'=' or a compound assignment",
    "T_FLOAT": "'float'",
    "T_INT": "'int'",
    "T_BOOL": "'bool'",
    "$END": "the end of the code",
    "UNARY_OP": "'-'",
    "MATES": "'mates'",
    "TRUE": "'true'",
    "FALSE": "'false'",
}


class _TooDeep(Exception):
    def __init__(self, node: ast.Node):
        self.node = node


def _pos(item: Token | ast.Node) -> dict[str, Any]:
    """Where a token or a node starts, as the keyword arguments of a node."""
    return {"line": item.line, "column": item.column}


def _nested(node: N, *children: object) -> N:
    """Sets the depth of a node over its child nodes (None and tokens are no nodes) and bounds it."""
    node.depth = 1 + max((c.depth for c in children if isinstance(c, ast.Node)), default=0)
    if node.depth > MAX_DEPTH:
        raise _TooDeep(node)
    return node


N = TypeVar("N", bound=ast.Node)
_ForInit = tuple[bool, Token, ast.Node]  # declares the variable, its name, its start
_ForStep = tuple[Token, str, ast.Node | None]  # the variable, the operator, the step (+=, -=)


@v_args(inline=True)
class _Builder(Transformer[Token, ast.Node]):
    """Lark callbacks: each rule alias of grammar.lark becomes one syntax tree node."""

    # expressions
    def float_lit(self, token: Token) -> ast.Number:
        return ast.Number(float(token), str(token), **_pos(token))

    def int_lit(self, token: Token) -> ast.Number:
        return ast.Number(int(token), str(token), **_pos(token))

    def true_lit(self, token: Token) -> ast.Bool:
        return ast.Bool(True, **_pos(token))

    def false_lit(self, token: Token) -> ast.Bool:
        return ast.Bool(False, **_pos(token))

    def name(self, token: Token) -> ast.Name:
        return ast.Name(str(token), **_pos(token))

    def mates(self, keyword: Token, name: Token) -> ast.Mates:
        return ast.Mates(str(name), **_pos(keyword))

    def index(self, base: ast.Node, index: ast.Node) -> ast.Index:
        return _nested(ast.Index(base, index, **_pos(base)), base, index)

    def call(self, func: Token, *args: ast.Node | None) -> ast.Call:
        present = [a for a in args if a is not None]  # `f()` leaves one placeholder
        return _nested(ast.Call(str(func), present, **_pos(func)), *present)

    def unop(self, op: Token, operand: ast.Node) -> ast.Unary:
        return _nested(ast.Unary(str(op), operand, **_pos(op)), operand)

    def binop(self, left: ast.Node, op: Token, right: ast.Node) -> ast.Binary:
        return _nested(ast.Binary(str(op), left, right, **_pos(left)), left, right)

    def cond(self, cond: ast.Node, then: ast.Node, otherwise: ast.Node) -> ast.Conditional:
        return _nested(ast.Conditional(cond, then, otherwise, **_pos(cond)), cond, then, otherwise)

    # statements
    def basetype(self, token: Token) -> Token:
        return token

    def dims(self, *sizes: Token) -> tuple[int, ...]:
        return tuple(int(t) for t in sizes)

    def decl(
        self, static: Token | None, base: Token, dims: tuple[int, ...], name: Token, init: ast.Node | None
    ) -> ast.Decl:
        node = ast.Decl(static is not None, str(base), dims, str(name), init, **_pos(static or base))
        return _nested(node, init)

    def lvalue(self, name: Token, *indices: ast.Node) -> ast.LValue:
        return _nested(ast.LValue(str(name), list(indices), **_pos(name)), *indices)

    def assign(self, target: ast.LValue, op: Token, value: ast.Node) -> ast.Assign:
        return _nested(ast.Assign(target, str(op), value, **_pos(target)), target, value)

    def deriv(self, target: ast.LValue, value: ast.Node) -> ast.Derivative:
        return _nested(ast.Derivative(target, value, **_pos(target)), target, value)

    def if_then(self, cond: ast.Node, then: ast.Node) -> ast.If:
        return _nested(ast.If(cond, then, None, **_pos(cond)), cond, then)

    def if_else(self, cond: ast.Node, then: ast.Node, otherwise: ast.Node) -> ast.If:
        return _nested(ast.If(cond, then, otherwise, **_pos(cond)), cond, then, otherwise)

    def for_init(self, base: Token | None, name: Token, start: ast.Node) -> _ForInit:
        return (base is not None, name, start)

    def step_incdec(self, name: Token, op: Token) -> _ForStep:
        return (name, str(op), None)

    def step_by(self, name: Token, op: Token, step: ast.Node) -> _ForStep:
        return (name, str(op), step)

    def for_stmt(self, init: _ForInit, cond: ast.Node, step: _ForStep, body: ast.Node) -> ast.For:
        (declares, var, start), (step_var, step_op, step_by) = init, step
        node = ast.For(declares, str(var), start, cond, str(step_var), step_op, step_by, body, **_pos(var))
        return _nested(node, start, cond, step_by, body)

    def while_bounded(self, cond: ast.Node, keyword: Token, bound: ast.Node, body: ast.Node) -> ast.While:
        return _nested(ast.While(cond, bound, body, **_pos(cond)), cond, bound, body)

    def while_unbounded(self, cond: ast.Node, body: ast.Node) -> ast.While:
        return _nested(ast.While(cond, None, body, **_pos(cond)), cond, body)

    def break_stmt(self, keyword: Token) -> ast.Break:
        return ast.Break(**_pos(keyword))

    def continue_stmt(self, keyword: Token) -> ast.Continue:
        return ast.Continue(**_pos(keyword))

    def block(self, *stmts: ast.Node) -> ast.Block:
        line, column = (stmts[0].line, stmts[0].column) if stmts else (0, 0)
        return _nested(ast.Block(list(stmts), line=line, column=column), *stmts)

    def empty(self) -> ast.Block:
        return ast.Block([], line=0, column=0)

    def program(self, *stmts: ast.Node) -> ast.Program:
        return ast.Program(list(stmts), line=1, column=1)


@cache
def _grammar_parser() -> Lark:
    """Lark's LALR parser of grammar.lark, built on first use: building it takes about as long as
    reading a few hundred bodies, and well-formed code never needs it."""
    grammar = (Path(__file__).parent / "grammar.lark").read_text()
    return Lark(grammar, parser="lalr", lexer="contextual", transformer=_Builder(), maybe_placeholders=True)


@dataclass(frozen=True, slots=True)
class ParseResult:
    program: ast.Program | None
    diagnostics: tuple[Diagnostic, ...]


def _expected(exc: UnexpectedToken | UnexpectedEOF) -> str:
    if "SEMICOLON" in (exc.expected or ()):
        # After a complete expression the parser would take any operator too; ';' is what was forgotten.
        return "; expected ';' or an operator"
    names = sorted({_TOKEN_TEXT.get(t, f"'{t.lower()}'" if t.isalpha() else t) for t in exc.expected or ()})
    if not names:
        return ""
    if len(names) > 6:
        names = [*names[:6], "..."]
    return "; expected " + ", ".join(names)


def _syntax_error(exc: UnexpectedInput) -> Diagnostic:
    if (isinstance(exc, UnexpectedToken) and exc.token.type == "$END") or isinstance(exc, UnexpectedEOF):
        message = "unexpected end of code" + _expected(exc)
    elif isinstance(exc, UnexpectedToken):
        message = f"unexpected {exc.token.value!r}" + _expected(exc)
    elif isinstance(exc, UnexpectedCharacters):
        message = f"unexpected character {exc.char!r}"
    else:
        message = "syntax error"
    line = getattr(exc, "line", None)
    column = getattr(exc, "column", None)
    return error(
        "E100",
        message,
        line=line if isinstance(line, int) and line > 0 else None,
        column=column if isinstance(column, int) and column > 0 else None,
    )


def parse(code: str) -> ParseResult:
    """Parses one processor body; never raises: problems come back as positioned diagnostics.

    Well-formed code takes the recursive-descent reader (descent.py), several times faster than
    lark; whatever it declines goes to lark, so every diagnostic comes from the grammar.
    """
    if len(code) > MAX_CODE_CHARS:
        return ParseResult(
            None,
            (error("E102", f"the code is {len(code):,} characters long; the limit is {MAX_CODE_CHARS:,}"),),
        )
    program = descent.read(code)
    if program is not None:
        return ParseResult(program, ())
    return parse_by_grammar(code)


def parse_by_grammar(code: str) -> ParseResult:
    """Parses with lark from grammar.lark: the reference reader, and the one that explains errors."""
    try:
        # The callbacks build the tree: what lark returns is the Program of `_Builder.program`.
        return ParseResult(cast(ast.Program, _grammar_parser().parse(code)), ())
    except _TooDeep as exc:
        return ParseResult(
            None,
            (
                error(
                    "E101",
                    f"the code is nested more than {MAX_DEPTH} levels deep; split it into local variables",
                    line=exc.node.line,
                    column=exc.node.column,
                ),
            ),
        )
    except UnexpectedInput as exc:
        return ParseResult(None, (_syntax_error(exc),))
