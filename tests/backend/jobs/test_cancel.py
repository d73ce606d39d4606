"""Cancelling jobs through a real server: a queued job at once, a running streaming simulation at
its next progress report (its run's watchers get the end), on local workers and on Dask; roles;
an ended job answers 409 with its state."""

from __future__ import annotations

import json
import threading
from dataclasses import replace

import pytest
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from backend.app import create_app
from backend.jobs.executor import DASK_TOPIC, DaskExecutor
from tests.backend.conftest import example_document
from tests.backend.live_server import LiveServer, token_for, wait_for

ENDED = ("succeeded", "failed", "cancelled")
# The penalty suite at real time runs about a minute (2,836 cycles of 20 ms): long enough to
# cancel it in, and a cancelled run shows it stopped early by the frames it got to.
LONG_RUN = {"scenario": "penalty", "seconds": 120.0, "seed": 1, "speed": 1.0}
PENALTY_CYCLES = 2836


def bearer(token: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


@pytest.fixture
def token(db):
    return token_for(db, "olga")


@pytest.fixture
def settings(settings):
    return replace(settings, job_workers=1)  # one worker: a second job waits in the queue


@pytest.fixture
def server(app):
    with LiveServer(app) as live:
        yield live


@pytest.fixture
def owner(server, token):
    with server.client(token) as client:
        yield client


@pytest.fixture
def model(owner) -> dict:
    response = owner.post("/api/models", json={"name": "keeper", "document": example_document("goalkeeper")})
    assert response.status_code == 201, response.text
    return response.json()


def start(client, model: dict, kind: str = "simulate", params: dict | None = None) -> dict:
    body = {"kind": kind, "params": params if params is not None else {}}
    response = client.post(f"/api/models/{model['id']}/jobs", json=body)
    assert response.status_code == 202, response.text
    return response.json()


def ended(client, job_id: int, timeout: float = 60) -> dict:
    def done():
        job = client.get(f"/api/jobs/{job_id}").json()
        return job if job["state"] in ENDED else None

    return wait_for(done, timeout=timeout)


def reported_a_cycle(client, job_id: int) -> dict:
    """The job once it runs and has made its first progress report from inside the simulation."""

    def running():
        job = client.get(f"/api/jobs/{job_id}").json()
        return job if job["state"] == "running" and (job["message"] or "").startswith("cycle ") else None

    return wait_for(running, timeout=60)


class JobWatcher(threading.Thread):
    """A client of /ws/jobs/ID collecting every event until the server closes the socket."""

    def __init__(self, url: str, token: str):
        super().__init__(daemon=True)
        self.events: list[dict] = []
        self.closed = False
        self.ws = connect(url, additional_headers=bearer(token))

    def run(self):
        try:
            while True:
                self.events.append(json.loads(self.ws.recv(timeout=90)))
        except ConnectionClosed:
            self.closed = True
        finally:
            self.ws.close()


class RunWatcher(threading.Thread):
    """A client of /ws/runs/NAME collecting every message until the end message."""

    def __init__(self, url: str, token: str):
        super().__init__(daemon=True)
        self.messages: list[dict] = []
        self.ws = connect(url, additional_headers=bearer(token), max_size=None)

    def run(self):
        try:
            while True:
                message = json.loads(self.ws.recv(timeout=90))
                self.messages.append(message)
                if message["type"] == "end":
                    return
        finally:
            self.ws.close()


def test_a_queued_job_is_cancelled_at_once(server, owner, model, token):
    running = start(owner, model, params={**LONG_RUN, "stream": False})
    reported_a_cycle(owner, running["id"])  # the only worker is busy
    queued = start(owner, model, kind="check")
    watcher = JobWatcher(f"{server.ws}/ws/jobs/{queued['id']}", token)
    watcher.start()

    answer = owner.post(f"/api/jobs/{queued['id']}/cancel")
    assert answer.status_code == 200, answer.text
    cancelled = answer.json()
    assert cancelled["state"] == "cancelled" and cancelled["error"] == "cancelled by olga"
    assert cancelled["finished_at"] is not None and cancelled["artifacts"] == []
    watcher.join(timeout=30)
    assert watcher.closed and [e["state"] for e in watcher.events][-1] == "cancelled", watcher.events

    # Cancelling it again: it has ended. The worker then runs the long job only, and it still works.
    again = owner.post(f"/api/jobs/{queued['id']}/cancel")
    assert again.status_code == 409 and again.json()["state"] == "cancelled"
    assert owner.post(f"/api/jobs/{running['id']}/cancel").status_code == 202
    assert ended(owner, running["id"])["state"] == "cancelled"
    after = start(owner, model, kind="check")
    assert ended(owner, after["id"])["state"] == "succeeded"
    assert owner.get(f"/api/jobs/{queued['id']}").json()["state"] == "cancelled"  # stayed so


def test_a_running_streaming_simulation_stops_at_its_next_report(server, app, owner, model, token, settings):
    job = start(owner, model, params=LONG_RUN)
    assert job["run"] == f"job-{job['id']}"
    jobs = JobWatcher(f"{server.ws}/ws/jobs/{job['id']}", token)
    jobs.start()
    wait_for(lambda: app.state.hub.get(job["run"]) and app.state.hub.get(job["run"]).attached, timeout=60)
    run = RunWatcher(f"{server.ws}/ws/runs/{job['run']}", token)
    run.start()
    reported_a_cycle(owner, job["id"])

    answer = owner.post(f"/api/jobs/{job['id']}/cancel")
    assert answer.status_code == 202, answer.text
    assert answer.json()["state"] == "running"
    assert answer.json()["message"] == "cancelling (requested by olga)"

    done = ended(owner, job["id"])
    assert done["state"] == "cancelled" and done["error"] == "cancelled by olga", done
    assert done["result"] is None and done["artifacts"] == []
    assert not [path for path in settings.blob_dir.rglob("*") if path.is_file()]  # nothing half-stored

    # The run's watcher got its end, far short of the whole suite: the run really stopped.
    run.join(timeout=30)
    end = run.messages[-1]
    assert end["type"] == "end", run.messages[-3:]
    assert 0 < end["frames"] < PENALTY_CYCLES / 2
    jobs.join(timeout=30)
    states = [e["state"] for e in jobs.events]
    assert jobs.closed and states[-1] == "cancelled" and "running" in states, jobs.events
    assert any(e["message"] == "cancelling (requested by olga)" for e in jobs.events)
    assert app.state.hub.get(job["run"]) is None


def test_cancelling_takes_the_editor_role(server, db, owner, model):
    job = start(owner, model, params={**LONG_RUN, "stream": False})
    tokens = {name: token_for(db, name) for name in ("eddie", "vera", "nobody")}
    for name, role in (("eddie", "editor"), ("vera", "viewer")):
        assert owner.put(f"/api/models/{model['id']}/members/{name}", json={"role": role}).status_code == 200
    url = f"/api/jobs/{job['id']}/cancel"
    with server.client(tokens["vera"]) as viewer, server.client(tokens["nobody"]) as stranger:
        refused = viewer.post(url)
        assert refused.status_code == 403 and "viewer" in refused.json()["detail"]
        assert stranger.post(url).status_code == 404
        assert stranger.post("/api/jobs/999999/cancel").status_code == 404
    with server.client() as anonymous:
        assert anonymous.post(url).status_code == 401
    assert owner.get(f"/api/jobs/{job['id']}").json()["state"] in ("queued", "running")
    with server.client(tokens["eddie"]) as editor:
        assert editor.post(url).status_code in (200, 202)
        done = ended(editor, job["id"])
    assert done["state"] == "cancelled" and done["error"] == "cancelled by eddie"


def test_cancelling_a_finished_job_answers_409_with_its_state(server, owner, model):
    job = start(owner, model, kind="check")
    assert ended(owner, job["id"])["state"] == "succeeded"
    answer = owner.post(f"/api/jobs/{job['id']}/cancel")
    assert answer.status_code == 409
    assert answer.json() == {"detail": f"job {job['id']} has ended already: succeeded", "state": "succeeded"}
    assert owner.get(f"/api/jobs/{job['id']}").json()["state"] == "succeeded"


# --- on a Dask cluster --------------------------------------------------------------------------


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address="127.0.0.1:0"
    ) as local:
        yield local


def test_a_running_job_on_dask_stops_at_its_next_report(cluster, settings, db, token):
    import distributed

    app = create_app(replace(settings, dask_scheduler=cluster.scheduler_address), database=db)
    with LiveServer(app) as server, server.client(token) as client:
        assert isinstance(app.state.jobs.executor, DaskExecutor)
        model = client.post("/api/models", json={"document": example_document("goalkeeper")}).json()
        job = start(client, model, params={**LONG_RUN, "stream": False})
        reported_a_cycle(client, job["id"])
        assert client.post(f"/api/jobs/{job['id']}/cancel").status_code == 202
        # "cancelled" only comes from the worker: its progress() raised JobCancelled.
        done = ended(client, job["id"])
        assert done["state"] == "cancelled" and done["error"] == "cancelled by olga", done
        assert done["result"] is None and done["artifacts"] == []
        assert done["progress"] < 0.5

    with distributed.Client(cluster.scheduler_address, set_as_default=False) as dask:
        mine = [m for _t, m in dask.get_events(DASK_TOPIC) if m["job"] == job["id"]]
        assert mine and max(m["progress"] for m in mine) < 0.5  # the worker stopped reporting early
        # The cancel flag went with the job.
        assert not distributed.Event(f"dd-job-cancel-{job['id']}", client=dask).is_set()
