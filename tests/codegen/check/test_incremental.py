"""The incremental checker gives exactly the answers of a fresh check, edit after edit."""

import copy
from pathlib import Path

import pytest
import yaml

from backend.bench.check import measure
from codegen.check import Checker
from codegen.model.synthetic import synthetic_model

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"

EDITS = [
    ("keep_goal", "u_keep = clamp(K_U * theta, -U_MAX, U_MAX);\nw_keep = -H * phi;"),  # drops a read
    ("keep_goal", "u_keep = thetta;\nw_keep = 0.0;"),  # unknown name
    ("goal_line", "phi = atan2(ir[6] - ir[7], IR_BASE)"),  # syntax error
    ("goalie", "f_keep = 1.0; f_avoid = 0.0; f_home = a_keep;"),  # reads an activation it does not list
    (
        "keep_goal",
        "u_keep = clamp(K_U * theta, -U_MAX, U_MAX);\nw_keep = -H * phi - dy * u_keep * sinc(phi);",
    ),
]


def test_edits_match_a_fresh_check():
    doc = yaml.safe_load((EXAMPLES / "goalkeeper.yaml").read_text())
    live = Checker()
    live.check(doc)
    for name, code in EDITS:
        edited = copy.deepcopy(doc)
        next(p for p in edited["processors"] if p["name"] == name)["code"] = code
        incremental = live.edit_code(name, code)
        fresh = Checker().check(edited)
        assert incremental.to_json() == fresh.to_json(), name
        doc = edited


def test_edit_of_an_unknown_processor_asks_for_the_whole_draft():
    live = Checker()
    assert live.edit_code("keep_goal", "x = 1;") is None
    live.check(yaml.safe_load((EXAMPLES / "goalkeeper.yaml").read_text()))
    assert live.edit_code("no_such_processor", "x = 1;") is None


@pytest.mark.parametrize("n", [30, 200])
def test_synthetic_models_are_valid_and_the_bench_reports(n):
    figures = measure(n, repeats=2)
    assert figures["processors"] == len(synthetic_model(n)["processors"])
    assert figures["cold_check_ms"] > 0 and figures["edit_recheck_ms"] > 0


def _declare(doc, **state):
    doc["states"].append(state)


def _retype(name, type_):
    def edit(doc):
        next(s for s in doc["states"] if s["name"] == name)["type"] = type_

    return edit


def _drop_state(name):
    def edit(doc):
        doc["states"] = [s for s in doc["states"] if s["name"] != name]

    return edit


DECLARATION_EDITS = [
    lambda doc: _declare(doc, name="spare", **{"class": "sensor_var"}),  # named by no body
    _retype("theta", "int"),  # keep_goal and goalie read it
    _retype("theta", "float"),  # and back
    lambda doc: doc["parameters"].update(K_U=2),  # an int now
    lambda doc: doc["parameters"].pop("U_MAX"),  # keep_goal's name is unknown, with a suggestion
    lambda doc: doc["parameters"].update(U_MAX=1.5),
    _drop_state("phi"),
    lambda doc: doc.update(team_size=3),
]


def test_declaration_edits_match_a_fresh_check():
    doc = yaml.safe_load((EXAMPLES / "goalkeeper.yaml").read_text())
    live = Checker()
    live.check(doc)
    for i, edit in enumerate(DECLARATION_EDITS):
        doc = copy.deepcopy(doc)
        edit(doc)
        assert live.check(doc).to_json() == Checker().check(doc).to_json(), i


def test_a_new_state_keeps_the_elaborations_of_the_bodies_that_do_not_name_it():
    doc = synthetic_model(30)
    live = Checker()
    first = live.check(doc)
    before = dict(live._last.elaborations)
    edited = copy.deepcopy(doc)
    _declare(edited, name="spare", **{"class": "sensor_var"})
    target = edited["processors"][0]
    target["code"] += "spare = 1.0;\n"
    target["writes"].append("spare")
    again = live.check(edited)
    assert first.ok and again.ok
    after = live._last.elaborations
    assert after[target["name"]] is not before[target["name"]]
    assert all(after[name] is before[name] for name in before if name != target["name"])
