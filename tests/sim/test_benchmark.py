"""Comparing behavior systems over seeds: the statistics, the parsing, and short real runs."""

import math

import pytest
import yaml

from sim.benchmark import Summary, System, compare, with_system
from sim.scenario import scenario_path


def test_summary_mean_spread_and_student_interval():
    s = Summary((1.0, 2.0, 3.0, 4.0))
    assert s.mean == 2.5
    assert s.spread == pytest.approx(math.sqrt(5 / 3))
    lo, hi = s.interval
    half = 3.182 * math.sqrt(5 / 3) / 2  # t(0.975, 3 degrees of freedom)
    assert (lo, hi) == pytest.approx((2.5 - half, 2.5 + half))
    assert Summary((0.7,)).interval == (0.7, 0.7)


def test_system_parsing():
    s = System.parse("examples/goalkeeper.yaml@K_U=2,H=1.5")
    assert s == System("examples/goalkeeper.yaml", {"K_U": 2.0, "H": 1.5})
    assert str(s) == "examples/goalkeeper.yaml@K_U=2,H=1.5"
    for bad in ("m.yaml@K_U", "m.yaml@K_U=fast"):
        with pytest.raises(ValueError, match="NAME=NUMBER"):
            System.parse(bad)


@pytest.fixture
def short_penalty(tmp_path):
    doc = yaml.safe_load(scenario_path("penalty").read_text())
    doc["shots"]["list"] = doc["shots"]["list"][:6]
    path = tmp_path / "short-penalty.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_keeper_against_standing_keeper_is_paired_by_seed(short_penalty):
    out = compare(
        short_penalty, System("examples/goalkeeper.yaml"), System("examples/standing_keeper.yaml"), 2
    )
    assert out["metric"] == "save rate" and out["seeds"] == 2
    a, b, d = out["a"]["values"], out["b"]["values"], out["difference"]["values"]
    assert len(a) == len(b) == 2 and all(0.0 <= x <= 1.0 for x in a + b)
    assert d == pytest.approx([x - y for x, y in zip(a, b, strict=True)])
    assert out["verdict"] in ("A is better", "B is better", "no clear difference")


def test_a_system_stands_in_for_the_replaced_model_only():
    doc = yaml.safe_load(scenario_path("match-4v4").read_text())
    system = System("examples/other.yaml", {"K_W": 1.0})
    out = with_system(doc, 1, "examples/field_player.yaml", system)
    blue, yellow = out["teams"]
    assert blue == doc["teams"][0]
    assert yellow["model"] == "examples/goalkeeper.yaml"  # the keeper stays
    assert [r.get("model") for r in yellow["robots"]] == [None] + ["examples/other.yaml"] * 3
    assert yellow["parameters"] == {"K_W": 1.0}
    assert doc["teams"][1]["robots"][1]["model"] == "examples/field_player.yaml"  # not changed in place


def test_a_match_counts_goals_of_both_teams():
    out = compare(
        scenario_path("match-4v4"),
        System("examples/field_player.yaml"),
        System("examples/field_player.yaml"),
        1,
        replace="examples/field_player.yaml",
        seconds=1.0,
    )
    assert out["metric"] == "goals"
    assert out["difference"]["values"] == [out["a"]["values"][0] - out["b"]["values"][0]]
