"""No text of a model reaches generated code except through the checked IR.

Hostile names are rejected by the checker; names that collide with a Python or C++ keyword,
builtin, standard name or macro are mangled the same way in both targets; docs and units only
reach comments (sanitised) or Python literals (repr); compilation has a time limit.
"""

from __future__ import annotations

import copy
import subprocess
from pathlib import Path

import pytest

from codegen.check import check_document
from codegen.targets import cpp, python
from codegen.targets.comment import comment_lines
from codegen.targets.cpp.build import CompileError, run_compiler
from codegen.targets.cpp.verify import verify
from codegen.targets.mangle import mangle, reserved
from tests.codegen.models import base

HOSTILE_NAMES = [
    'x"; import os',
    "a\nb",
    "__import__",
    "_private",
    "a b",
    "x*/y",
    "#include",
    "x'",
    "é",
    "a" * 65,
    "__class__",
]
SENTINEL = Path("/tmp/dd-designer-security-sentinel")
HOSTILE_TEXT = (
    'evil */ int x; /* """ \'\'\' \\\n#include <cstdlib>\n__import__("os").system("touch '
    f'{SENTINEL}")\r\n}} std::system("touch {SENTINEL}"); // \\'
)


@pytest.mark.parametrize("name", HOSTILE_NAMES)
@pytest.mark.parametrize("where", ["state", "processor", "parameter", "model"])
def test_hostile_names_are_rejected(name, where):
    doc = base()
    if where == "state":
        doc["states"][0]["name"] = name
    elif where == "processor":
        doc["processors"][0]["name"] = name
    elif where == "parameter":
        doc["parameters"][name] = 1.0
    else:
        doc["name"] = name
    result = check_document(doc)
    assert not result.ok
    assert result.program is None


# Names a model may use that are keywords, builtins or standard names in a target.
COLLIDING = [
    "step",
    "class",
    "def",
    "lambda",
    "None",
    "True",
    "self",
    "std",
    "main",
    "delete",
    "new",
    "template",
]
COLLIDING += ["print", "list", "len", "range", "errno", "NULL", "INFINITY", "sa_handler", "int32_t", "ddrt"]
COLLIDING += ["trace", "cycle_count", "params"]


def colliding_model() -> dict:
    doc = base()
    doc["name"] = "template"
    doc["parameters"] = {"delete": 0.1, "NULL": 3}
    names = iter(COLLIDING)
    renames = {}
    for s in doc["states"]:
        renames[s["name"]] = next(names)
        s["name"] = renames[s["name"]]
    doc["states"][2]["public"] = True
    for p in doc["processors"]:
        renames_p = {p["name"]: next(names)}
        p["name"] = renames_p[p["name"]]
        p["reads"] = [renames.get(r, r) for r in p["reads"]]
        p["writes"] = [renames.get(w, w) for w in p["writes"]]
    code = {
        0: "static int print = 1; float list = ball_dist; {s} = list + float(print);",
        1: "{f} = {s} > 1.0 ? 1.0 : 0.0;",
        2: "{a}' = (-{a} + {f}) / delete + float(NULL) * 0.0;",
        3: "int len = 2; {t} = {s} * float(len);",
    }
    for i, p in enumerate(doc["processors"]):
        p["code"] = code[i].format(s=renames["s"], f=renames["f"], a=renames["a"], t=renames["t"])
    doc["doc"] = HOSTILE_TEXT
    doc["states"][0]["doc"] = HOSTILE_TEXT
    doc["states"][0]["unit"] = 'm"); x("'
    doc["processors"][0]["doc"] = HOSTILE_TEXT
    return doc


def test_mangle_is_consistent_and_collision_free():
    for name in COLLIDING:
        assert mangle(name) == "_k_" + name
        assert name in reserved()
    assert mangle("phi") == "phi"


def test_comment_lines_cannot_end_a_comment():
    for line in comment_lines(HOSTILE_TEXT):
        assert "*/" not in line and "\n" not in line and "\r" not in line
        assert not line.endswith("\\")
        assert all(ord(ch) >= 32 for ch in line)


def test_colliding_names_and_hostile_text_compile_import_and_agree():
    SENTINEL.unlink(missing_ok=True)
    doc = colliding_model()
    result = check_document(copy.deepcopy(doc))
    assert result.ok, [str(d) for d in result.diagnostics]
    program = result.program
    for f in python.render(program) + cpp.render(program):
        # model text appears only in comment lines (or, in Python, inside repr() literals)
        for line in f.content.splitlines():
            at = line.find(SENTINEL.name)
            if at >= 0:
                mark = "#" if f.path.endswith((".py", ".txt")) else "//"
                assert mark in line[:at], (f.path, line)
    report = verify(program, cycles=50, seed=1)
    assert report.ok
    from codegen.targets.python import load_controller

    ctl = load_controller(program)()
    ctl.step({"ball_dist": 2.0})
    assert ctl.get("step") == 2.0 + 1.0  # the state named `step`: list + float(print)
    assert ctl.get("ball_seen") is False
    unit = next(m["unit"] for m in ctl.MONITOR if m["name"] == "step")
    assert unit == 'm"); x("'
    assert not SENTINEL.exists()


def test_hostile_extension_implementation_names_are_refused():
    doc = base()
    doc["platform"] = {
        "dd_platform": 1,
        "name": "evil",
        "sensors": [{"name": "ball_dist"}],
        "actuators": [{"name": "u"}],
        "functions": [
            {
                "name": "f",
                "params": ["float"],
                "returns": "float",
                "python": "__import__('os').system",
                "cpp": 'std::system("x"); double g',
            }
        ],
    }
    doc["processors"][0]["code"] = "s = f(ball_dist);"
    result = check_document(doc)
    assert not result.ok
    messages = " ".join(d.message for d in result.diagnostics)
    assert "functions[0].python" in messages and "functions[0].cpp" in messages

    # The targets refuse them too, should a platform ever bypass the checker's validation.
    doc["platform"]["functions"][0].update(python="f_impl", cpp="f_impl")
    program = check_document(doc).program
    hostile = program.platform.functions[0].model_copy(
        update={"python": "__import__('os').system", "cpp": 'std::system("x"); double g'}
    )
    program.platform = program.platform.model_copy(update={"functions": [hostile]})
    with pytest.raises(ValueError):
        python.render(program)
    with pytest.raises(ValueError):
        cpp.render(program)


def test_compilation_has_a_time_limit(tmp_path):
    (tmp_path / "slow.cpp").write_text(
        "template <int N> struct F { static constexpr long v = F<N - 1>::v + F<N - 2>::v; };\n"
        "template <> struct F<1> { static constexpr long v = 1; };\n"
        "template <> struct F<0> { static constexpr long v = 0; };\n"
        "long x = F<40>::v;\n"
    )
    with pytest.raises(CompileError, match="longer than"):
        run_compiler(["-std=c++17", "-c", "slow.cpp", "-o", "slow.o"], tmp_path, timeout=0.01)


def test_macro_list_covers_the_headers():
    """Every macro of the headers generated code includes is mangled (the list is current)."""
    src = "".join(
        f"#include <{h}>\n"
        for h in ["cmath", "cstdint", "array", "cstring", "cstddef", "limits", "chrono", "cstdio", "cstdlib"]
    )
    src += "".join(f"#include <{h}>\n" for h in ["sys/socket.h", "netinet/in.h", "netinet/tcp.h", "poll.h"])
    out = subprocess.run(
        ["g++", "-std=c++17", "-dM", "-E", "-x", "c++", "-"],
        input=src,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    from codegen.model.names import identifier_problem

    macros = {line.split()[1].split("(")[0] for line in out.splitlines() if line.startswith("#define")}
    usable = {m for m in macros if identifier_problem(m) is None}
    missing = usable - reserved()
    assert not missing, f"regenerate codegen/targets/cpp/macros.txt: {sorted(missing)[:20]}"
