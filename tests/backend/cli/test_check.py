"""The `dd-designer check` and `schedule` contracts, run as the real console script."""

import json
import subprocess
import sys
from pathlib import Path

import yaml

from tests.codegen.models import base

ROOT = Path(__file__).resolve().parents[3]


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "backend", *args], capture_output=True, text=True, cwd=ROOT, timeout=60
    )


def test_check_json_on_the_example():
    out = run("check", "examples/goalkeeper.yaml", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["ok"] is True
    assert [e["kind"] for e in data["schedule"]][:4] == ["sensor_filter"] * 4
    assert data["schedule"][4] == {"processor": "goalie", "kind": "higher_activation", "level": 1}


def test_check_fails_with_exit_1_and_lists_errors(tmp_path):
    doc = base()
    doc["processors"][0]["code"] = "s = nope;"
    f = tmp_path / "broken.yaml"
    f.write_text(yaml.safe_dump(doc))
    human = run("check", str(f))
    assert human.returncode == 1 and "E110" in human.stdout and "Traceback" not in human.stderr
    data = json.loads(run("check", str(f), "--json").stdout)
    assert data["ok"] is False and data["diagnostics"][0]["line"] == 1


def test_check_of_garbage_file_is_a_diagnostic_not_a_traceback(tmp_path):
    f = tmp_path / "garbage.yaml"
    f.write_text(": : :\n\t- [")
    out = run("check", str(f), "--json")
    assert out.returncode == 1 and "Traceback" not in out.stderr
    assert json.loads(out.stdout)["diagnostics"][0]["code"] == "E000"


def test_schedule_prints_reasons():
    out = run("schedule", "examples/goalkeeper.yaml")
    assert out.returncode == 0
    assert "ball_bearing" in out.stdout and "after goal_line (writes phi)" in out.stdout
    assert "superposition" in out.stdout.splitlines()[-2]
