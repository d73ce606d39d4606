"""`dd-designer sim`: the --json contract, bad scenarios and models (exit 2), controller faults (exit 1)."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from backend.cli import main
from sim.trace import read_trace
from tests.sim.drivers import Faulty

ROOT = Path(__file__).resolve().parents[2]
PENALTY = ROOT / "sim" / "scenarios" / "penalty.yaml"


def python_target_available() -> bool:
    try:
        from codegen.targets.python import load_controller  # noqa: F401
    except ImportError:
        return False
    return True


def sim(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "backend", "sim", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )


def write_scenario(tmp_path: Path, **changes) -> Path:
    document = yaml.safe_load(PENALTY.read_text())
    document.update(changes)
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(document))
    return path


@pytest.mark.skipif(not python_target_available(), reason="the Python target has not landed yet")
def test_json_contract_on_the_penalty_scenario(tmp_path):
    trace = tmp_path / "penalty.npz"
    done = sim(str(PENALTY.relative_to(ROOT)), "--seconds", "2", "--json", "--trace", str(trace))
    assert done.returncode == 0, done.stderr
    metrics = json.loads(done.stdout)
    assert {"seconds", "cycles", "wall_s", "realtime_factor", "score", "shots"} <= set(metrics)
    assert set(metrics["shots"]) >= {"total", "on_target", "saved", "goals"}
    assert metrics["seconds"] == pytest.approx(2.0)
    assert metrics["cycles"] == 100
    assert metrics["wall_s"] > 0 and metrics["realtime_factor"] > 0
    assert set(metrics["score"]) == {"blue"} and isinstance(metrics["score"]["blue"], int)
    assert read_trace(trace)["poses"].shape == (100, 1, 3)
    assert "\r[" not in done.stderr  # no progress bar when stderr is not a terminal


def test_bad_scenario_names_the_file_and_the_field(tmp_path):
    path = write_scenario(tmp_path, seconds=-3, cycle="fast")
    done = sim(str(path), "--json")
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert f"{path}: seconds:" in done.stderr
    assert f"{path}: cycle:" in done.stderr
    assert done.stdout == ""


def test_missing_model_names_the_scenario_field(tmp_path):
    path = write_scenario(tmp_path)
    document = yaml.safe_load(path.read_text())
    document["teams"][0]["model"] = "examples/no-such-keeper.yaml"
    path.write_text(yaml.safe_dump(document))
    done = sim(str(path))
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "teams[0].model" in done.stderr and "no-such-keeper.yaml" in done.stderr


def test_model_with_errors_names_the_model_file_and_its_diagnostics(tmp_path):
    model = yaml.safe_load((ROOT / "examples" / "goalkeeper.yaml").read_text())
    model["platform"] = "no-such-platform"
    model_path = tmp_path / "keeper.yaml"
    model_path.write_text(yaml.safe_dump(model))
    path = write_scenario(tmp_path)
    document = yaml.safe_load(path.read_text())
    document["teams"][0]["model"] = "keeper.yaml"  # relative to the scenario file
    path.write_text(yaml.safe_dump(document))
    done = sim(str(path))
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert f"{model_path.resolve()}: E002: platform 'no-such-platform' not found" in done.stderr


def test_unknown_parameter_override_is_reported(tmp_path):
    path = write_scenario(tmp_path)
    document = yaml.safe_load(path.read_text())
    document["teams"][0]["parameters"] = {"H": 3.0, "NO_SUCH_GAIN": 1.0}
    path.write_text(yaml.safe_dump(document))
    done = sim(str(path))
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert "teams[0].parameters.NO_SUCH_GAIN: not a parameter of the model" in done.stderr
    assert "parameters.H:" not in done.stderr


@pytest.mark.parametrize(
    ("how", "what"),
    [("nan-state", "state u = nan"), ("raise", "raised ZeroDivisionError"), ("nan-u", "actuator u")],
)
def test_controller_fault_is_reported_and_the_trace_kept(tmp_path, monkeypatch, capsys, how, what):
    # The fault path needs a controller that fails on purpose, so the factory is replaced in-process.
    monkeypatch.setattr("backend.cli.sim.controller_factory", lambda *a: lambda team, i: Faulty(30, how))
    trace = tmp_path / "fault.npz"
    code = main(["sim", str(PENALTY), "--seconds", "2", "--json", "--trace", str(trace)])
    out, err = capsys.readouterr()
    assert code == 1
    assert "controller of blue robot 0 at cycle 30" in err and what in err
    assert str(trace) in err
    metrics = json.loads(out)
    assert metrics["fault"]["cycle"] == 30 and metrics["cycles"] == 30
    saved = read_trace(trace)
    assert saved["poses"].shape[0] == 30 and saved["meta"]["fault"]["robot"] == 0
    assert np.isfinite(saved["states"]).all()


def test_fault_without_trace_option_still_saves_one(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr("backend.cli.sim.controller_factory", lambda *a: lambda team, i: Faulty(5, "raise"))
    monkeypatch.chdir(tmp_path)
    assert main(["sim", str(PENALTY), "--seconds", "1"]) == 1
    assert "penalty-fault.npz" in capsys.readouterr().err
    assert read_trace(tmp_path / "penalty-fault.npz")["time"].shape == (5,)


def cpp_wrapper_available() -> bool:
    try:
        from codegen.targets.cpp.controller import load_cpp_controller  # noqa: F401
    except ImportError:
        return False
    return True


@pytest.mark.skipif(not (python_target_available() and cpp_wrapper_available()), reason="no C++ wrapper yet")
def test_python_and_cpp_controllers_give_the_same_match_trace(tmp_path):
    from backend.cli.sim import prepare

    traces = {}
    for kind in ("python", "cpp"):
        engine = prepare("match-4v4", seconds=3.0, controller=kind, trace=tmp_path / f"{kind}.npz")
        result = engine.run()
        assert result.fault is None
        traces[kind] = read_trace(result.trace_path)
        # Python controllers on the Python blackboard, C++ ones on the native kernel's.
        assert [team.layouts is not None for team in engine.teams] == [kind == "cpp"] * 2
    py, cpp = traces["python"], traces["cpp"]
    assert py["poses"].shape == (150, 8, 3)
    assert np.abs(np.diff(py["poses"][:, :, :2], axis=0)).sum() > 1.0  # the robots do move
    for name in ("poses", "ball", "score", "active", "states"):
        assert np.array_equal(py[name], cpp[name], equal_nan=True), name


def test_progress_bar_only_on_a_terminal(monkeypatch, capsys):
    from tests.sim.drivers import Constant

    monkeypatch.setattr("backend.cli.sim.controller_factory", lambda *a: lambda team, i: Constant())
    assert main(["sim", str(PENALTY), "--seconds", "2"]) == 0
    out, err = capsys.readouterr()
    assert "\r[" not in err and "simulated 2.00 s in 100 cycles" in out
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    assert main(["sim", str(PENALTY), "--seconds", "2"]) == 0
    err = capsys.readouterr().err
    assert "\r[###############...............]  50%  cycle 50/100" in err
    assert err.rstrip().endswith("100%  cycle 100/100")
