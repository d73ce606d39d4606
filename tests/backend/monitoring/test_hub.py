"""Monitoring fan-out: an ingest source pushing 50 Hz frames to a real server, watched by a fast
and a slow client at once; the run list; malformed ingest messages; refused connections."""

from __future__ import annotations

import json
import math
import socket
import struct
import threading
import time
from dataclasses import replace

import pytest
import yaml
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from backend.app import create_app
from backend.messages import RunMessage
from backend.monitoring.hub import QUEUE_FRAMES, RunHub
from backend.monitoring.source import MonitorSource
from tests.backend.conftest import examples_dir
from tests.backend.live_server import LiveServer, token_for, wait_for

ROBOTS, WIDTH = 8, 100
DESCRIPTION = {
    "cycle": 0.02,
    "robots": [{"name": f"blue-{r}", "team": "blue", "width": WIDTH} for r in range(ROBOTS)],
}


@pytest.fixture
def server(app):
    with LiveServer(app) as live:
        yield live


@pytest.fixture
def token(db):
    return token_for(db, "sam")


def bearer(token: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


def states(k: int) -> list[list[float]]:
    return [[k + r / 10 + i / 1e4 for i in range(WIDTH)] for r in range(ROBOTS)]


class Watcher(threading.Thread):
    """A client of /ws/runs/NAME collecting every message; `delay` seconds between reads makes
    it slow. A slow one also has a tiny receive buffer and a client queue of one message, so that
    the kernel and the client library do not soak up what the server should be dropping."""

    def __init__(self, url: str, token: str, delay: float = 0.0):
        super().__init__(daemon=True)
        self.delay, self.messages = delay, []
        sock = None
        if delay:
            url += "?max_batch=1"
            sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            host, port = url.split("//")[1].split("/")[0].split(":")
            sock.connect((host, int(port)))
        self.ws = connect(
            url, additional_headers=bearer(token), sock=sock, max_queue=1 if delay else 16, max_size=None
        )

    def run(self):
        try:
            while True:
                message = json.loads(self.ws.recv(timeout=60))
                self.messages.append(message)
                if message["type"] == "end":
                    return
                time.sleep(self.delay)
        finally:
            self.ws.close()

    def frames(self) -> list[dict]:
        return [f for m in self.messages if m["type"] == "frames" for f in m["frames"]]


def test_fast_client_gets_every_frame_slow_client_gets_drops_counted(server, app, token):
    n_frames = 200  # 4 s at 50 Hz
    source = MonitorSource(f"{server.ws}/ws/ingest/bench-run", token=token)
    source.describe(DESCRIPTION)
    run = wait_for(lambda: (r := app.state.hub.get("bench-run")) and r.description and r)
    fast = Watcher(f"{server.ws}/ws/runs/bench-run", token)
    slow = Watcher(f"{server.ws}/ws/runs/bench-run", token, delay=0.1)
    fast.start()
    slow.start()
    wait_for(lambda: len(run.subscribers) == 2)
    subscribers = list(run.subscribers)
    with server.client(token) as client:
        [listed] = client.get("/api/runs").json()
        assert listed["name"] == "bench-run" and listed["clients"] == 2 and listed["robots"] == ROBOTS

    start = time.perf_counter()
    for k in range(n_frames):
        source.frame(k, k * 0.02, states(k))
        time.sleep(max(0.0, start + (k + 1) * 0.02 - time.perf_counter()))
    source.close()
    slow.delay = 0.0  # the stream is over: read the rest at once
    fast.join(timeout=60)
    slow.join(timeout=60)
    assert not fast.is_alive() and not slow.is_alive()

    for watcher in (fast, slow):
        assert watcher.messages[0] == {"type": "describe", "run": "bench-run", "description": DESCRIPTION}
        assert watcher.messages[-1] == {"type": "end", "run": "bench-run", "frames": n_frames}
        # Each message fits the model the browser's types are generated from (backend/messages.py).
        assert all(RunMessage.model_validate(m).root.type == m["type"] for m in watcher.messages)

    # The fast client: every frame, in order, nothing dropped, values intact.
    got = fast.frames()
    assert [f["seq"] for f in got] == list(range(n_frames))
    assert all(m["dropped"] == 0 for m in fast.messages if m["type"] == "frames")
    assert got[77]["cycle"] == 77 and got[77]["states"] == states(77)

    assert check_slow_watcher(slow, n_frames) > 0

    # The server never held more than its bound for either client; for the slow one it got there.
    high = sorted(s.high_water for s in subscribers)
    assert high[-1] == QUEUE_FRAMES and high[0] < QUEUE_FRAMES
    with server.client(token) as client:
        assert client.get("/api/runs").json() == []


def check_slow_watcher(slow: Watcher, n_frames: int) -> int:
    """What the slow client missed is exactly what the counters say, frame for frame; the drops."""
    batches = [m for m in slow.messages if m["type"] == "frames"]
    dropped = batches[-1]["dropped_total"]
    assert sum(m["dropped"] for m in batches) == dropped
    seen = -1
    for batch in batches:
        first = batch["frames"][0]["seq"]
        assert first == seen + 1 + batch["dropped"]
        seen = batch["frames"][-1]["seq"]
        assert [f["seq"] for f in batch["frames"]] == list(range(first, seen + 1))
    assert len(slow.frames()) + dropped == n_frames
    return dropped


def test_a_simulation_job_streams_its_run_to_a_fast_and_a_slow_client(server, app, db, token):
    keeper = yaml.safe_load((examples_dir() / "goalkeeper.yaml").read_text())
    with server.client(token) as client:
        model = client.post("/api/models", json={"document": keeper}).json()
        params = {"scenario": "penalty", "seconds": 4.0, "seed": 1, "speed": 1.0}
        job = client.post(
            f"/api/models/{model['id']}/jobs", json={"kind": "simulate", "params": params}
        ).json()
        assert job["run"] == f"job-{job['id']}"
        run = app.state.hub.get(job["run"])
        fast = Watcher(f"{server.ws}/ws/runs/{job['run']}", token)
        slow = Watcher(f"{server.ws}/ws/runs/{job['run']}", token, delay=0.15)
        fast.start()
        slow.start()
        subscribers = list(wait_for(lambda: len(run.subscribers) == 2 and run.subscribers))
        [listed] = wait_for(lambda: client.get("/api/runs").json())
        assert listed["model_id"] == model["id"] and listed["source"] == "job"
        done = wait_for(
            lambda: (
                (j := client.get(f"/api/jobs/{job['id']}").json())["state"] in ("succeeded", "failed") and j
            ),
            timeout=60,
        )
        slow.delay = 0.0
        fast.join(timeout=30)
        slow.join(timeout=30)
    assert done["state"] == "succeeded", done
    n_frames = done["result"]["cycles"]
    assert n_frames == 200 and {a["name"] for a in done["artifacts"]} == {"metrics.json", "trace.npz"}
    description = fast.messages[0]["description"]
    assert description["robots"][0]["team"] == "blue"
    width = description["robots"][0]["width"]
    assert len(description["robots"][0]["monitor"]["states"]) > 0
    got = fast.frames()
    assert [f["seq"] for f in got] == list(range(n_frames))
    assert [f["cycle"] for f in got] == list(range(n_frames)) and all(
        len(f["states"][0]) == width for f in got
    )
    assert check_slow_watcher(slow, n_frames) > 0
    assert max(s.high_water for s in subscribers) == QUEUE_FRAMES


def test_malformed_ingest_messages_get_an_error_and_the_stream_goes_on(server, token):
    with connect(f"{server.ws}/ws/ingest/bad", additional_headers=bearer(token)) as ws:
        ws.send(json.dumps({"robots": "eight"}))
        assert "description.robots" in json.loads(ws.recv(timeout=10))["error"]
        ws.send(json.dumps({"robots": [{"name": "r", "width": 2}]}))
        ws.send("not json")
        assert "JSON" in json.loads(ws.recv(timeout=10))["error"]
        ws.send(json.dumps({"cycle": 0, "time": 0.0, "states": [[1.0]]}))
        assert (
            json.loads(ws.recv(timeout=10))["error"] == "frame.states[0] must be null or a list of 2 numbers"
        )
        ws.send(json.dumps({"cycle": 0, "time": 0.0, "states": [[1.0, float("nan")]]}))
        assert "not JSON" in json.loads(ws.recv(timeout=10))["error"]
        ws.send(json.dumps({"frames": [{"cycle": 0, "time": 0.0, "states": [[1.0, 2.0]]}, {"cycle": -1}]}))
        assert "frames[1].cycle" in json.loads(ws.recv(timeout=10))["error"]
        ws.send(json.dumps({"cycle": 1, "time": 0.0, "states": [[1.0, 2.0]], "seq": 5}))
        assert "unknown members ['seq']" in json.loads(ws.recv(timeout=10))["error"]
        ws.send(json.dumps({"cycle": 1, "time": 0.02, "states": [[1.0, 2.0]]}))
        with connect(f"{server.ws}/ws/ingest/bad", additional_headers=bearer(token)) as second:
            with pytest.raises(ConnectionClosed) as closed:
                second.recv(timeout=10)
            assert closed.value.rcvd.code == 4409
        assert server.app.state.hub.get("bad").seq == 1  # only the good frame was published


def test_connections_without_rights_are_closed_with_a_reason(server, token):
    with connect(f"{server.ws}/ws/ingest/anon") as ws, pytest.raises(ConnectionClosed) as closed:
        ws.recv(timeout=10)
    assert closed.value.rcvd.code == 4401
    badly_named = f"{server.ws}/ws/ingest/bad%20name"
    with (
        connect(badly_named, additional_headers=bearer(token)) as ws,
        pytest.raises(ConnectionClosed) as closed,
    ):
        ws.recv(timeout=10)
    assert closed.value.rcvd.code == 4422
    url = f"{server.ws}/ws/runs/nothing"
    with connect(url, additional_headers=bearer(token)) as ws, pytest.raises(ConnectionClosed) as closed:
        ws.recv(timeout=10)
    assert closed.value.rcvd.code == 4404 and "no live run nothing" in closed.value.rcvd.reason


def test_hub_drops_oldest_frames_of_a_full_queue_and_counts_them():
    import asyncio

    async def scenario():
        run = RunHub().open("r", source="test")
        run.describe({"robots": [{"width": 1}]})
        sub = run.subscribe(capacity=3)
        assert json.loads(await sub.next_message())["type"] == "describe"
        for k in range(5):
            run.publish({"cycle": k, "time": k * 0.02, "sent": None, "states": [[float(k)]]})
        batch = json.loads(await sub.next_message())
        assert [f["seq"] for f in batch["frames"]] == [2, 3, 4]
        assert (batch["dropped"], batch["dropped_total"], sub.high_water) == (2, 2, 3)
        run.publish({"cycle": 5, "time": 0.1, "sent": None, "states": [[5.0]]})
        assert json.loads(await sub.next_message())["dropped"] == 0
        run.end()
        assert json.loads(await sub.next_message()) == {"type": "end", "run": "r", "frames": 6}
        assert await sub.next_message() is None

    asyncio.run(scenario())


def test_the_robot_programs_tcp_monitoring_stream_becomes_a_run(settings, db):
    """The C++ robot's `--monitor HOST:PORT` format: "DDMN", version, cycle, n, n doubles."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    app = create_app(replace(settings, ingest_port=port), database=db)  # DD_INGEST_PORT
    token = token_for(db, "sam")
    with LiveServer(app) as server:
        robot = socket.create_connection(("127.0.0.1", port))

        def frame(k: int) -> bytes:
            return struct.pack("<4sIII", b"DDMN", 1, k, 3) + struct.pack("<3d", k, 0.5, -1.0)

        robot.sendall(frame(0))
        run = wait_for(lambda: app.state.hub.get("robot-127.0.0.1"))
        watcher = Watcher(f"{server.ws}/ws/runs/robot-127.0.0.1", token)
        watcher.start()
        wait_for(lambda: len(run.subscribers) == 1)
        for k in range(1, 6):
            robot.sendall(frame(k))
        robot.sendall(struct.pack("<4sIII", b"DDMN", 1, 6, 3) + struct.pack("<3d", math.nan, 0, 0))  # skipped
        robot.sendall(frame(7))
        wait_for(lambda: run.seq == 7)
        robot.close()
        watcher.join(timeout=30)
    assert watcher.messages[0]["description"]["robots"] == [{"name": "robot-127.0.0.1", "width": 3}]
    got = watcher.frames()
    assert [f["cycle"] for f in got] == [1, 2, 3, 4, 5, 7]
    assert got[0]["states"] == [[1.0, 0.5, -1.0]]
    assert watcher.messages[-1]["type"] == "end"
