"""The Python target: the printed code, the Controller API, and the cycle semantics on small models."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from codegen import __version__, ir
from codegen.check import check_document
from codegen.lang.types import FLOAT, INT, Type
from codegen.targets.python import load_controller, render
from codegen.targets.python.printer import PythonPrinter
from tests.codegen.models import base, example_program, processor

REPO = Path(__file__).resolve().parents[3]


def program(doc):
    result = check_document(doc)
    assert result.ok, [str(d) for d in result.diagnostics]
    return result.program


# --- the printer ---------------------------------------------------------------------------------


def expr(e: ir.Expr) -> str:
    return PythonPrinter(example_program("goalkeeper"), {}).expr(e)


def ref(name, t=FLOAT, kind=ir.RefKind.LOCAL):
    return ir.Ref(t, kind, name)


def test_int_arithmetic_wraps_and_divides_like_c():
    add = ir.Binary(INT, "add", ref("i", INT), ref("j", INT))
    assert expr(add) == "((((i + j) + 0x80000000) & 0xFFFFFFFF) - 0x80000000)"
    assert expr(ir.Binary(INT, "div", ref("i", INT), ref("j", INT))) == "_idiv(i, j)"
    assert expr(ir.Binary(INT, "mod", ref("i", INT), ref("j", INT))) == "_imod(i, j)"


def test_float_division_is_guarded_only_where_the_divisor_can_be_zero():
    assert expr(ir.Binary(FLOAT, "div", ref("x"), ir.Const(FLOAT, 2.0))) == "(x / 2.0)"
    assert expr(ir.Binary(FLOAT, "div", ref("x"), ref("y"))) == "(x / y if y else _fdiv0(x, y))"
    assert expr(ir.Binary(FLOAT, "mod", ref("x"), ref("y"))) == "_fmod(x, y)"


def test_selections_and_array_reads():
    assert expr(ir.Call(FLOAT, "min", (ref("a"), ref("b")))) == "(b if b < a else a)"
    assert expr(ir.Call(FLOAT, "max", (ref("a"), ref("b")))) == "(b if a < b else a)"
    arr = ref("v", Type("float", (4,)))
    assert expr(ir.Index(FLOAT, arr, ir.Const(INT, 3))) == "v[3]"
    assert expr(ir.Index(FLOAT, arr, ref("i", INT))) == "(v[i] if 0 <= i < 4 else 0.0)"


def test_keyword_names_are_mangled():
    assert expr(ref("lambda")) == "_k_lambda"


# --- the module ----------------------------------------------------------------------------------


def test_header_names_model_revision_and_version_and_points_to_lines():
    prog = example_program("goalkeeper")
    for f in render(prog):
        head = "\n".join(f.content.splitlines()[:6])
        assert "goalkeeper" in head and prog.revision in head and __version__ in head, f.path
    text = render(prog)[0].content
    assert "# --- goal_line (sensor_filter)" in text and "# line 2" in text


def test_controller_api_on_the_goalkeeper():
    prog = example_program("goalkeeper")
    Controller = load_controller(prog)
    assert load_controller(prog) is Controller  # imported once
    c = Controller({"H": 3.0})
    assert c.params["H"] == 3.0 and c.params["GAMMA"] == 0.1
    assert c.get("a_keep") == 1.0 and c.get("goalie.mode") == 0
    trace = c.trace()
    assert len(trace) == Controller.TRACE_SIZE == sum(s.type.size for s in prog.trace_layout())
    assert all(isinstance(v, float) for v in trace)
    assert [m["offset"] for m in Controller.MONITOR] == [s.offset for s in prog.trace_layout()]
    assert {"name", "class", "type", "unit", "range", "processor", "offset"} == set(Controller.MONITOR[0])
    ir_ = c.get("ir")
    ir_[0] = 99.0
    assert c.get("ir")[0] == 0.0  # get returns a copy

    sensors = {"ir": [0.6] * 8, "ball_seen": True, "ball_angle": 0.2}
    out = c.step(sensors, {"a_keep": [0.5, 0.25]})
    assert set(out) == {"u", "w", "kick"} and c.cycle_count == 1
    assert c.public() == {"a_keep": c.get("a_keep")}
    before = c.get("ir")
    c.step({})  # a missing sensor keeps its value
    assert c.get("ir") == before
    c.set("ball_seen", 0)
    assert c.get("ball_seen") is False
    c.set_param("K_U", 0.0)
    c.reset()
    assert c.cycle_count == 0 and c.get("a_keep") == 1.0 and c.params["K_U"] == 0.0
    with pytest.raises(KeyError):
        c.set_param("NOPE", 1.0)
    with pytest.raises(KeyError):
        c.get("nope")


# --- semantics -----------------------------------------------------------------------------------


def two_integrators() -> dict:
    doc = base()
    doc["states"] += [{"name": "b", "class": "activation", "init": 2.0}]
    top = processor(doc, "top")
    top["writes"] = ["f", "b"]
    top["reads"] = ["s", "a", "b"]
    top["code"] = "f' = b; b' = -f;"
    act = processor(doc, "act")
    act["code"] = "a' = f;"
    return doc


def test_derivatives_use_start_of_cycle_values_then_euler():
    c = load_controller(program(two_integrators()))()
    c.set("f", 1.0)
    c.step({"ball_dist": 0.0})
    h = 0.02
    # f' = b and b' = -f from the old values (1.0, 2.0); a' = f reads the old f too
    assert c.get("f") == 1.0 + h * 2.0
    assert c.get("b") == 2.0 + h * -1.0
    assert c.get("a") == 0.0 + h * 1.0


def test_superposition_sums_in_term_order_and_clamps_keeping_nan():
    doc = base()
    doc["processors"][3]["code"] = "t = s;"
    c = load_controller(program(doc))()
    c.set("a", 0.5)
    c.step({"ball_dist": 10.0})
    assert c.get("u") == 2.0  # 0.5 * 10 clamped to the range [-2, 2] of u
    c.set("a", 1.0)
    c.step({"ball_dist": math.nan})
    assert math.isnan(c.get("u"))
    assert c.get("w") == 0.0  # no terms


def test_arrays_locals_statics_and_loops():
    doc = base()
    doc["states"][0] = {"name": "s", "class": "sensor_var", "type": "float[3]"}
    filt = processor(doc, "filt")
    filt["code"] = "\n".join(
        [
            "static int n = 0;",
            "float acc;",  # fresh, zero, every cycle
            "int i = n - 1;",
            "s[i] = 7.0;",  # outside (i = -1 in the first cycle): ignored
            "for (int k = 0; k < 5; k++) { acc += ir[k] + s[k + 1]; }",  # s[3], s[4] read as 0
            "while (acc > 1.0) bound(3) { acc = acc / 2.0; }",
            "s[0] = acc;",
            "n += 1;",
        ]
    )
    filt["reads"] = ["ir"]
    processor(doc, "top")["code"] = "f = s[1] > 1.0 ? 1.0 : 0.0;"
    processor(doc, "tgt")["code"] = "t = s[2];"
    c = load_controller(program(doc))()
    c.step({"ir": [0.5] * 8})
    assert c.get("s") == [0.625, 0.0, 0.0]  # 2.5 halved twice... within the bound of 3
    assert c.get("filt.n") == 1
    c.step({"ir": [0.0] * 8})
    assert c.get("s") == [0.0, 0.0, 0.0]  # acc fresh: s[1] + s[2] = 0; s[0] = 7 then overwritten
    assert c.get("filt.n") == 2


def test_mates_reductions_over_the_values_present():
    doc = base()
    doc["states"][0]["public"] = True
    tgt = processor(doc, "tgt")
    tgt["reads"] = ["s", "mates.s"]
    tgt["code"] = (
        "t = sum(mates.s) + float(count(mates.s)) + mates.s[5] + (min(mates.s) < max(mates.s) ? 0.0 : 100.0);"
    )
    c = load_controller(program(doc))()
    c.step({"ball_dist": 1.0}, {"s": [0.25, 0.5, 0.75, 1.0, 1.25]})  # capacity TEAM_SIZE = 4
    assert c.get("t") == (0.25 + 0.5 + 0.75 + 1.0) + 4.0
    c.step({"ball_dist": 1.0})
    assert c.get("t") == 0.0 + 0.0 + 0.0 + 100.0  # empty: min +inf, max -inf
