"""Parsing processor bodies into syntax trees (lark, LALR), with positioned diagnostics.

The tree is built by callbacks during the parse, so no pass over lark's own tree is needed;
parses are cached by code text, so a re-check after one edit parses one body again.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from codegen.diagnostics import Diagnostic, error
from codegen.lang import ast

MAX_CODE_CHARS = 65536
MAX_DEPTH = 150  # nesting of expressions and statements; later passes recurse over the tree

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


def _pos(item) -> dict:
    if isinstance(item, Token):
        return {"line": item.line, "column": item.column}
    return {"line": item.line, "column": item.column}


class _Builder(Transformer):
    """Lark callbacks: each rule alias of grammar.lark becomes one syntax tree node."""

    def _node(self, node, *children):
        node.depth = 1 + max((c.depth for c in children if isinstance(c, ast.Node)), default=0)
        if node.depth > MAX_DEPTH:
            raise _TooDeep(node)
        return node

    # expressions
    def float_lit(self, c):
        return ast.Number(float(c[0]), str(c[0]), **_pos(c[0]))

    def int_lit(self, c):
        return ast.Number(int(c[0]), str(c[0]), **_pos(c[0]))

    def true_lit(self, c):
        return ast.Bool(True, **_pos(c[0]))

    def false_lit(self, c):
        return ast.Bool(False, **_pos(c[0]))

    def name(self, c):
        return ast.Name(str(c[0]), **_pos(c[0]))

    def mates(self, c):
        return ast.Mates(str(c[1]), **_pos(c[0]))

    def index(self, c):
        return self._node(ast.Index(c[0], c[1], **_pos(c[0])), c[0], c[1])

    def call(self, c):
        args = [a for a in c[1:] if a is not None]
        return self._node(ast.Call(str(c[0]), args, **_pos(c[0])), *args)

    def unop(self, c):
        return self._node(ast.Unary(str(c[0]), c[1], **_pos(c[0])), c[1])

    def binop(self, c):
        return self._node(ast.Binary(str(c[1]), c[0], c[2], **_pos(c[0])), c[0], c[2])

    def cond(self, c):
        return self._node(ast.Conditional(c[0], c[1], c[2], **_pos(c[0])), *c)

    # statements
    def basetype(self, c):
        return c[0]

    def dims(self, c):
        return tuple(int(t) for t in c)

    def decl(self, c):
        static = isinstance(c[0], Token) and c[0].type == "STATIC"
        rest = c[1:] if static else c
        base, dims, name = rest[0], rest[1], rest[2]
        init = rest[3] if len(rest) > 3 else None
        node = ast.Decl(static, str(base), dims, str(name), init, **_pos(c[0]))
        return self._node(node, init)

    def lvalue(self, c):
        return self._node(ast.LValue(str(c[0]), list(c[1:]), **_pos(c[0])), *c[1:])

    def assign(self, c):
        return self._node(ast.Assign(c[0], str(c[1]), c[2], **_pos(c[0])), c[0], c[2])

    def deriv(self, c):
        return self._node(ast.Derivative(c[0], c[1], **_pos(c[0])), c[0], c[1])

    def if_then(self, c):
        return self._node(ast.If(c[0], c[1], None, **_pos(c[0])), c[0], c[1])

    def if_else(self, c):
        return self._node(ast.If(c[0], c[1], c[2], **_pos(c[0])), *c)

    def for_init(self, c):
        declares = len(c) == 3
        name, start = (c[1], c[2]) if declares else (c[0], c[1])
        return (declares, name, start)

    def step_incdec(self, c):
        return (c[0], str(c[1]), None)

    def step_by(self, c):
        return (c[0], str(c[1]), c[2])

    def for_stmt(self, c):
        (declares, var, start), cond, (step_var, step_op, step), body = c
        node = ast.For(declares, str(var), start, cond, str(step_var), step_op, step, body, **_pos(var))
        return self._node(node, start, cond, step, body)

    def while_bounded(self, c):
        return self._node(ast.While(c[0], c[2], c[3], **_pos(c[0])), c[0], c[2], c[3])

    def while_unbounded(self, c):
        return self._node(ast.While(c[0], None, c[1], **_pos(c[0])), c[0], c[1])

    def break_stmt(self, c):
        return ast.Break(**_pos(c[0]))

    def continue_stmt(self, c):
        return ast.Continue(**_pos(c[0]))

    def block(self, c):
        line, column = (c[0].line, c[0].column) if c else (0, 0)
        return self._node(ast.Block(list(c), line=line, column=column), *c)

    def empty(self, c):
        return ast.Block([], line=0, column=0)

    def program(self, c):
        return ast.Program(list(c), line=1, column=1)


_GRAMMAR = (Path(__file__).parent / "grammar.lark").read_text()
_PARSER = Lark(_GRAMMAR, parser="lalr", lexer="contextual", transformer=_Builder(), maybe_placeholders=True)


@dataclass(frozen=True, slots=True)
class ParseResult:
    program: ast.Program | None
    diagnostics: tuple[Diagnostic, ...]


def _expected(exc: UnexpectedInput) -> str:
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


@lru_cache(maxsize=20000)
def parse(code: str) -> ParseResult:
    """Parses one processor body; never raises: problems come back as positioned diagnostics."""
    if len(code) > MAX_CODE_CHARS:
        return ParseResult(
            None,
            (error("E102", f"the code is {len(code):,} characters long; the limit is {MAX_CODE_CHARS:,}"),),
        )
    try:
        return ParseResult(_PARSER.parse(code), ())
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
