"""`dd-designer sim --stream`: a simulation started from the command line shows up as a live run."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.backend.live_server import LiveServer, token_for, wait_for
from tests.backend.monitoring.test_hub import Watcher

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture
def server(app):
    with LiveServer(app) as live:
        yield live


def sim(*args: str) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "backend", "sim", "penalty", *args],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def test_a_command_line_run_streams_to_the_dashboard(server, db):
    token = token_for(db, "cli")
    url = f"{server.ws}/ws/ingest/cli-run"
    process = sim("--seconds", "1.5", "--speed", "1", "--json", "--stream", url, "--token", token)
    try:
        with server.client(token) as http:
            wait_for(lambda: any(r["name"] == "cli-run" for r in http.get("/api/runs").json()), timeout=60)
        watcher = Watcher(f"{server.ws}/ws/runs/cli-run", token)
        watcher.start()
        out, err = process.communicate(timeout=120)
    finally:
        process.kill()
    watcher.join(timeout=30)
    assert process.returncode == 0, err
    assert json.loads(out)["cycles"] == 75
    (describe,) = [m for m in watcher.messages if m["type"] == "describe"]
    robot = describe["description"]["robots"][0]
    assert robot["team"] == "blue" and robot["width"] > 200  # the keeper's sensors, states and statics
    frames = watcher.frames()
    assert frames and watcher.messages[-1]["type"] == "end"
    cycles = [f["cycle"] for f in frames]
    assert cycles == list(range(cycles[0], cycles[0] + len(cycles)))  # joined late, then every cycle
    assert len(frames[-1]["states"][0]) == robot["width"]


def test_an_unreachable_service_is_a_clear_error():
    process = sim("--seconds", "0.1", "--stream", "ws://127.0.0.1:9/ws/ingest/nowhere")
    _out, err = process.communicate(timeout=120)
    assert process.returncode == 2
    assert "cannot stream to ws://127.0.0.1:9/ws/ingest/nowhere" in err and "Traceback" not in err
