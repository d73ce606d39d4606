"""sim.controllers: models found next to the scenario or in the repository, checked once, one class
per model, team parameter overrides, and the monitor the engine names faulty states with."""

from pathlib import Path

import pytest

from codegen.targets.cpp import build
from sim.controllers import controller_factory, expand_monitor, resolve_model
from sim.document import ScenarioError
from sim.fault import state_name
from tests.sim.conftest import make_scenario, team

ROOT = Path(__file__).resolve().parents[2]


def python_target_available() -> bool:
    try:
        from codegen.targets.python import load_controller  # noqa: F401
    except ImportError:
        return False
    return True


needs_python_target = pytest.mark.skipif(not python_target_available(), reason="no Python target yet")


def test_models_resolve_next_to_the_scenario_first(tmp_path):
    (tmp_path / "examples").mkdir()
    local = tmp_path / "examples" / "goalkeeper.yaml"
    local.write_text("dd: 1\n")
    assert resolve_model("examples/goalkeeper.yaml", tmp_path / "s.yaml") == local
    assert resolve_model("examples/goalkeeper.yaml", None) == ROOT / "examples" / "goalkeeper.yaml"
    assert resolve_model("examples/none.yaml", tmp_path / "s.yaml") is None


def test_expanded_monitor_has_one_entry_per_trace_element():
    class Generated:
        TRACE_SIZE = 5

    layout = [
        {"name": "ir", "class": "sensor", "offset": 0},
        {"name": "a_keep", "class": "activation", "offset": 3},
        {"name": "goalie.mode", "class": "local", "offset": 4},
    ]
    monitor = expand_monitor(layout, Generated)
    assert [s["name"] for s in monitor["states"]] == ["ir[0]", "ir[1]", "ir[2]", "a_keep", "goalie.mode"]
    assert state_name(monitor, 3) == "a_keep" and monitor["layout"] is layout


@needs_python_target
def test_one_class_per_model_and_team_overrides():
    scenario, _ = make_scenario(
        [
            team("blue", [[-4.0, 0.0, 0.0], {"pose": [-2.0, 0.0, 0.0], "model": "examples/field_player.yaml"}],
                 parameters={"H": 3.5, "V_MAX": 0.7}),
            team("yellow", [[4.0, 0.0, 0.0], [3.0, 1.0, 0.0]]),
        ]
    )  # fmt: skip
    factory = controller_factory(scenario, None)
    blue, yellow = scenario.teams
    keeper, player = factory(blue, 0), factory(blue, 1)
    other, other2 = factory(yellow, 0), factory(yellow, 1)
    assert type(keeper) is type(other) is type(other2)  # generated once for the goalkeeper model
    assert type(player) is not type(keeper)
    assert keeper.params["H"] == 3.5 and "V_MAX" not in keeper.params
    assert player.params["V_MAX"] == 0.7
    assert other.params["H"] == 2.0  # the model's default: overrides belong to their team
    assert any(s["class"] == "activation" for s in keeper.monitor["states"])
    assert len(keeper.monitor["states"]) == len(keeper.trace())


def test_cpp_compile_failure_is_a_scenario_error(monkeypatch):
    # A compiler that fails on everything (`false` exits 1): a build the cache cannot answer.
    monkeypatch.setattr(build, "COMPILER", "false")
    scenario, _ = make_scenario([team("blue", [[-4.0, 0.0, 0.0]], controller="cpp")])
    with pytest.raises(
        ScenarioError, match=r"teams\[0\]\.controller: the generated C\+\+ of goalkeeper did not"
    ):
        controller_factory(scenario, "x.yaml")


def test_a_team_pinned_to_another_revision_is_refused():
    from codegen.check import content_hash
    from codegen.model.loading import read_structured

    revision = content_hash(read_structured(ROOT / "examples" / "goalkeeper.yaml"))
    scenario, _ = make_scenario([team("blue", [[-4.0, 0.0, 0.0]], revision="0123abcd")])
    with pytest.raises(
        ScenarioError, match=rf"teams\[0\]\.revision: .*goalkeeper.yaml is revision {revision[:12]}"
    ):
        controller_factory(scenario, "x.yaml")
    pinned, _ = make_scenario([team("blue", [[-4.0, 0.0, 0.0]], revision=revision[:10])])
    if python_target_available():
        keeper = controller_factory(pinned, "x.yaml")(pinned.teams[0], 0)
        assert keeper.REVISION.startswith(revision[:10]) and keeper.params["H"] == 2.0
