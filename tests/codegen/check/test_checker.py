"""Every rule of the checker: a model that breaks it gets the rule's code, the valid model does not."""

import gc

import pytest

from codegen.check import check_document
from codegen.diagnostics import Severity
from tests.codegen.models import add_filter, base, processor, state, with_code


def codes(doc) -> set[str]:
    return {d.code for d in check_document(doc).diagnostics}


def problems(doc) -> set[str]:
    return {d.code for d in check_document(doc).diagnostics if d.severity is not Severity.INFO}


def test_the_base_model_is_clean():
    result = check_document(base())
    assert result.ok
    assert problems(base()) == set()
    assert result.program is not None


def _state(which, **fields):
    def mutate(doc):
        state(doc, which).update(fields)

    return mutate


def _proc(which, **fields):
    def mutate(doc):
        processor(doc, which).update(fields)

    return mutate


def _append(key, item):
    def mutate(doc):
        doc[key].append(item)

    return mutate


def _both(*mutations):
    def mutate(doc):
        for m in mutations:
            m(doc)

    return mutate


BROKEN = {
    # the document
    "E001 unknown kind": (_proc("filt", kind="bogus"), "E001"),
    "E001 misspelt field": (_proc("filt", wirtes=["s"]), "E001"),
    "E001 hostile name": (_state("s", name='s"; import os'), "E001"),
    "E001 keyword as name": (_state("s", name="while"), "E001"),
    "E001 reserved double underscore": (_state("s", name="s__x"), "E001"),
    "E002 unknown platform": (lambda d: d.update(platform="no-such-robot"), "E002"),
    "E010 duplicate state": (_append("states", {"name": "s", "class": "sensor_var"}), "E010"),
    "E011 state named like a sensor": (_append("states", {"name": "ir", "class": "sensor_var"}), "E011"),
    "E012 duplicate processor": (lambda d: d["processors"].append(dict(processor(d, "filt"))), "E012"),
    "E013 processor named superposition": (_proc("filt", name="superposition"), "E013"),
    "E020 target without actuator": (_state("t", actuator=None), "E020"),
    "E021 target with unknown actuator": (_state("t", actuator="jet"), "E021"),
    "E022 activation of type int": (_state("a", type="int"), "E022"),
    "E023 public array": (
        _both(
            _state("s", type="float[2]", public=True),
            with_code("filt", "s[0] = ball_dist;"),
            with_code("tgt", "t = s[0];"),
        ),
        "E023",
    ),
    "E024 bad init": (_state("a", init="high"), "E001"),
    "E024 init of wrong type": (_state("a", init=True), "E024"),
    "E027 int parameter beyond 32 bits": (lambda d: d["parameters"].update(BIG=10_000_000_000), "E027"),
    # processors against the architecture
    "E030 higher level without level": (_proc("top", level=None), "E030"),
    "E031 elementary with level": (_proc("act", level=2), "E031"),
    "E032 elementary without behavior": (_proc("tgt", behavior=None), "E032"),
    "E033 filter with behavior": (_proc("filt", behavior="b"), "E033"),
    "E060 two activation dynamics for one behavior": (
        _both(
            _append("states", {"name": "a2", "class": "activation"}),
            _append(
                "processors",
                {
                    "name": "act2",
                    "kind": "elementary_activation",
                    "behavior": "b",
                    "reads": [],
                    "writes": ["a2"],
                    "code": "a2 = 0.0;",
                },
            ),
        ),
        "E060",
    ),
    "E040 reads an unknown state": (_proc("filt", reads=["ball_dist", "nothing"]), "E040"),
    "E041 writes an unknown state": (_proc("filt", writes=["s", "nothing"]), "E041"),
    "E042 filter writes an activation": (
        _both(_proc("filt", writes=["s", "f"]), _proc("top", writes=[], code="")),
        "E042",
    ),
    "E043 filter reads a target": (with_code("filt", "s = t;", reads=["t"]), "E043"),
    "W044 filter reads an activation": (
        with_code("filt", "s = ball_dist * a;", reads=["ball_dist", "a"]),
        "W044",
    ),
    "E045 code reads an undeclared state": (with_code("filt", "s = ball_dist + ball_angle;"), "E045"),
    "E046 code writes an undeclared state": (
        _both(
            _append("states", {"name": "s2", "class": "sensor_var"}),
            with_code("filt", "s = ball_dist; s2 = 1.0;"),
        ),
        "E046",
    ),
    "W047 declared read unused": (_proc("filt", reads=["ball_dist", "ball_angle"]), "W047"),
    "E048 declared write never written": (
        _both(_append("states", {"name": "s2", "class": "sensor_var"}), _proc("filt", writes=["s", "s2"])),
        "E048",
    ),
    "E050 two writers": (add_filter("filt2", [], ["s"], "s = 1.0;"), "E050"),
    "E051 state without writer": (_append("states", {"name": "lonely", "class": "sensor_var"}), "E051"),
    "E062 target dynamics without activation": (_proc("act", behavior="other"), "E062"),
    "E063 activation dynamics write two activations": (
        _both(
            _append("states", {"name": "a2", "class": "activation"}),
            with_code("act", "a' = -a; a2 = 0.0;", writes=["a", "a2"]),
        ),
        "E063",
    ),
    "E064 two targets for one actuator": (
        _both(
            _append("states", {"name": "t2", "class": "target", "actuator": "u"}),
            with_code("tgt", "t = s; t2 = s;", writes=["t", "t2"]),
        ),
        "E064",
    ),
    "E150 writes a sensor": (with_code("filt", "s = ball_dist; ball_dist = 0.0;"), "E150"),
    "E150 lists a sensor in writes": (_proc("filt", writes=["s", "ir"]), "E150"),
    "E151 writes an actuator": (with_code("tgt", "t = s; u = 1.0;"), "E151"),
    "E152 assigns a parameter": (with_code("filt", "s = ball_dist; G = 1.0;"), "E152"),
    # the language
    "E100 syntax error": (with_code("filt", "s = ball_dist"), "E100"),
    "E101 nested too deeply": (with_code("filt", "s = " + "-" * 400 + "ball_dist;"), "E101"),
    "E102 code too long": (with_code("filt", "s = ball_dist;" + " " * 70000), "E102"),
    "E110 unknown name": (with_code("filt", "s = bal_dist;"), "E110"),
    "E111 unknown function": (with_code("filt", "s = sine(ball_dist);"), "E111"),
    "E120 float into int": (with_code("filt", "int k = ball_dist; s = ball_dist;"), "E120"),
    "E121 int literal too large": (with_code("filt", "s = ball_dist + 3000000000;"), "E121"),
    "E122 index a scalar": (with_code("filt", "s = ball_dist[0];"), "E122"),
    "E123 constant index out of range": (
        with_code("filt", "s = ball_dist + ir[8];", reads=["ball_dist", "ir"]),
        "E123",
    ),
    "E124 float index": (with_code("filt", "s = ir[ball_dist];", reads=["ir", "ball_dist"]), "E124"),
    "E125 int condition": (with_code("filt", "if (N) { s = ball_dist; }"), "E125"),
    "E126 arithmetic on bool": (
        with_code("filt", "s = ball_dist + ball_seen;", reads=["ball_dist", "ball_seen"]),
        "E126",
    ),
    "E127 ternary branch types": (
        with_code("filt", "s = ball_seen ? ball_dist : true;", reads=["ball_dist", "ball_seen"]),
        "E127",
    ),
    "E128 arity": (with_code("filt", "s = atan2(ball_dist);"), "E128"),
    "E129 int of an array": (
        with_code("filt", "s = ball_dist + int(ir);", reads=["ball_dist", "ir"]),
        "E129",
    ),
    "E130 unbounded while": (with_code("filt", "s = ball_dist; while (s > 1.0) { s = s / 2.0; }"), "E130"),
    "E131 for bound not constant": (
        with_code("filt", "s = 0.0; for (int i = 0; i < N; i++) { s += ball_dist; }"),
        "E131",
    ),
    "E132 local hides a state": (with_code("filt", "float s = 1.0; s = ball_dist;"), "E132"),
    "E132 local declared twice": (with_code("filt", "float x = 1.0; float x = 2.0; s = ball_dist;"), "E132"),
    "E133 static init not constant": (with_code("filt", "static float m = ball_dist; s = m;"), "E133"),
    "E134 static inside a block": (
        with_code("filt", "if (true) { static int m = 0; } s = ball_dist;"),
        "E134",
    ),
    "E135 assigns the loop variable": (
        with_code("filt", "s = ball_dist; for (int i = 0; i < 3; i++) { i = 4; }"),
        "E135",
    ),
    "E136 for without declaration": (
        with_code("filt", "int i = 0; s = ball_dist; for (i = 0; i < 3; i++) { s += 1.0; }"),
        "E136",
    ),
    "E137 for condition on another variable": (
        with_code("filt", "int j = 0; s = ball_dist; for (int i = 0; j < 3; i++) { s += 1.0; }"),
        "E137",
    ),
    "E138 for loop that never ends": (
        with_code("filt", "s = ball_dist; for (int i = 0; i < 3; i--) { s += 1.0; }"),
        "E138",
    ),
    "E139 too many iterations": (
        with_code("filt", "s = ball_dist; for (int i = 0; i < 2000000; i++) { s += 1.0; }"),
        "E139",
    ),
    "E140 mates of a private state": (
        with_code("filt", "s = ball_dist + sum(mates.a);", reads=["ball_dist", "mates.a"]),
        "E140",
    ),
    "E141 bare mates vector": (
        _both(_state("a", public=True), with_code("filt", "s = mates.a;", reads=["mates.a"])),
        "E141",
    ),
    "E142 sum of bools": (
        _both(
            _append("states", {"name": "flag", "class": "sensor_var", "type": "bool", "public": True}),
            add_filter("flagger", [], ["flag"], "flag = true;"),
            with_code("filt", "s = ball_dist + sum(mates.flag);", reads=["ball_dist", "mates.flag"]),
        ),
        "E142",
    ),
    "E153 derivative of a local": (with_code("filt", "float x = 0.0; x' = 1.0; s = ball_dist;"), "E153"),
    "E154 derivative and assignment": (with_code("act", "a' = -a; a = 0.0;"), "E154"),
    "E155 derivative of an int": (with_code("filt", "static int m = 0; m' = 1.0; s = ball_dist;"), "E155"),
    "E160 break outside a loop": (with_code("filt", "s = ball_dist; break;"), "E160"),
    # the graph
    "E071 algebraic loop": (
        _both(
            _append("states", {"name": "p", "class": "sensor_var"}),
            _append("states", {"name": "q", "class": "sensor_var"}),
            add_filter("fp", ["q"], ["p"], "p = q + 1.0;"),
            add_filter("fq", ["p"], ["q"], "q = p * 0.5;"),
        ),
        "E071",
    ),
    "E080 activation cycle across levels": (
        with_code("top", "f = s > 1.0 ? a : 0.0;", reads=["s", "a"]),
        "E080",
    ),
    "W081 higher level reads a lower level": (
        _both(
            _append("states", {"name": "g", "class": "activation"}),
            _append(
                "processors",
                {
                    "name": "top2",
                    "kind": "higher_activation",
                    "level": 2,
                    "reads": ["f"],
                    "writes": ["g"],
                    "code": "g = f;",
                },
            ),
            with_code("act", "a' = (-a + f * 1.0) / G;"),
            _proc("top", reads=["s"]),
        ),
        "W081",
    ),
}


@pytest.mark.parametrize("case", sorted(BROKEN))
def test_broken_model_gets_its_code(case):
    mutate, code = BROKEN[case]
    doc = base()
    mutate(doc)
    found = codes(doc)
    assert code in found, f"{case}: expected {code}, got {sorted(found)}"
    if code.startswith("E"):
        assert not check_document(doc).ok


GOOD = {
    "same-level coupling through integrated activations": _both(
        _append("states", {"name": "a2", "class": "activation"}),
        _append("states", {"name": "t2", "class": "target", "actuator": "w"}),
        with_code("act", "a' = (-a + f - 0.5 * a2) / G;", reads=["f", "a2"]),
        _append(
            "processors",
            {
                "name": "act2",
                "kind": "elementary_activation",
                "behavior": "b2",
                "reads": ["a"],
                "writes": ["a2"],
                "code": "a2' = (-a2 + 1.0 - 0.5 * a) / G;",
            },
        ),
        _append(
            "processors",
            {
                "name": "tgt2",
                "kind": "elementary_target",
                "behavior": "b2",
                "reads": [],
                "writes": ["t2"],
                "code": "t2 = 1.0;",
            },
        ),
    ),
    "a loop through an integrated sensor variable": _both(
        _append("states", {"name": "p", "class": "sensor_var"}),
        _append("states", {"name": "q", "class": "sensor_var"}),
        add_filter("fp", ["q"], ["p"], "p' = q - p;"),
        add_filter("fq", ["p"], ["q"], "q = p * 0.5;"),
    ),
    "a finite state machine with a static": with_code(
        "top", "static int mode = 0; if (s > 1.0) { mode = 1; } f = mode == 1 ? 1.0 : 0.0;"
    ),
    "a bounded while loop": with_code(
        "filt", "s = ball_dist; int k = 0; while (s > 1.0) bound(64) { s = s / 2.0; k += 1; }"
    ),
    "arrays and for loops": with_code(
        "filt",
        "float[3][2] m; for (int i = 0; i < 3; i++) { for (int j = 1; j >= 0; j--) { m[i][j] = ir[i + j]; } } "
        "s = m[2][1] + ball_dist;",
        reads=["ir", "ball_dist"],
    ),
    "mates of a public state": _both(
        _state("s", public=True),
        with_code(
            "top", "f = count(mates.s) > 0 && min(mates.s) < s ? 1.0 : mates.s[0];", reads=["s", "mates.s"]
        ),
    ),
    "extension functions": with_code("filt", "s = wrap_angle(ball_dist) + deadband(ball_dist, 0.1);"),
    "int division and modulo": with_code("filt", "int k = 7 / -2 % 3; s = ball_dist + k;"),
    "reading an actuator gives the previous command": with_code(
        "filt", "s = ball_dist + u;", reads=["ball_dist", "u"]
    ),
}


@pytest.mark.parametrize("case", sorted(GOOD))
def test_valid_variant_passes(case):
    doc = base()
    GOOD[case](doc)
    assert problems(doc) == set(), case


def test_a_late_read_flagged_by_the_table_is_not_flagged_twice():
    doc = base()
    with_code("filt", "s = ball_dist * f;", reads=["ball_dist", "f"])(doc)  # f: not integrated, written later
    found = [d.code for d in check_document(doc).diagnostics if d.state == "f"]
    assert found == ["W044"]


def test_diagnostics_name_the_place():
    doc = base()
    with_code("filt", "s = ball_dist;\nfloat k = bal_dist;")(doc)
    (d,) = [d for d in check_document(doc).diagnostics if d.code == "E110"]
    assert (d.processor, d.line, d.column) == ("filt", 2, 11)
    assert "ball_dist" in d.message  # the suggestion


def test_cycle_names_every_processor_and_state():
    doc = base()
    BROKEN["E071 algebraic loop"][0](doc)
    errors = [d for d in check_document(doc).diagnostics if d.code == "E071"]
    assert {d.processor for d in errors} == {"fp", "fq"}
    assert all(
        "fp" in d.message and "fq" in d.message and "p" in d.message and "q" in d.message for d in errors
    )


def test_level_cycle_names_both_levels():
    doc = base()
    BROKEN["E080 activation cycle across levels"][0](doc)
    errors = [d for d in check_document(doc).diagnostics if d.code == "E080"]
    assert {d.processor for d in errors} == {"top", "act"}


def test_malformed_document_message_names_path():
    doc = base()
    processor(doc, "tgt")["kind"] = "bogus"
    (d,) = check_document(doc, source="gk.yaml").diagnostics
    assert d.message.startswith("gk.yaml: processors[3].kind:")
    assert "sensor_filter" in d.message and d.processor == "tgt"


@pytest.mark.parametrize("value", [None, 5, "text", [1, 2], {"dd": 2}])
def test_not_a_model_at_all(value):
    result = check_document(value)
    assert not result.ok and all(d.code == "E001" for d in result.diagnostics)


@pytest.mark.parametrize("frozen_before", [False, True])
def test_a_check_leaves_the_collector_running_and_what_others_froze_frozen(frozen_before):
    if frozen_before:
        gc.freeze()  # as a pre-forking server might
    try:
        count = gc.get_freeze_count()
        result = check_document(base())
        assert result.ok and result.program is not None
        assert gc.isenabled()
        # Frozen objects that die leave the count; none is added, none unfrozen.
        assert gc.get_freeze_count() <= count
        assert (gc.get_freeze_count() > 0) == frozen_before
    finally:
        gc.unfreeze()
