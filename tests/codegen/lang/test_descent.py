"""The recursive-descent reader builds exactly the trees of the grammar, or declines to lark."""

import dataclasses

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from codegen.lang import ast, descent
from codegen.lang.parser import parse, parse_by_grammar
from codegen.model.synthetic import synthetic_model
from tests.codegen.lang.test_parser import _TOKENS
from tests.codegen.models import example


def shape(x):
    """A node as nested tuples with every field, its position and its depth (not compared by ==)."""
    if isinstance(x, list | tuple):
        return tuple(shape(i) for i in x)
    if isinstance(x, ast.Node):
        fields = tuple((f.name, shape(getattr(x, f.name))) for f in dataclasses.fields(x))
        return (type(x).__name__, *fields)
    return (type(x).__name__, x)


def same_as_grammar(code: str) -> ast.Program | None:
    """What the reader builds, checked against lark's tree; None when it declined."""
    program = descent.read(code)
    if program is not None:
        reference = parse_by_grammar(code)
        assert reference.diagnostics == (), (code, reference.diagnostics)
        assert shape(program) == shape(reference.program), code
    return program


def bodies() -> list[str]:
    codes = [p["code"] for p in synthetic_model(120)["processors"]]
    for name in ("goalkeeper", "field_player", "standing_keeper"):
        codes += [p["code"] for p in example(name)["processors"]]
    return codes


def test_every_shipped_and_synthetic_body_takes_the_fast_path():
    for code in bodies():
        assert same_as_grammar(code) is not None, code


@pytest.mark.parametrize(
    "code",
    [
        "x = a--b; y = --a; z = a++ +b;",  # lark reads `--` as two operators in an expression
        "for (int i = 9; i >= 0; i--) { x[i] = float(i) * int(y) + (bool(z) ? 1 : 0); }",
        "if (a) if (b) x = 1; else x = 2; else_x = 3;",
        "/* two\nlines */ x = 1;\n\n  y' = -x /* c */ // d\n  ;",
        "static float[2][3] m; int k = 1.5e3 + .5 + 2. + 07; b = !true && false || a != b;",
        "while (k < 3) bound(8) { if (k == 1) continue; break; } { } ; { ; x = 1; }",
        "t = c ? mates.x[0] : count(mates.x) + f() + g(1, 2)[1];",
        "a[0][k + 1]' = (-a + f) / G % 2 - 1 < 2 == 3 <= 4;",
    ],
)
def test_the_reader_builds_the_grammars_tree(code):
    assert same_as_grammar(code) is not None


@pytest.mark.parametrize(
    "code",
    [
        "bound = 1; true = 2;",  # keywords lark reads as names where no keyword fits
        "x = if;",
        "x = (" * 60 + "y" + ")" * 60 + ";",  # valid, but deeper than this reader recurses
        "x = " + "-" * 149 + "y;",  # at the depth limit: lark decides
        "x = 1",
        "x = 1; @",
        "x = 1; /* open",
    ],
)
def test_the_reader_declines_and_parse_gives_the_grammars_answer(code):
    assert descent.read(code) is None
    result, reference = parse(code), parse_by_grammar(code)
    assert result.diagnostics == reference.diagnostics
    assert shape(result.program) == shape(reference.program)


@settings(max_examples=500, deadline=None)
@given(st.lists(st.sampled_from(_TOKENS), max_size=60))
def test_random_token_soup_reads_as_the_grammar_or_declines(tokens):
    same_as_grammar(" ".join(tokens))


_STATEMENTS = [
    "x = a + b * c;",
    "x' = -x / G;",
    "float y = f(a, 2.5) - -b;",
    "if (a < b && !c) { y = 1; } else y = 2;",
    "for (int i = 0; i < 4; i += 1) v[i] = i % 3 == 0 ? 1.0 : v[i - 1];",
    "while (k) bound(3) { k -= 1; }",
    "t = max(mates.x) >= 0.0 || sum(mates.y) != 1;",
    "static int m = 0;",
    "break;",
    ";",
]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(_STATEMENTS), min_size=1, max_size=12), st.data())
def test_well_formed_code_with_any_spacing_takes_the_fast_path(statements, data):
    gaps = data.draw(st.lists(st.sampled_from([" ", "\n", "\t", "\n\n  ", "/*\n*/", "// c\n"]), min_size=12))
    code = "".join(s + gaps[i % len(gaps)] for i, s in enumerate(statements))
    code = "{" + code + "}" if data.draw(st.booleans()) else code
    assert same_as_grammar(code) is not None, code
