import textwrap

import pytest

from sim.document import ScenarioError
from sim.scenario import load_scenario, scenario_path
from sim.shots import on_target

GOOD = """\
field: msl-2000
seconds: 10
teams:
  - name: blue
    model: examples/goalkeeper.yaml
    robots:
      - pose: [-4.05, 0.0, -1.57]
"""


def write(tmp_path, text, name="scenario.yaml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def error_of(path):
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    return info.value


def test_a_good_file_loads_with_defaults(tmp_path):
    scenario, field = load_scenario(write(tmp_path, GOOD))
    assert scenario.cycle == 0.02 and scenario.seed == 0 and scenario.noise is True
    assert scenario.teams[0].controller == "python" and scenario.comm.loss == 0.0
    assert field.name == "msl-2000"


@pytest.mark.parametrize(
    ("change", "where", "expected"),
    [
        (("seconds: 10\n", ""), "seconds", "required field is missing"),
        (("seconds: 10", "seconds: -1"), "seconds", "greater than 0"),
        (("[-4.05, 0.0, -1.57]", "[-4.05, 0.0]"), "teams[0].robots[0].pose[2]", "missing"),
        (("model: examples", "modle: examples"), "teams[0].modle", "unknown field"),
        (
            ("    model: examples/goalkeeper.yaml\n", "    model: x\n    controller: java\n"),
            "teams[0].controller",
            "python",
        ),
        (("name: blue", "name: red"), "teams[0].name", "expected one of the field's teams"),
        (("field: msl-2000", "field: msl-1999"), "", "no such field file"),
    ],
)
def test_errors_name_the_file_the_field_and_what_was_expected(tmp_path, change, where, expected):
    path = write(tmp_path, GOOD.replace(*change))
    error = error_of(path)
    text = str(error)
    assert "msl-1999" in text if where == "" else str(path) in text
    assert where in text and expected in text
    assert "Traceback" not in text


def test_every_problem_is_reported_not_only_the_first(tmp_path):
    path = write(tmp_path, GOOD.replace("seconds: 10", "seconds: x\nseed: y"))
    error = error_of(path)
    assert [where for where, _ in error.problems] == ["seconds", "seed"]
    assert len(str(error).splitlines()) == 2


def test_a_yaml_syntax_error_gives_the_line(tmp_path):
    text = str(error_of(write(tmp_path, GOOD + "  - [unclosed\n")))
    assert "line" in text and "not valid YAML" in text


def test_a_bad_field_file_is_named(tmp_path):
    write(tmp_path, "name: mine\nlength: 9\nwidth: 5\nwalls: []\nneutral_points: [[0, 0]]\n", "mine.yaml")
    path = write(tmp_path, GOOD.replace("field: msl-2000", "field: ./mine.yaml"))
    error = error_of(path)
    assert error.file.endswith("mine.yaml") and "goals: required field is missing" in str(error)


def test_shots_may_be_a_plain_list_aimed_at_the_first_teams_goal(tmp_path):
    path = write(tmp_path, GOOD + "shots:\n  - {from: [-2, 0], to: [-4.5, 0.5], speed: 3}\n")
    scenario, _ = load_scenario(path)
    assert scenario.shots.goal == "blue" and scenario.shots.entries[0].start == (-2.0, 0.0)
    path = write(tmp_path, GOOD + "shots: {goal: green, list: [{from: [-2, 0], to: [-4.5, 0], speed: 3}]}\n")
    assert "shots.goal" in str(error_of(path))


def test_the_shipped_scenarios_load():
    penalty, field = load_scenario(scenario_path("penalty"))
    assert [t.name for t in penalty.teams] == ["blue"] and penalty.teams[
        0
    ].model == "examples/goalkeeper.yaml"
    shots = penalty.shots.entries
    assert 25 <= len(shots) <= 40
    goal = field.goal_of("blue")
    assert all(on_target(s, goal, 0.11, field.post_radius) for s in shots)
    distances = [((s.start[0] + 4.5) ** 2 + s.start[1] ** 2) ** 0.5 for s in shots]
    assert min(distances) == pytest.approx(2.0, abs=1e-3) and max(distances) == pytest.approx(5.0, abs=1e-3)
    assert min(s.speed for s in shots) == 2.0 and max(s.speed for s in shots) == 5.0
    aims = sorted({s.to[1] for s in shots})
    assert aims[0] <= -0.75 and aims[-1] >= 0.75
    match, _ = load_scenario(scenario_path("match-4v4"))
    assert [len(t.robots) for t in match.teams] == [4, 4]
    models = [r.model or t.model for t in match.teams for r in t.robots]
    assert models.count("examples/goalkeeper.yaml") == 2 and models.count("examples/field_player.yaml") == 6
