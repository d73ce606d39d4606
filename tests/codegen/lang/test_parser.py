"""The parser: positions, the shapes it builds, and fuzzing (random text never raises)."""

import string

from hypothesis import given, settings
from hypothesis import strategies as st

from codegen.check import check_document
from codegen.lang import ast
from codegen.lang.parser import MAX_DEPTH, parse
from tests.codegen.models import base, with_code


def body(code):
    result = parse(code)
    assert result.diagnostics == (), result.diagnostics
    return result.program.body


def test_precedence_and_positions():
    (stmt,) = body("x = 1 + 2 * -y < 3 || !b && c;")
    assert isinstance(stmt, ast.Assign)
    top = stmt.value
    assert isinstance(top, ast.Binary) and top.op == "||"
    assert isinstance(top.left, ast.Binary) and top.left.op == "<"
    assert top.left.left.op == "+" and top.left.left.right.op == "*"
    assert isinstance(top.right, ast.Binary) and top.right.op == "&&"
    assert (stmt.line, stmt.column) == (1, 1)


def test_derivative_ternary_and_mates():
    d, t = body("a' = (-a + f) / G;\nt = c ? mates.x[0] : count(mates.x);")
    assert isinstance(d, ast.Derivative) and d.target.name == "a"
    assert isinstance(t.value, ast.Conditional)
    assert isinstance(t.value.then, ast.Index) and isinstance(t.value.then.base, ast.Mates)
    assert t.line == 2


def test_declarations_loops_and_keywords_as_names_where_unambiguous():
    stmts = body(
        "static int mode = 0; float[3][2] m; for (int i = 0; i <= 2; i += 1) { continue; }"
        " while (k < 3) bound(8) { break; } bound = 1; floaty = 2;"
    )
    decl, arr, loop, wl, assign_bound, assign_floaty = stmts
    assert decl.static and decl.base == "int" and decl.name == "mode"
    assert arr.dims == (3, 2)
    assert isinstance(loop, ast.For) and loop.step_op == "+=" and isinstance(loop.body, ast.Block)
    assert isinstance(wl, ast.While) and wl.bound.value == 8
    assert assign_bound.target.name == "bound" and assign_floaty.target.name == "floaty"


def test_dangling_else_binds_to_the_nearest_if():
    (outer,) = body("if (a) if (b) x = 1; else x = 2;")
    assert outer.otherwise is None and outer.then.otherwise is not None


def test_comments_are_ignored():
    assert len(body("// one\nx = 1; /* two\n three */ y = 2;")) == 2


def test_syntax_error_is_positioned():
    (d,) = parse("x = 1;\ny = (2;").diagnostics
    assert d.code == "E100" and d.line == 2 and d.column is not None


def test_missing_semicolon_says_so():
    (d,) = parse("x = 1").diagnostics
    assert "';'" in d.message


def test_deep_nesting_is_a_diagnostic():
    (d,) = parse("x = " + "!" * (MAX_DEPTH + 5) + "y;").diagnostics
    assert d.code == "E101"


def test_huge_code_is_a_diagnostic_without_parsing():
    (d,) = parse("x = 1;" * 2_000_000).diagnostics
    assert d.code == "E102" and "12,000,000" in d.message


_TOKENS = [
    "x",
    "y",
    "a",
    "1",
    "2.5",
    "1e3",
    "+",
    "-",
    "*",
    "/",
    "%",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ";",
    "=",
    "+=",
    "'",
    "?",
    ":",
    "<",
    "<=",
    "==",
    "!=",
    "&&",
    "||",
    "!",
    ",",
    ".",
    "if",
    "else",
    "for",
    "while",
    "bound",
    "break",
    "continue",
    "static",
    "int",
    "float",
    "bool",
    "true",
    "false",
    "mates",
    "sin",
    "\n",
    " ",
]


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet=string.printable, max_size=200))
def test_random_text_never_raises(text):
    result = parse(text)
    if result.program is None:
        assert result.diagnostics and all(d.code.startswith("E1") for d in result.diagnostics)


@settings(max_examples=400, deadline=None)
@given(st.lists(st.sampled_from(_TOKENS), max_size=60))
def test_random_token_soup_never_raises(tokens):
    text = " ".join(tokens)
    result = parse(text)
    assert (result.program is None) == bool(result.diagnostics)
    for d in result.diagnostics:
        assert d.code.startswith("E1")
        assert d.line is None or d.line >= 1


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(_TOKENS), max_size=40))
def test_random_code_in_a_model_never_raises(tokens):
    doc = base()
    with_code("filt", " ".join(tokens))(doc)
    result = check_document(doc)
    assert all(d.code for d in result.diagnostics)
    assert isinstance(result.to_json()["ok"], bool)
