"""The Dask executor: with the settings' dask_scheduler (DD_DASK_SCHEDULER) naming a LocalCluster on loopback, a simulation job
runs on the cluster's worker process, through the same job function as local workers."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
import yaml
from websockets.sync.client import connect

from backend.app import create_app
from backend.jobs.executor import DASK_TOPIC, DaskExecutor
from tests.backend.conftest import examples_dir
from tests.backend.live_server import LiveServer, token_for

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address="127.0.0.1:0"
    ) as local:
        yield local


def test_a_simulation_job_runs_on_the_dask_cluster(cluster, settings, db):
    app = create_app(replace(settings, dask_scheduler=cluster.scheduler_address), database=db)
    token = token_for(db, "olga")
    keeper = yaml.safe_load((examples_dir() / "goalkeeper.yaml").read_text())
    with LiveServer(app) as server, server.client(token) as client:
        assert isinstance(app.state.jobs.executor, DaskExecutor)
        model = client.post("/api/models", json={"document": keeper}).json()
        # paced at twice real time: a second of wall time, so that progress events can be watched
        params = {"scenario": "penalty", "seconds": 2.0, "seed": 3, "stream": False, "speed": 2.0}
        job = client.post(f"/api/models/{model['id']}/jobs", json={"kind": "simulate", "params": params})
        assert job.status_code == 202, job.text
        events = []
        headers = {"Authorization": f"Bearer {token}"}
        with connect(f"{server.ws}/ws/jobs/{job.json()['id']}", additional_headers=headers) as ws:
            while not events or events[-1]["state"] not in ("succeeded", "failed"):
                events.append(json.loads(ws.recv(timeout=90)))
        # Progress from the Dask worker reached the job row while it ran.
        assert any(e["state"] == "running" and (e["message"] or "").startswith("cycle ") for e in events), (
            events
        )
        finished = client.get(f"/api/jobs/{job.json()['id']}").json()
        assert finished["state"] == "succeeded", finished
        assert finished["result"]["cycles"] == 100
        assert {a["name"] for a in finished["artifacts"]} == {"metrics.json", "trace.npz"}
        trace = client.get(next(a["url"] for a in finished["artifacts"] if a["name"] == "trace.npz"))
        assert trace.status_code == 200 and trace.content[:2] == b"PK"  # a numpy .npz (a zip)

    # It ran on the cluster's worker: that worker logged the job's progress with the scheduler.
    with distributed.Client(cluster.scheduler_address, set_as_default=False) as client:
        events = [message for _time, message in client.get_events(DASK_TOPIC)]
    mine = [e for e in events if e["job"] == job.json()["id"]]
    assert mine[0]["progress"] == 0.0 and mine[-1]["progress"] == 1.0
    assert any(e["message"].startswith("cycle ") for e in mine)
