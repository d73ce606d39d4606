"""The IR the front end hands to code generation: lowered derivatives, explicit conversions, layout."""

from pathlib import Path

import yaml

from codegen import ir
from codegen.check import check_document
from codegen.lang.types import FLOAT, INT
from tests.codegen.models import base, with_code

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def program(doc):
    result = check_document(doc)
    assert result.ok, [str(d) for d in result.diagnostics]
    return result.program


def test_derivative_becomes_a_derivative_slot_and_an_integration():
    p = program(base())
    act = next(pr for pr in p.processors if pr.name == "act")
    (stmt,) = act.body
    assert isinstance(stmt, ir.Assign) and stmt.target.derivative and stmt.target.name == "a"
    assert [(i.processor, i.name) for i in p.integrations] == [("act", "a")]
    assert p.state("a").integrated and not p.state("f").integrated


def test_int_to_float_is_explicit_and_compound_assignment_is_lowered():
    doc = base()
    with_code("filt", "s = ball_dist; s += N;")(doc)
    filt = program(doc).processors[0]
    second = filt.body[1]
    assert isinstance(second.value, ir.Binary) and second.value.op == "add"
    assert isinstance(second.value.right, ir.Convert) and second.value.right.type == FLOAT
    assert second.value.right.operand.type == INT


def test_superposition_terms_and_trace_layout():
    p = program(yaml.safe_load((EXAMPLES / "goalkeeper.yaml").read_text()))
    u = next(s for s in p.superposition if s.actuator == "u")
    assert [(t.activation, t.target) for t in u.terms] == [
        ("a_keep", "u_keep"),
        ("a_avoid", "u_avoid"),
        ("a_home", "u_home"),
    ]
    layout = p.trace_layout()
    assert layout[-1].name == "goalie.mode" and layout[-1].cls == "local"
    offsets = [s.offset for s in layout]
    sizes = [s.type.size for s in layout]
    assert all(offsets[i] + sizes[i] == offsets[i + 1] for i in range(len(layout) - 1))


def test_examples_check_clean():
    for name in ("goalkeeper", "field_player"):
        result = check_document(yaml.safe_load((EXAMPLES / f"{name}.yaml").read_text()))
        assert result.ok
        assert [d.code for d in result.diagnostics if d.severity != "info"] == []
