"""The team protocol target: the Python and the C++ codec produce the generated test vectors' bytes."""

from __future__ import annotations

import copy
import importlib.util
import json
import math
import shutil
import struct
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from codegen.targets.mangle import mangle
from codegen.targets.protocol import layout, render
from codegen.targets.protocol.layout import HEADER_SIZE, cpp_members, version_of
from tests.codegen.models import checked, example

REPO = Path(__file__).resolve().parents[3]

MIXED = """
dd: 1
name: mixed
platform: gmd-robot
states:
  - {name: seen, class: sensor_var, type: bool, public: true}
  - {name: hits, class: sensor_var, type: int, public: true}
  - {name: dist, class: sensor_var, public: true}
  - {name: cycle, class: sensor_var, public: true}    # a Message header member in C++
  - {name: new, class: sensor_var, type: int, public: true}  # a C++ keyword
  - {name: hidden, class: sensor_var}
processors:
  - name: see
    kind: sensor_filter
    reads: [ball_seen, ball_dist]
    writes: [seen, hits, dist, cycle, new, hidden]
    code: |
      seen = ball_seen;
      hits = ball_seen ? 1 : 0;
      dist = ball_dist;
      cycle = 1.0;
      new = 2;
      hidden = 3.0;
"""


def no_public_doc() -> dict:
    doc = example("goalkeeper")
    for s in doc["states"]:
        s.pop("public", None)
    return doc


MODELS = {
    "goalkeeper": lambda: example("goalkeeper"),
    "field_player": lambda: example("field_player"),
    "mixed": lambda: yaml.safe_load(MIXED),
    "no_public": no_public_doc,
}


@pytest.fixture(scope="module", params=sorted(MODELS))
def generated(request, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp(f"protocol-{request.param}")
    for f in render(checked(MODELS[request.param]())):
        (out / f.path).write_text(f.content)
    return out


def load_codec(folder: Path):
    spec = importlib.util.spec_from_file_location(f"protocol_{folder.name}", folder / "protocol.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses and typing look modules up by name
    spec.loader.exec_module(module)
    return module


def bits(x: float) -> int:
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def same_values(a: dict, b: dict) -> bool:
    """Equal, with floats compared bit for bit (so -0.0 differs from 0.0)."""
    if a.keys() != b.keys():
        return False
    return all(
        bits(a[k]) == bits(b[k]) if isinstance(a[k], float) else (type(a[k]) is type(b[k]) and a[k] == b[k])
        for k in a
    )


# --- Python ---------------------------------------------------------------------------------


def test_python_codec_gives_the_vector_bytes(generated: Path):
    codec = load_codec(generated)
    vectors = json.loads((generated / "protocol_vectors.json").read_text())
    assert vectors["version"] == codec.VERSION and vectors["size"] == codec.SIZE
    assert len(vectors["messages"]) >= 8
    for m in vectors["messages"]:
        data = codec.encode(m["robot_id"], m["cycle"], m["values"])
        assert data.hex() == m["hex"]
        robot_id, cycle, values = codec.decode(bytes.fromhex(m["hex"]))
        assert (robot_id, cycle) == (m["robot_id"], m["cycle"])
        assert same_values(values, m["values"]), (values, m["values"])


def test_layout_is_header_then_fields_in_public_order():
    program = checked(yaml.safe_load(MIXED))
    lay = layout(program)
    assert [f.name for f in lay.fields] == ["seen", "hits", "dist", "cycle", "new"]
    assert [(f.offset, f.size) for f in lay.fields] == [(16, 1), (17, 4), (21, 8), (29, 8), (37, 4)]
    assert lay.size == 41
    # Header members and C++ keywords are renamed in the C++ struct only.
    assert [f.member for f in lay.fields] == ["seen", "hits", "dist", "_k_cycle", "_k_new"]
    codec_src = next(f.content for f in render(program) if f.path == "protocol.hpp")
    assert "std::int32_t _k_new;" in codec_src and "double _k_cycle;" in codec_src


def test_cpp_members_are_mangled_like_every_target_and_never_collide():
    assert cpp_members(["new", "new_", "x"]) == {"new": mangle("new"), "new_": "new_", "x": "x"}
    assert mangle("new") == "_k_new"
    assert cpp_members(["robot_id", "cycle"]) == {"robot_id": "_k_robot_id", "cycle": "_k_cycle"}


def test_a_model_without_public_states_has_a_header_only_protocol():
    codec = _codec_from(checked(no_public_doc()))
    assert codec.FIELDS == ()
    assert codec.SIZE == HEADER_SIZE == 16
    assert codec.decode(codec.encode(3, 99, {})) == (3, 99, {})


def test_decode_rejects_other_messages_with_a_clear_error(generated: Path):
    codec = load_codec(generated)
    values = {f.name: {"float": 0.25, "int": -3, "bool": True}[f.type] for f in codec.FIELDS}
    good = codec.encode(2, 5, values)
    with pytest.raises(codec.ProtocolError, match=f"has {codec.SIZE} bytes, got {codec.SIZE - 1}"):
        codec.decode(good[:-1])
    with pytest.raises(codec.ProtocolError, match=f"got {codec.SIZE + 1}"):
        codec.decode(good + b"\0")
    with pytest.raises(codec.ProtocolError, match="not a team message: magic"):
        codec.decode(b"XXTP" + good[4:])
    other = struct.pack("<I", (codec.VERSION + 1) % 2**32)
    with pytest.raises(
        codec.ProtocolError, match=r"version 0x\w{8}, expected 0x\w{8}: .*other public states"
    ):
        codec.decode(good[:4] + other + good[8:])
    for f in codec.FIELDS:
        if f.type == "bool":
            bad = bytearray(good)
            bad[f.offset] = 2
            with pytest.raises(codec.ProtocolError, match=f"{f.name!r} has type bool, got byte 2"):
                codec.decode(bytes(bad))


def test_encode_rejects_values_that_do_not_fit():
    program = checked(yaml.safe_load(MIXED))
    codec = _codec_from(program)
    ok = {"seen": True, "hits": 3, "dist": 1.5, "cycle": 2.0, "new": 4}
    assert codec.decode(codec.encode(1, 2, {**ok, "extra": "ignored"}))[2] == ok
    with pytest.raises(codec.ProtocolError, match="missing public states: dist"):
        codec.encode(1, 2, {k: v for k, v in ok.items() if k != "dist"})
    with pytest.raises(codec.ProtocolError, match=r"'hits' has type int, got 2\.5"):
        codec.encode(1, 2, {**ok, "hits": 2.5})
    with pytest.raises(codec.ProtocolError, match="'hits' has type int, got 2147483648"):
        codec.encode(1, 2, {**ok, "hits": 2**31})
    with pytest.raises(codec.ProtocolError, match=r"'dist' has type float, got '1\.5'"):
        codec.encode(1, 2, {**ok, "dist": "1.5"})
    with pytest.raises(codec.ProtocolError, match="'seen' has type bool, got 2"):
        codec.encode(1, 2, {**ok, "seen": 2})
    with pytest.raises(codec.ProtocolError, match="robot_id must be an integer"):
        codec.encode(-1, 2, ok)
    with pytest.raises(codec.ProtocolError, match="cycle must be an integer"):
        codec.encode(1, 2**32, ok)
    with pytest.raises(codec.ProtocolError, match="'seen' has type bool, got '1'"):
        codec.encode(1, 2, {**ok, "seen": "1"})
    # An integral float is a fine int; numpy numbers (as the simulator may hold them) are fine.
    assert codec.decode(codec.encode(1, 2, {**ok, "hits": 7.0}))[2]["hits"] == 7
    import numpy as np

    numpy_values = {
        "seen": np.bool_(True),
        "hits": np.int32(-4),
        "dist": np.float64(0.5),
        "cycle": 1,
        "new": 0,
    }
    assert codec.decode(codec.encode(1, 2, numpy_values))[2] == {**numpy_values, "seen": True}


_codecs: dict[str, object] = {}


def _codec_from(program):
    """The generated Python codec of a program, imported once per revision."""
    if program.revision not in _codecs:
        folder = Path(tempfile.mkdtemp(prefix="protocol-"))
        for f in render(program):
            (folder / f.path).write_text(f.content)
        _codecs[program.revision] = load_codec(folder)
        shutil.rmtree(folder)
    return _codecs[program.revision]


@settings(max_examples=200, deadline=None)
@given(
    robot_id=st.integers(0, 2**32 - 1),
    cycle=st.integers(0, 2**32 - 1),
    seen=st.booleans(),
    hits=st.integers(-(2**31), 2**31 - 1),
    new=st.integers(-(2**31), 2**31 - 1),
    dist=st.floats(allow_nan=False),
    cyc=st.floats(allow_nan=False),
)
def test_python_codec_round_trips_and_agrees_with_the_reference(robot_id, cycle, seen, hits, new, dist, cyc):
    program = checked(yaml.safe_load(MIXED))
    codec = _codec_from(program)
    values = {"seen": seen, "hits": hits, "dist": dist, "cycle": cyc, "new": new}
    data = codec.encode(robot_id, cycle, values)
    assert data == layout(program).encode(robot_id, cycle, values)
    assert len(data) == codec.SIZE
    r, c, back = codec.decode(data)
    assert (r, c) == (robot_id, cycle) and same_values(back, values)


def test_nan_and_infinities_travel_as_doubles():
    program = checked(yaml.safe_load(MIXED))
    codec = _codec_from(program)
    values = {"seen": False, "hits": 0, "dist": math.inf, "cycle": math.nan, "new": 0}
    back = codec.decode(codec.encode(0, 0, values))[2]
    assert back["dist"] == math.inf and math.isnan(back["cycle"])


# --- the version ----------------------------------------------------------------------------


def test_version_changes_with_the_public_layout_and_only_with_it():
    base = example("goalkeeper")
    v0 = layout(checked(base)).version

    def version_after(change) -> int:
        doc = copy.deepcopy(base)
        change(doc)
        return layout(checked(doc)).version

    def state(doc, name):
        return next(s for s in doc["states"] if s["name"] == name)

    # Not the layout: code, docs, parameters, units, non-public states, the model name.
    assert version_after(lambda d: d.update(name="keeper2")) == v0
    assert version_after(lambda d: d["parameters"].update(GAMMA=0.2)) == v0
    assert version_after(lambda d: state(d, "a_keep").update(doc="changed", unit="1")) == v0
    assert version_after(lambda d: state(d, "a_home").update(doc="changed")) == v0
    assert version_after(lambda d: d["processors"][0].update(doc="changed")) == v0
    # The layout: another public state, a public state fewer.
    assert version_after(lambda d: state(d, "a_home").update(public=True)) != v0
    assert version_after(lambda d: state(d, "a_keep").pop("public")) != v0
    # Names, types and order, each on its own.
    fields = [("a", "float"), ("b", "int"), ("c", "bool")]
    v = version_of(fields)
    assert v == version_of(list(fields))
    assert version_of([("a", "float"), ("c", "bool"), ("b", "int")]) != v
    assert version_of([("a", "float"), ("b", "float"), ("c", "bool")]) != v
    assert version_of([("x", "float"), ("b", "int"), ("c", "bool")]) != v
    assert len({version_of([]), version_of(fields[:1]), v}) == 3
    assert 0 <= v < 2**32


# --- C++ ------------------------------------------------------------------------------------

GXX = shutil.which("g++")


def _cpp_value(field: dict, value) -> str:
    if field["type"] == "float":
        return f"from_bits(0x{bits(value):016x}ull)"
    if field["type"] == "int":
        return f"static_cast<std::int32_t>({value}ll)"
    return "true" if value else "false"


def _cpp_print(field: dict, member: str) -> str:
    if field["type"] == "float":
        return f'std::printf(" %016llx", static_cast<unsigned long long>(to_bits(d.{member})));'
    if field["type"] == "int":
        return f'std::printf(" %ld", static_cast<long>(d.{member}));'
    return f'std::printf(" %d", d.{member} ? 1 : 0);'


def cpp_vector_check(vectors: dict, members: dict[str, str]) -> str:
    """A C++ program that encodes and decodes every vector and prints what it got."""
    fields = vectors["fields"]
    cases = []
    for m in vectors["messages"]:
        expected = ", ".join(f"0x{b:02x}" for b in bytes.fromhex(m["hex"]))
        sets = "".join(
            f"        m.{members[f['name']]} = {_cpp_value(f, m['values'][f['name']])};\n" for f in fields
        )
        prints = "".join(f"        {_cpp_print(f, members[f['name']])}\n" for f in fields)
        cases.append(
            "    {\n"
            "        dd_protocol::Message m{};\n"
            f"        m.robot_id = {m['robot_id']}u;\n"
            f"        m.cycle = {m['cycle']}u;\n"
            f"{sets}"
            "        std::uint8_t buf[dd_protocol::SIZE + 4];\n"
            '        std::printf("enc "); hex(buf, dd_protocol::encode(m, buf, sizeof buf));\n'
            f"        static const std::uint8_t expected[] = {{{expected}}};\n"
            "        dd_protocol::Message d{};\n"
            "        bool ok = dd_protocol::decode(expected, sizeof expected, &d);\n"
            '        std::printf("dec %d %lu %lu", ok ? 1 : 0, static_cast<unsigned long>(d.robot_id), '
            "static_cast<unsigned long>(d.cycle));\n"
            f"{prints}"
            '        std::printf("\\n");\n'
            "    }\n"
        )
    bool_offsets = [f["offset"] for f in fields if f["type"] == "bool"]
    bad_bool = (
        f'    bad = good; bad[{bool_offsets[0]}] = 2; report("bool byte 2", dd_protocol::decode(bad.data(), n, &d));\n'
        if bool_offsets
        else ""
    )
    return f"""#include "protocol.hpp"

#include <cstdio>
#include <cstring>
#include <vector>

static double from_bits(unsigned long long b) {{
    double v;
    std::uint64_t u = b;
    std::memcpy(&v, &u, sizeof v);
    return v;
}}

static std::uint64_t to_bits(double v) {{
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
}}

static void hex(const std::uint8_t* p, std::size_t n) {{
    for (std::size_t i = 0; i < n; ++i) std::printf("%02x", p[i]);
    std::printf("\\n");
}}

static void report(const char* what, bool accepted) {{
    std::printf("reject %s %s\\n", what, accepted ? "ACCEPTED" : "ok");
}}

int main() {{
    (void)from_bits;
    (void)to_bits;
{"".join(cases)}
    dd_protocol::Message m{{}};
    m.robot_id = 1u;
    std::vector<std::uint8_t> good(dd_protocol::SIZE + 1);
    std::printf("small cap %zu\\n", dd_protocol::encode(m, good.data(), dd_protocol::SIZE - 1));
    std::size_t n = dd_protocol::encode(m, good.data(), good.size());
    dd_protocol::Message d{{}};
    std::vector<std::uint8_t> bad = good;
    report("short", dd_protocol::decode(good.data(), n - 1, &d));
    report("long", dd_protocol::decode(good.data(), n + 1, &d));
    bad = good; bad[0] = 'X'; report("magic", dd_protocol::decode(bad.data(), n, &d));
    bad = good; bad[4] ^= 1; report("version", dd_protocol::decode(bad.data(), n, &d));
{bad_bool}    std::printf("good %d\\n", dd_protocol::decode(good.data(), n, &d) ? 1 : 0);
    return 0;
}}
"""


@pytest.mark.skipif(GXX is None, reason="g++ is not installed")
def test_cpp_codec_gives_the_vector_bytes(generated: Path):
    vectors = json.loads((generated / "protocol_vectors.json").read_text())
    codec = load_codec(generated)
    program_fields = [f.name for f in codec.FIELDS]
    assert program_fields == [f["name"] for f in vectors["fields"]]
    members = cpp_members(program_fields)
    source = generated / "check_vectors.cpp"
    source.write_text(cpp_vector_check(vectors, members))
    exe = generated / "check_vectors"
    subprocess.run(
        [GXX, "-std=c++17", "-Wall", "-Wextra", "-Werror", "-O2", "-o", str(exe), str(source)],
        check=True,
        capture_output=True,
        text=True,
        timeout=120,
    )
    lines = subprocess.run(
        [str(exe)], check=True, capture_output=True, text=True, timeout=30
    ).stdout.splitlines()
    messages = vectors["messages"]
    for i, m in enumerate(messages):
        assert lines[2 * i] == f"enc {m['hex']}", f"message {i}: C++ encodes other bytes"
        want = [f"dec 1 {m['robot_id']} {m['cycle']}"]
        for f in vectors["fields"]:
            v = m["values"][f["name"]]
            want.append(f"{bits(v):016x}" if f["type"] == "float" else str(int(v)))
        assert lines[2 * i + 1] == " ".join(want), f"message {i}: C++ decodes other values"
    rest = lines[2 * len(messages) :]
    assert rest[0] == "small cap 0"
    rejects = [line for line in rest if line.startswith("reject")]
    expected = 5 if any(f["type"] == "bool" for f in vectors["fields"]) else 4
    assert len(rejects) == expected and all(line.endswith(" ok") for line in rejects), rejects
    assert rest[-1] == "good 1"


def test_the_version_is_computed_as_docs_generated_files_says():
    import hashlib

    program = checked(yaml.safe_load(MIXED))
    text = "dd-team-protocol/1\n" + "".join(f"{s.name}:{s.type.base}\n" for s in program.public)
    expected = int.from_bytes(hashlib.sha256(text.encode("utf-8")).digest()[:4], "little")
    assert layout(program).version == expected
    assert "dd-team-protocol/1" in (REPO / "docs" / "generated-files.md").read_text()
