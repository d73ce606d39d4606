"""The incremental checker gives exactly the answers of a fresh check, edit after edit."""

import copy
from pathlib import Path

import pytest
import yaml

from backend.bench.check import measure
from codegen.check import Checker
from codegen.model.synthetic import synthetic_model

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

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
