"""The monitor target: monitor.json describes the trace vector exactly as Program.trace_layout() lays it out."""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from codegen.targets.monitor import FORMAT, FORMAT_VERSION, render
from tests.codegen.models import checked, example, example_program

REPO = Path(__file__).resolve().parents[3]

ARRAYS = """
dd: 1
name: arrays
platform: gmd-robot
cycle: 0.05
parameters: {FAR: .inf, K: 2}
states:
  - {name: grid, class: sensor_var, type: "float[3][3]", unit: m, range: [0.0, .inf], doc: "a <b>grid</b>"}
  - {name: n_near, class: sensor_var, type: int, public: true}
processors:
  - name: scan
    kind: sensor_filter
    reads: [ir]
    writes: [grid, n_near]
    code: |
      static float[2] last;
      static int seen = 0;
      for (int i = 0; i < 3; i += 1) {
        for (int j = 0; j < 3; j += 1) { grid[i][j] = ir[i] * j; }
      }
      last[0] = ir[0];
      seen += 1;
      n_near = seen + K;
"""


def monitor_of(program) -> dict:
    files = render(program)
    assert [f.path for f in files] == ["monitor.json"]
    return json.loads(files[0].content)


def test_offsets_are_contiguous_and_match_the_trace_layout():
    for program in (example_program("goalkeeper"), checked(yaml.safe_load(ARRAYS))):
        monitor = monitor_of(program)
        slots = program.trace_layout()
        states = monitor["states"]
        assert [s["name"] for s in states] == [t.name for t in slots]
        assert [s["class"] for s in states] == [t.cls for t in slots]
        assert [s["offset"] for s in states] == [t.offset for t in slots]
        assert [s["processor"] for s in states] == [t.processor for t in slots]
        offset = 0
        for s in states:
            assert s["offset"] == offset, s["name"]
            assert s["size"] >= 1
            offset += s["size"]
        assert monitor["length"] == offset


def test_every_traceable_state_is_described():
    program = example_program("goalkeeper")
    monitor = monitor_of(program)
    by_name = {s["name"]: s for s in monitor["states"]}
    assert set(by_name) == {s.name for s in program.states} | {"goalie.mode"}
    assert by_name["phi"] == {
        "name": "phi",
        "class": "sensor_var",
        "type": "float",
        "base": "float",
        "dims": [],
        "unit": "rad",
        "range": None,
        "processor": "goal_line",
        "offset": by_name["phi"]["offset"],
        "size": 1,
        "public": False,
        "doc": "heading against the goal line (counter-clockwise positive)",
        "integrated": False,
    }
    assert by_name["ir"]["size"] == 8 and by_name["ir"]["range"] == [0.04, 1.2]
    assert by_name["ir"]["class"] == "sensor" and by_name["ir"]["processor"] is None
    assert by_name["u"]["class"] == "actuator" and by_name["u"]["processor"] == "superposition"
    assert by_name["a_keep"]["public"] and by_name["a_keep"]["integrated"]
    mode = by_name["goalie.mode"]
    assert (mode["class"], mode["type"], mode["processor"]) == ("local", "int", "goalie")


def test_header_names_model_revision_cycle_and_format():
    program = example_program("goalkeeper")
    monitor = monitor_of(program)
    assert monitor["format"] == FORMAT == "dd-designer.monitor"
    assert monitor["format_version"] == FORMAT_VERSION == 1
    assert (monitor["model"], monitor["revision"], monitor["cycle"]) == ("goalkeeper", program.revision, 0.02)
    assert {p["name"]: p["value"] for p in monitor["parameters"]}["GAMMA"] == 0.1


def test_the_layout_hash_changes_with_the_trace_layout_only():
    doc = example("goalkeeper")
    base = monitor_of(checked(doc))["layout_hash"]
    assert len(base) == 16
    doc["parameters"]["GAMMA"] = 0.3
    doc["states"][0]["doc"] = "changed"
    assert monitor_of(checked(doc))["layout_hash"] == base
    doc["states"].append({"name": "extra", "class": "sensor_var"})
    doc["processors"][0]["writes"].append("extra")
    doc["processors"][0]["code"] += "extra = 1.0;\n"
    assert monitor_of(checked(doc))["layout_hash"] != base


def test_arrays_statics_and_infinities():
    program = checked(yaml.safe_load(ARRAYS))
    text = render(program)[0].content
    monitor = json.loads(text)  # strict JSON: no Infinity literal
    assert "Infinity" not in text
    by_name = {s["name"]: s for s in monitor["states"]}
    grid = by_name["grid"]
    assert (grid["type"], grid["dims"], grid["size"], grid["range"]) == (
        "float[3][3]",
        [3, 3],
        9,
        [0.0, "inf"],
    )
    assert grid["doc"] == "a <b>grid</b>"
    assert by_name["scan.last"]["size"] == 2 and by_name["scan.last"]["class"] == "local"
    assert by_name["scan.seen"]["type"] == "int"
    assert {p["name"]: p["value"] for p in monitor["parameters"]} == {"FAR": "inf", "K": 2}
    assert monitor["cycle"] == 0.05


def test_monitor_json_agrees_with_the_python_controllers_monitor_table():
    # The simulator decodes traces with the controller's MONITOR, the dashboard with monitor.json.
    from codegen.targets.python import monitor_table

    for program in (example_program("goalkeeper"), checked(yaml.safe_load(ARRAYS))):
        ours = monitor_of(program)["states"]
        theirs = monitor_table(program)
        assert len(ours) == len(theirs)
        for a, b in zip(ours, theirs, strict=True):
            for key in ("name", "class", "type", "unit", "processor", "offset"):
                assert a[key] == b[key], (a["name"], key)
