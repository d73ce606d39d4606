"""Recursive-descent reading of well-formed processor bodies: the fast path of `parser.parse`.

It builds the trees that grammar.lark and the lark callbacks build, with the same positions
and depths, and declines (returns None) whatever it is not sure of: a syntax error, a keyword
where lark's contextual lexer might read a name, nesting near the depth limit. Lark then parses
that code and reports, so every diagnostic comes from the grammar. tests/codegen/lang/test_descent.py
holds the two readers to the same trees.
"""

from __future__ import annotations

import re
from bisect import bisect_right
from operator import itemgetter
from typing import TypeVar, cast

from codegen.lang import ast

_MAX_NESTING = 48  # recursion of this reader (parentheses, unary operators, ?:, statements)

# One match per token: what grammar.lark ignores (WS, then COMMENT and BLOCK_COMMENT each with
# the WS after it), then the token: a name or keyword, an operator, a number (FLOAT before INT,
# as lark orders them), the end, or a character that starts no token (the reader declines there).
_TOKEN = re.compile(
    r"[ \t\f\r\n]*(?:(?://[^\n]*|/\*[\s\S]*?\*/)[ \t\f\r\n]*)*"
    r"([A-Za-z_][A-Za-z0-9_]*"
    r"|[-+*/%=!<>]=|[(){}\[\];,*/%<>=!?:']|\+\+?|--?|&&|\|\|"
    r"|(?:\d+\.\d*|\.\d+)(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+|\d+|\."
    r"|\Z|[\s\S])"
)
_NEWLINE = re.compile("\n")  # lark counts lines by "\n" alone

# Words that grammar.lark spells as string terminals; lark reads them as NAME where its parser
# state takes no such keyword, so where that could matter this reader declines.
_TYPES = frozenset(("float", "int", "bool"))
_VALUES = frozenset(("true", "false", "mates"))
_KEYWORDS = _TYPES | _VALUES | {"if", "else", "for", "while", "bound", "break", "continue", "static"}
# Keywords read as plain names at the start of an operand: `float(k)` is the conversion.
_OPERAND_NAMES = _TYPES
_OPERATORS = frozenset(["++", "--", "&&", "||", *(c + "=" for c in "+-*/%=!<>"), *"-+*/%<>=!?:;,.(){}[]'"])
# The kind of a token that is its own kind: operators and keywords.
_SPELLED = {t: t for t in _OPERATORS | _KEYWORDS}


def _kind(text: str) -> str:
    """The kind of a token that is not spelled out: NAME, INT, FLOAT, END or BAD."""
    first = text[:1]
    if not first:
        return "END"
    if first.isascii() and (first.isalpha() or first == "_"):
        return "NAME"
    if first == "." or first.isdecimal():  # \d is a Unicode decimal digit, in lark too
        return "INT" if text.isdecimal() else "FLOAT"
    return "BAD"


_ASSIGN_OPS = frozenset(("=", "+=", "-=", "*=", "/=", "%="))
_STEP_OPS = frozenset(("+=", "-="))
# Binary operators by precedence, loosest first, as the ?or_expr .. ?mul_expr rules nest them.
_PRECEDENCE = {
    "||": 1,
    "&&": 2,
    "==": 3,
    "!=": 3,
    "<": 4,
    "<=": 4,
    ">": 4,
    ">=": 4,
    "+": 5,
    "-": 5,
    "*": 6,
    "/": 6,
    "%": 6,
}


N = TypeVar("N", bound=ast.Node)


class _Declined(Exception):
    """The code is not plainly well-formed; lark reads it and says what is wrong."""


def read(code: str) -> ast.Program | None:
    """The syntax tree of a well-formed processor body, or None to leave the code to lark."""
    try:
        return _Reader(code).program()
    except (_Declined, RecursionError):
        return None


def _nested(node: N, depth: int) -> N:
    """Sets the depth of a node from the deepest of its children; lark reports what is too deep."""
    if depth >= ast.MAX_DEPTH:
        raise _Declined
    node.depth = depth + 1
    return node


class _Reader:
    """One body's tokens and a cursor over them; each method reads one rule of grammar.lark."""

    def __init__(self, code: str):
        # The matches are kept, not their offsets: only the tokens that start a node need one.
        self.code = code
        self.matches = list(_TOKEN.finditer(code))
        self.texts = list(map(itemgetter(1), self.matches))
        self.kinds = [_SPELLED.get(text) or _kind(text) for text in self.texts]
        self.newlines = [m.start() for m in _NEWLINE.finditer(code)]
        self.i = 0
        self.nesting = 0

    # --- tokens ------------------------------------------------------------------------------

    def _expect(self, kind: str) -> int:
        """Consumes a token of this kind and returns its index; declines on any other."""
        i = self.i
        if self.kinds[i] != kind:
            raise _Declined
        self.i = i + 1
        return i

    def _at(self, i: int) -> tuple[int, int]:
        """The line and column of token i."""
        start = self.matches[i].start(1)
        line = bisect_right(self.newlines, start)
        return line + 1, start - (self.newlines[line - 1] if line else -1)

    def _name(self) -> int:
        return self._expect("NAME")

    def _split(self, i: int) -> str:
        """Splits `--` or `++` in an expression into two operators, as lark's contextual lexer reads
        them there (`a--b` is `a - -b`); the `i--` of a for loop stays one token."""
        op = self.kinds[i][0]
        self.kinds[i : i + 1] = [op, op]
        self.texts[i : i + 1] = [op, op]
        # The second operator's match: the token that starts one character later (the pattern
        # matches anywhere, the end too).
        second = cast(re.Match[str], _TOKEN.match(self.code, self.matches[i].start(1) + 1))
        self.matches.insert(i + 1, second)
        return op

    def _enter(self) -> None:
        self.nesting += 1
        if self.nesting > _MAX_NESTING:
            raise _Declined  # deep but maybe valid: lark parses without recursion

    # --- statements --------------------------------------------------------------------------

    def program(self) -> ast.Program:
        body = []
        while self.kinds[self.i] != "END":
            body.append(self.stmt())
        return ast.Program(body, line=1, column=1)

    def stmt(self) -> ast.Node:
        self._enter()
        kind = self.kinds[self.i]
        if kind == "NAME":
            node = self._assign_or_deriv()
        elif kind == "static" or kind in _TYPES:
            node = self._decl()
        elif kind == "if":
            node = self._if()
        elif kind == "{":
            node = self._block()
        elif kind == "for":
            node = self._for()
        elif kind == "while":
            node = self._while()
        elif kind == "break" or kind == "continue":
            i = self.i
            self.i += 1
            self._expect(";")
            cls = ast.Break if kind == "break" else ast.Continue
            line, column = self._at(i)
            node = cls(line=line, column=column)
        elif kind == ";":
            self.i += 1
            node = ast.Block([], line=0, column=0)
        else:
            raise _Declined
        self.nesting -= 1
        return node

    def _decl(self) -> ast.Decl:
        first = self.i
        static = self.kinds[first] == "static"
        if static:
            self.i += 1
        base = self.i
        if self.kinds[base] not in _TYPES:
            raise _Declined
        self.i += 1
        dims = []
        while self.kinds[self.i] == "[":
            self.i += 1
            dims.append(int(self.texts[self._expect("INT")]))
            self._expect("]")
        name = self._name()
        init = None
        if self.kinds[self.i] == "=":
            self.i += 1
            init = self.expr()
        self._expect(";")
        line, column = self._at(first)
        node = ast.Decl(
            static, self.texts[base], tuple(dims), self.texts[name], init, line=line, column=column
        )
        return _nested(node, init.depth if init is not None else 0)

    def _lvalue(self) -> ast.LValue:
        i = self._name()
        indices = []
        depth = 0
        while self.kinds[self.i] == "[":
            self.i += 1
            index = self.expr()
            self._expect("]")
            indices.append(index)
            depth = max(depth, index.depth)
        line, column = self._at(i)
        node = ast.LValue(self.texts[i], indices, line=line, column=column)
        return _nested(node, depth)

    def _assign_or_deriv(self) -> ast.Node:
        target = self._lvalue()
        op = self.kinds[self.i]
        self.i += 1
        node: ast.Assign | ast.Derivative
        if op in _ASSIGN_OPS:
            value = self.expr()
            node = ast.Assign(target, op, value, line=target.line, column=target.column)
        elif op == "'":
            self._expect("=")
            value = self.expr()
            node = ast.Derivative(target, value, line=target.line, column=target.column)
        else:
            raise _Declined
        self._expect(";")
        return _nested(node, max(target.depth, value.depth))

    def _condition(self) -> ast.Node:
        self._expect("(")
        cond = self.expr()
        self._expect(")")
        return cond

    def _if(self) -> ast.If:
        self.i += 1
        cond = self._condition()
        then = self.stmt()
        otherwise = None
        depth = max(cond.depth, then.depth)
        if self.kinds[self.i] == "else":  # the dangling else binds to the nearest if
            self.i += 1
            otherwise = self.stmt()
            depth = max(depth, otherwise.depth)
        return _nested(ast.If(cond, then, otherwise, line=cond.line, column=cond.column), depth)

    def _block(self) -> ast.Block:
        self.i += 1
        body = []
        while self.kinds[self.i] != "}":
            body.append(self.stmt())  # declines at the end of the code
        self.i += 1
        if not body:
            return ast.Block([], line=0, column=0)
        node = ast.Block(body, line=body[0].line, column=body[0].column)
        return _nested(node, max(s.depth for s in body))

    def _for(self) -> ast.For:
        self.i += 1
        self._expect("(")
        declares = self.kinds[self.i] in _TYPES
        if declares:
            self.i += 1
        var = self._name()
        self._expect("=")
        start = self.expr()
        self._expect(";")
        cond = self.expr()
        self._expect(";")
        step_var = self._name()
        step_op = self.kinds[self.i]
        self.i += 1
        step = None
        if step_op in _STEP_OPS:
            step = self.expr()
        elif step_op != "++" and step_op != "--":
            raise _Declined
        self._expect(")")
        body = self.stmt()
        line, column = self._at(var)
        node = ast.For(
            declares,
            self.texts[var],
            start,
            cond,
            self.texts[step_var],
            step_op,
            step,
            body,
            line=line,
            column=column,
        )
        depth = max(start.depth, cond.depth, body.depth, step.depth if step is not None else 0)
        return _nested(node, depth)

    def _while(self) -> ast.While:
        self.i += 1
        cond = self._condition()
        bound = None
        if self.kinds[self.i] == "bound":
            self.i += 1
            bound = self._condition()
        body = self.stmt()
        depth = max(cond.depth, body.depth, bound.depth if bound is not None else 0)
        return _nested(ast.While(cond, bound, body, line=cond.line, column=cond.column), depth)

    # --- expressions -------------------------------------------------------------------------

    def expr(self) -> ast.Node:
        """?expr / ?ternary: `c ? a : b` nests to the right."""
        self._enter()
        cond = self._binary(1)
        if self.kinds[self.i] == "?":
            self.i += 1
            then = self.expr()
            self._expect(":")
            otherwise = self.expr()
            node = ast.Conditional(cond, then, otherwise, line=cond.line, column=cond.column)
            cond = _nested(node, max(cond.depth, then.depth, otherwise.depth))
        self.nesting -= 1
        return cond

    def _binary(self, loosest: int) -> ast.Node:
        """The binary operators of precedence `loosest` and tighter, each level to the left."""
        left = self._unary()
        kinds = self.kinds
        while True:
            op = kinds[self.i]
            if op == "--" or op == "++":
                op = self._split(self.i)
            level = _PRECEDENCE.get(op, 0)
            if level < loosest:
                return left
            self.i += 1
            right = self._binary(level + 1)
            node = ast.Binary(op, left, right, line=left.line, column=left.column)
            left = _nested(node, max(left.depth, right.depth))

    def _unary(self) -> ast.Node:
        i = self.i
        op = self.kinds[i]
        if op == "--" or op == "++":
            op = self._split(i)
        if op == "-" or op == "!" or op == "+":
            self._enter()
            self.i = i + 1
            operand = self._unary()
            self.nesting -= 1
            line, column = self._at(i)
            unary = ast.Unary(op, operand, line=line, column=column)
            return _nested(unary, operand.depth)
        node = self._atom()
        while self.kinds[self.i] == "[":
            self.i += 1
            index = self.expr()
            self._expect("]")
            node = _nested(
                ast.Index(node, index, line=node.line, column=node.column), max(node.depth, index.depth)
            )
        return node

    def _atom(self) -> ast.Node:
        i = self.i
        kind = self.kinds[i]
        self.i = i + 1
        if kind == "(":
            node = self.expr()
            self._expect(")")
            return node
        if (kind == "NAME" or kind in _OPERAND_NAMES) and self.kinds[i + 1] == "(":
            return self._call(i)
        line, column = self._at(i)
        if kind == "NAME" or kind in _OPERAND_NAMES:
            return ast.Name(self.texts[i], line=line, column=column)
        if kind == "FLOAT":
            text = self.texts[i]
            return ast.Number(float(text), text, line=line, column=column)
        if kind == "INT":
            text = self.texts[i]
            return ast.Number(int(text), text, line=line, column=column)
        if kind == "true" or kind == "false":
            return ast.Bool(kind == "true", line=line, column=column)
        if kind == "mates":
            self._expect(".")
            return ast.Mates(self.texts[self._name()], line=line, column=column)
        raise _Declined

    def _call(self, func: int) -> ast.Call:
        self.i += 1  # the "("
        args = []
        if self.kinds[self.i] != ")":
            args.append(self.expr())
            while self.kinds[self.i] == ",":
                self.i += 1
                args.append(self.expr())
        self._expect(")")
        line, column = self._at(func)
        node = ast.Call(self.texts[func], args, line=line, column=column)
        return _nested(node, max((a.depth for a in args), default=0))
