"""Hypothesis strategies for small valid models: random typed code in a fixed processor graph.

The graph has every processor kind: a sensor filter (arrays, for loops, int arithmetic), a
higher-level behavior with a finite state machine and an integrated static, and two elementary
behaviors (derivatives, mates reductions) on the gmd-robot platform. The code of each processor
is random: typed expressions over the variables it may read, ifs, for and while loops with break
and continue, array stores with any index, int division and modulo by anything.
"""

from __future__ import annotations

from hypothesis import strategies as st

FLOAT_CALLS1 = [
    "sin",
    "cos",
    "atan",
    "tanh",
    "sqrt",
    "exp",
    "log",
    "floor",
    "ceil",
    "trunc",
    "sinc",
    "sign",
    "abs",
]
FLOAT_CALLS2 = ["atan2", "pow", "fmod", "min", "max"]


class Scope:
    """What an expression may name, by type; indices into arrays always contain a variable."""

    def __init__(self, floats, ints, bools, farrays=(), iarrays=(), mates=False):
        self.floats, self.ints, self.bools = list(floats), list(ints), list(bools)
        self.farrays, self.iarrays, self.mates = list(farrays), list(iarrays), mates


def _float_lit():
    return st.sampled_from(["0.0", "1.0", "-2.5", "0.5", "3.0", "1e300", "1e-300", "100.0", "0.1"])


def _int_lit():
    return st.sampled_from(["0", "1", "2", "3", "7", "2147483647", "1000000", "65536"])


def floats(scope: Scope, depth: int = 3):
    leaves = [_float_lit(), st.sampled_from(scope.floats)]
    if depth <= 0:
        return st.one_of(*leaves)
    f, i, b = floats(scope, depth - 1), ints(scope, depth - 1), bools(scope, depth - 1)
    options = [
        *leaves,
        st.builds(lambda x: f"(-{x})", f),
        st.builds(lambda x, op, y: f"({x} {op} {y})", f, st.sampled_from(["+", "-", "*", "/", "%"]), f),
        st.builds(lambda fn, x: f"{fn}({x})", st.sampled_from(FLOAT_CALLS1), f),
        st.builds(lambda fn, x, y: f"{fn}({x}, {y})", st.sampled_from(FLOAT_CALLS2), f, f),
        st.builds(lambda x, lo, hi: f"clamp({x}, {lo}, {hi})", f, f, f),
        st.builds(lambda c, x, y: f"({c} ? {x} : {y})", b, f, f),
        st.builds(lambda x: f"float({x})", i),
        st.builds(lambda x, y: f"({x} * {y})", i, f),  # mixed: the int converts
    ]
    if scope.farrays:
        options.append(st.builds(lambda a, k: f"{a}[{k}]", st.sampled_from(scope.farrays), _index(scope)))
    if scope.mates:
        options += [
            st.sampled_from(["sum(mates.a0)", "min(mates.a0)", "max(mates.a0)", "float(count(mates.a0))"]),
            st.builds(lambda k: f"mates.a0[{k}]", _index(scope)),
        ]
    return st.one_of(*options)


def ints(scope: Scope, depth: int = 3):
    leaves = [_int_lit(), st.sampled_from(scope.ints)]
    if depth <= 0:
        return st.one_of(*leaves)
    i, f = ints(scope, depth - 1), floats(scope, depth - 1)
    b = bools(scope, depth - 1)
    options = [
        *leaves,
        st.builds(lambda x: f"(-{x})", i),
        st.builds(lambda x, op, y: f"({x} {op} {y})", i, st.sampled_from(["+", "-", "*", "/", "%"]), i),
        st.builds(lambda fn, x, y: f"{fn}({x}, {y})", st.sampled_from(["min", "max"]), i, i),
        st.builds(lambda x: f"abs({x})", i),
        st.builds(lambda x: f"int({x})", f),
        st.builds(lambda c, x, y: f"({c} ? {x} : {y})", b, i, i),
    ]
    if scope.iarrays:
        options.append(st.builds(lambda a, k: f"{a}[{k}]", st.sampled_from(scope.iarrays), _index(scope)))
    return st.one_of(*options)


def bools(scope: Scope, depth: int = 2):
    leaves = [st.sampled_from(["true", "false", *scope.bools])]
    if depth <= 0:
        return st.one_of(*leaves)
    f, i, b = floats(scope, min(depth - 1, 1)), ints(scope, min(depth - 1, 1)), bools(scope, depth - 1)
    return st.one_of(
        *leaves,
        st.builds(
            lambda x, op, y: f"({x} {op} {y})", f, st.sampled_from(["<", "<=", ">", ">=", "==", "!="]), f
        ),
        st.builds(lambda x, op, y: f"({x} {op} {y})", i, st.sampled_from(["<", "==", "!="]), i),
        st.builds(lambda x, op, y: f"({x} {op} {y})", b, st.sampled_from(["&&", "||", "==", "!="]), b),
        st.builds(lambda x: f"!{x}", b),
    )


def _index(scope: Scope):
    # Never a constant expression (the checker rejects constant indices outside the array).
    var = st.sampled_from(scope.ints)
    return st.one_of(var, st.builds(lambda v, k: f"({v} + {k})", var, st.integers(-3, 5)))


def statements(scope: Scope, assignable: dict[str, str], depth: int = 2):
    """Random statements storing into `assignable` ({name: type}, "float[4]" for arrays)."""
    simple = []
    for name, t in assignable.items():
        if t == "float":
            simple.append(st.builds(lambda v, n=name: f"{n} = {v};", floats(scope)))
            simple.append(st.builds(lambda v, n=name: f"{n} += {v};", floats(scope, 1)))
        elif t == "int":
            simple.append(st.builds(lambda v, n=name: f"{n} = {v};", ints(scope)))
            simple.append(st.builds(lambda v, n=name: f"{n} %= {v};", ints(scope, 1)))
        elif t == "bool":
            simple.append(st.builds(lambda v, n=name: f"{n} = {v};", bools(scope)))
        elif t.startswith("float["):
            simple.append(st.builds(lambda k, v, n=name: f"{n}[{k}] = {v};", _index(scope), floats(scope, 2)))
        elif t.startswith("int["):
            simple.append(st.builds(lambda k, v, n=name: f"{n}[{k}] = {v};", _index(scope), ints(scope, 2)))
    one = st.one_of(*simple)
    if depth <= 0:
        return st.lists(one, min_size=1, max_size=3).map(" ".join)
    inner = statements(scope, assignable, depth - 1)
    loop_scope = Scope(
        scope.floats, [*scope.ints, "k"], scope.bools, scope.farrays, scope.iarrays, scope.mates
    )
    loop_body = statements(loop_scope, assignable, 0)
    return st.lists(
        st.one_of(
            one,
            st.builds(lambda c, a, b: f"if ({c}) {{ {a} }} else {{ {b} }}", bools(scope), inner, inner),
            st.builds(
                lambda lo, n, body, c: (
                    f"for (int k = {lo}; k < {lo + n}; k++) {{ {body} if ({c}) {{ break; }} }}"
                ),
                st.integers(-2, 2),
                st.integers(0, 6),
                loop_body,
                bools(loop_scope, 1),
            ),
            st.builds(
                lambda n, body, c: f"for (int k = {n}; k >= 0; k -= 2) {{ if ({c}) {{ continue; }} {body} }}",
                st.integers(0, 7),
                loop_body,
                bools(loop_scope, 1),
            ),
            st.builds(
                lambda c, n, body: f"while ({c}) bound({n}) {{ {body} }}",
                bools(scope, 1),
                st.integers(1, 4),
                inner,
            ),
        ),
        min_size=1,
        max_size=4,
    ).map(" ".join)


SENSORS_F = ["ball_angle", "ball_dist", "odo_x"]


@st.composite
def models(draw) -> dict:
    """A valid model document (checked by the caller) with random processor code."""
    # sensor filter: sensors in; float, int, bool, float[4] and int[2][3] sensor variables out
    loc = Scope(["ball_angle", "ball_dist", "odo_x", "ir[2]", "lf"], ["robot_id", "li"], ["ball_seen", "lb"])
    inits = Scope(["ball_angle", "ball_dist", "odo_x", "ir[2]"], ["robot_id"], ["ball_seen"], ["ir"], [])
    loc.farrays = ["ir", "la"]
    loc.iarrays = ["lm"]
    body0 = draw(
        statements(loc, {"lf": "float", "li": "int", "lb": "bool", "la": "float[4]", "lm": "int[3]"})
    )
    filter_code = "\n".join(
        [
            f"float lf = {draw(floats(inits, 2))};",
            f"int li = {draw(ints(inits, 2))};",
            "bool lb = ball_seen;",
            "float[4] la;",
            "int[3] lm;",
            body0,
            "sv_f = lf;",
            "sv_i = li;",
            "sv_b = lb;",
            "for (int j = 0; j < 4; j++) { sv_a[j] = la[j] + ir[j]; }",
            "for (int j = 0; j < 2; j++) { for (int c = 0; c < 3; c++) { sv_m[j][c] = lm[c] * j + c; } }",
        ]
    )
    # higher level: a finite state machine and an integrated static
    hs = Scope(["sv_f", "z", "a1", "sv_a[0]"], ["sv_i", "mode", "sv_m[1][2]"], ["sv_b"], ["sv_a"], [])
    body1 = draw(statements(hs, {"mode": "int"}, depth=1))
    higher_code = "\n".join(
        [
            "static int mode = 0;",
            "static float z = 0.5;",
            body1,
            f"if (mode % 3 == 0) {{ mode = mode + 1; }} else if ({draw(bools(hs, 1))}) {{ mode = 0; }}",
            f"z' = {draw(floats(hs, 2))};",
            f"a1' = (-a1 + (mode == 1 ? 1.0 : 0.0)) / G + {draw(floats(hs, 1))} * 0.0;",
        ]
    )
    act_scope = Scope(["sv_f", "a0", "a1"], ["sv_i"], ["sv_b"], ["sv_a"], [], mates=True)
    act0 = f"a0' = (-a0 + a1) / G + {draw(floats(act_scope, 2))};"
    act1 = f"a2' = {draw(floats(Scope(['a2', 'a1', 'sv_f'], ['sv_i'], ['sv_b']), 2))};"
    ts = Scope(["sv_f", "a0", "a1", "a2", "tl"], ["sv_i", "ti"], ["sv_b"], ["sv_a"], [], mates=True)
    body3 = draw(statements(ts, {"tl": "float", "ti": "int"}))
    target_code = "\n".join(
        [
            "float tl = sv_f;",
            "int ti = sv_i;",
            body3,
            f"t_u = tl + {draw(floats(ts, 2))};",
            f"t_w = float(ti) * {draw(floats(ts, 1))};",
        ]
    )
    ts1 = Scope(["sv_f", "a0", "a1", "a2"], ["sv_i"], ["sv_b"], ["sv_a"], [], mates=True)
    t1 = f"t_u1 = {draw(floats(ts1, 2))};"
    return {
        "dd": 1,
        "name": "random_model",
        "platform": "gmd-robot",
        "cycle": 0.02,
        "team_size": 3,
        "parameters": {"G": 0.25},
        "states": [
            {"name": "sv_f", "class": "sensor_var"},
            {"name": "sv_i", "class": "sensor_var", "type": "int"},
            {"name": "sv_b", "class": "sensor_var", "type": "bool"},
            {"name": "sv_a", "class": "sensor_var", "type": "float[4]"},
            {"name": "sv_m", "class": "sensor_var", "type": "int[2][3]"},
            {"name": "a1", "class": "activation"},
            {"name": "a0", "class": "activation", "init": 1.0, "public": True},
            {"name": "a2", "class": "activation", "init": 0.5},
            {"name": "t_u", "class": "target", "actuator": "u"},
            {"name": "t_w", "class": "target", "actuator": "w"},
            {"name": "t_u1", "class": "target", "actuator": "u"},
        ],
        "processors": [
            {
                "name": "filt",
                "kind": "sensor_filter",
                "reads": ["ir", "ball_angle", "ball_dist", "odo_x", "robot_id", "ball_seen"],
                "writes": ["sv_f", "sv_i", "sv_b", "sv_a", "sv_m"],
                "code": filter_code,
            },
            {
                "name": "top",
                "kind": "higher_activation",
                "level": 1,
                "reads": ["sv_f", "sv_i", "sv_b", "sv_a", "sv_m", "a1"],
                "writes": ["a1"],
                "code": higher_code,
            },
            {
                "name": "act0",
                "kind": "elementary_activation",
                "behavior": "b0",
                "reads": ["sv_f", "sv_i", "sv_b", "sv_a", "a0", "a1", "mates.a0"],
                "writes": ["a0"],
                "code": act0,
            },
            {
                "name": "act1",
                "kind": "elementary_activation",
                "behavior": "b1",
                "reads": ["sv_f", "sv_i", "sv_b", "a2", "a1"],
                "writes": ["a2"],
                "code": act1,
            },
            {
                "name": "tgt0",
                "kind": "elementary_target",
                "behavior": "b0",
                "reads": ["sv_f", "sv_i", "sv_b", "sv_a", "a0", "a1", "a2", "mates.a0"],
                "writes": ["t_u", "t_w"],
                "code": target_code,
            },
            {
                "name": "tgt1",
                "kind": "elementary_target",
                "behavior": "b1",
                "reads": ["sv_f", "sv_i", "sv_b", "sv_a", "a0", "a1", "a2", "mates.a0"],
                "writes": ["t_u1"],
                "code": t1,
            },
        ],
    }
