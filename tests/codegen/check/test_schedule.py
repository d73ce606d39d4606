"""The static schedule: phases, levels, data dependencies, ties, and the reasons it gives."""

from codegen.check import check_document
from tests.codegen.models import add_filter, base


def order(doc):
    result = check_document(doc)
    assert result.ok, [str(d) for d in result.diagnostics]
    return [e.processor for e in result.schedule]


def test_phases_in_dual_dynamics_order():
    doc = base()
    doc["processors"].reverse()  # declaration order does not matter
    assert order(doc) == ["filt", "top", "act", "tgt", "superposition"]


def test_sensor_filters_follow_data_dependencies_not_names():
    doc = base()
    add_filter("a_last", ["z"], ["y"], "y = z * 2.0;", state_names=["y"])(doc)
    add_filter("z_first", ["ball_angle"], ["z"], "z = ball_angle;", state_names=["z"])(doc)
    names = order(doc)
    assert names.index("z_first") < names.index("a_last")
    entry = next(e for e in check_document(doc).schedule if e.processor == "a_last")
    assert "after z_first (writes z)" in entry.reason


def test_independent_processors_are_ordered_by_name():
    doc = base()
    add_filter("b_filter", [], ["y"], "y = 1.0;", state_names=["y"])(doc)
    add_filter("a_filter", [], ["z"], "z = 1.0;", state_names=["z"])(doc)
    names = order(doc)
    assert names[:3] == ["a_filter", "b_filter", "filt"]


def test_higher_levels_run_first():
    doc = base()
    doc["states"].append({"name": "g", "class": "activation"})
    doc["processors"].append(
        {
            "name": "boss",
            "kind": "higher_activation",
            "level": 3,
            "reads": ["s"],
            "writes": ["g"],
            "code": "g = s;",
        }
    )
    schedule = check_document(doc).schedule
    assert [e.processor for e in schedule][:3] == ["filt", "boss", "top"]
    assert [e.level for e in schedule][:3] == [0, 3, 1]
    assert "level 3" in schedule[1].reason


def test_schedule_is_deterministic():
    doc = base()
    add_filter("q", [], ["y"], "y = 1.0;", state_names=["y"])(doc)
    first = [e.to_json() for e in check_document(doc).schedule]
    for _ in range(3):
        assert [e.to_json() for e in check_document(doc).schedule] == first


def test_json_contract_shape():
    out = check_document(base()).to_json()
    assert set(out) == {"ok", "diagnostics", "schedule"}
    assert out["schedule"][-1] == {"processor": "superposition", "kind": "superposition", "level": None}
    assert all(set(e) == {"processor", "kind", "level"} for e in out["schedule"])
    doc = base()
    doc["processors"][0]["code"] = "s = nope;"
    (d,) = [d for d in check_document(doc).to_json()["diagnostics"] if d["severity"] == "error"]
    assert set(d) == {"severity", "code", "message", "processor", "state", "line", "column"}
