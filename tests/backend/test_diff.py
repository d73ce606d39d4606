"""backend/diff.py: the structural diff used for review."""

from __future__ import annotations

import copy

from hypothesis import given, settings
from hypothesis import strategies as st

from backend.diff import code_diff, diff_documents
from tests.backend.conftest import sample_document


def test_identical_documents():
    diff = diff_documents(sample_document(), sample_document())
    assert diff["identical"] is True and diff["layout_only"] is False and diff["layout_changed"] is False
    assert diff["processors"] == {"added": [], "removed": [], "changed": []}


def test_processors_added_removed_changed():
    old = sample_document()
    new = copy.deepcopy(old)
    new["processors"].append({"name": "keep_act", "kind": "elementary_activation", "code": "a' = -a;\n"})
    new["processors"][0]["reads"] = ["ir"]
    diff = diff_documents(old, new)
    assert diff["processors"]["added"] == ["keep_act"]
    [changed] = diff["processors"]["changed"]
    assert changed["changes"] == [{"field": "reads", "old": [], "new": ["ir"]}]
    assert changed["code_diff"] is None
    back = diff_documents(new, old)
    assert back["processors"]["removed"] == ["keep_act"]


def test_code_changes_come_as_a_unified_diff():
    old = sample_document(code="a = 1;\nb = 2;\nc = 3;\n")
    new = sample_document(code="a = 1;\nb = 20;\nc = 3;\n")
    [changed] = diff_documents(old, new)["processors"]["changed"]
    assert changed["changes"] == []
    assert changed["code_diff"].splitlines() == [
        "--- a/filter",
        "+++ b/filter",
        "@@ -1,3 +1,3 @@",
        " a = 1;",
        "-b = 2;",
        "+b = 20;",
        " c = 3;",
    ]


def test_code_without_final_newline():
    assert code_diff("p", "a", "b").endswith("+b\n")


def test_states_and_parameters():
    old = sample_document(parameters={"GAMMA": 0.1, "H": 2.0})
    new = sample_document(parameters={"GAMMA": 0.2, "K": 1.0})
    new["states"][0]["unit"] = "rad"
    diff = diff_documents(old, new)
    assert diff["parameters"] == {
        "added": {"K": 1.0},
        "removed": {"H": 2.0},
        "changed": [{"field": "GAMMA", "old": 0.1, "new": 0.2}],
    }
    assert diff["states"]["changed"] == [
        {"name": "x", "changes": [{"field": "unit", "old": None, "new": "rad"}]}
    ]


def test_layout_only_and_mixed_changes():
    old = sample_document(layout={"filter": [0, 0]})
    moved = sample_document(layout={"filter": [100, 40]})
    assert diff_documents(old, moved)["layout_only"] is True
    moved_and_edited = sample_document(code="x = 5;\n", layout={"filter": [100, 40]})
    diff = diff_documents(old, moved_and_edited)
    assert diff["layout_only"] is False and diff["layout_changed"] is True


def test_other_top_level_fields():
    diff = diff_documents(sample_document(cycle=0.02), sample_document(cycle=0.01))
    assert diff["other"] == [{"field": "cycle", "old": 0.02, "new": 0.01}]
    assert diff["layout_only"] is False


def test_unnamed_and_duplicate_entries_are_compared_by_position():
    old = {"processors": [{"name": "p", "code": "a"}, {"name": "p", "code": "b"}, {"code": "c"}]}
    new = {"processors": [{"name": "p", "code": "a"}, {"name": "p", "code": "B"}, {"code": "C"}]}
    changed = [c["name"] for c in diff_documents(old, new)["processors"]["changed"]]
    assert changed == ["#1", "#2"]


# Leaves that Python's == tells apart exactly as their JSON does (unlike 1, 1.0 and True).
json_values = st.recursive(
    st.none() | st.booleans() | st.text(max_size=5),
    lambda children: (
        st.lists(children, max_size=3) | st.dictionaries(st.text(max_size=5), children, max_size=3)
    ),
    max_leaves=20,
)
documents = st.dictionaries(
    st.sampled_from(["name", "processors", "states", "parameters", "layout", "cycle"]),
    json_values,
    max_size=6,
)


@settings(max_examples=200, deadline=None)
@given(documents, documents)
def test_any_two_documents_can_be_diffed(old, new):
    diff = diff_documents(old, new)
    assert diff_documents(old, old)["identical"] is True
    assert diff["identical"] == (old == new)
    reported = diff["layout_changed"] or diff["other"]
    for section in ("processors", "states", "parameters"):
        reported = reported or any(diff[section][part] for part in ("added", "removed", "changed"))
    assert bool(reported) != diff["identical"], diff
    if diff["layout_only"]:
        assert {k: v for k, v in old.items() if k != "layout"} == {
            k: v for k, v in new.items() if k != "layout"
        }
