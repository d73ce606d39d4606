"""Jobs through a real server: lifecycle with artifacts, progress on /ws/jobs, roles, parameters,
a restart failing what a previous server left behind, a stop failing what is still running, time
limits."""

from __future__ import annotations

import hashlib
import io
import json
import math
import statistics
import zipfile
from dataclasses import replace

import pytest
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from backend.app import create_app
from backend.core.config import JobLimits, Settings
from backend.crud import models as crud_models
from backend.crud import users
from backend.jobs.limits import time_limit
from backend.jobs.service import STOPPED
from backend.jobs.spec import RESTARTED
from backend.models import Job
from codegen.model.synthetic import synthetic_model
from tests.backend.conftest import example_document
from tests.backend.live_server import LiveServer, token_for, wait_for

ORDER = {"queued": 0, "running": 1, "succeeded": 2, "failed": 2, "cancelled": 2}


@pytest.fixture
def server(app):
    with LiveServer(app) as live:
        yield live


@pytest.fixture
def owner(server, db):
    with server.client(token_for(db, "olga", admin=False)) as client:
        yield client


def create_model(client, document: dict, name: str = "keeper") -> dict:
    response = client.post("/api/models", json={"name": name, "document": document})
    assert response.status_code == 201, response.text
    return response.json()


def stored_model(db, owner: str, document: dict, name: str) -> dict:
    """A model stored directly, without the checker's run on save (seconds for thousands of
    processors); the jobs check it themselves."""
    with db.session(write=True) as session:
        user = users.get_by_name(session, owner)
        model, revision = crud_models.create_model(
            session, name=name, document=document, message="", author=user, check=None
        )
        return {"id": model.id, "head": revision.id}


def auth(client) -> dict[str, str]:
    """The client's Authorization header alone (httpx's defaults include Connection: keep-alive)."""
    return {"Authorization": client.headers["authorization"]}


def finished(client, job_id: int) -> dict:
    def done():
        job = client.get(f"/api/jobs/{job_id}").json()
        return job if job["state"] in ("succeeded", "failed") else None

    return wait_for(done, timeout=60)


def test_check_job_runs_in_the_background_and_its_files_download(server, db, owner):
    model = stored_model(db, "olga", synthetic_model(1000), name="big")
    created = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "check"})
    assert created.status_code == 202, created.text
    job = created.json()
    assert job["state"] == "queued" and job["revision_id"] == model["head"] and job["artifacts"] == []

    # Progress events until the job is done: states only move forward, progress never goes back.
    events = []
    with connect(f"{server.ws}/ws/jobs/{job['id']}", additional_headers=auth(owner)) as ws:
        while not events or events[-1]["state"] not in ("succeeded", "failed"):
            events.append(json.loads(ws.recv(timeout=60)))
    states = [e["state"] for e in events]
    assert states[-1] == "succeeded", events
    assert "running" in states, events  # the check of 1,000 processors takes about a second
    assert [ORDER[s] for s in states] == sorted(ORDER[s] for s in states)
    progress = [e["progress"] for e in events]
    assert progress == sorted(progress) and progress[-1] == 1.0

    done = owner.get(f"/api/jobs/{job['id']}").json()
    assert done["state"] == "succeeded" and done["error"] is None
    assert done["started_at"] <= done["finished_at"]
    assert done["result"]["ok"] is True and done["result"]["processors_scheduled"] >= 1000
    [artifact] = done["artifacts"]
    assert artifact["name"] == "check.json" and artifact["media_type"] == "application/json"

    download = owner.get(artifact["url"])
    assert download.status_code == 200
    assert hashlib.sha256(download.content).hexdigest() == artifact["sha256"]
    answer = json.loads(download.content)
    assert answer["ok"] is True and len(answer["schedule"]) == done["result"]["processors_scheduled"]

    archive = owner.get(f"/api/jobs/{job['id']}/artifacts.zip")
    assert archive.status_code == 200 and archive.headers["content-type"] == "application/zip"
    with zipfile.ZipFile(io.BytesIO(archive.content)) as zipped:
        assert zipped.namelist() == ["check.json"]
        assert zipped.read("check.json") == download.content

    listed = owner.get(f"/api/models/{model['id']}/jobs").json()
    assert [j["id"] for j in listed] == [job["id"]]


def test_generate_job_stores_every_generated_file(server, owner):
    model = create_model(owner, example_document("goalkeeper"))
    job = owner.post(
        f"/api/models/{model['id']}/jobs", json={"kind": "generate", "params": {"targets": ["monitor"]}}
    )
    assert job.status_code == 202, job.text
    done = finished(owner, job.json()["id"])
    assert done["state"] == "succeeded", done
    assert done["created_by"] == "olga"  # who started it
    names = [a["name"] for a in done["artifacts"]]
    assert names == done["result"]["files"] and names
    monitor = next(a for a in done["artifacts"] if a["name"].endswith(".json"))
    described = owner.get(monitor["url"]).json()
    assert described["generated"]["model"] == "goalkeeper"


def test_a_model_with_errors_fails_its_generate_job_with_the_diagnostics(server, owner):
    broken = example_document("goalkeeper")
    broken["processors"][0]["code"] = "phi = atan2(;\n"
    model = create_model(owner, broken)
    job = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "generate"}).json()
    done = finished(owner, job["id"])
    assert done["state"] == "failed"
    assert done["error"].startswith("the model does not pass the checker")
    assert any(d["processor"] == "goal_line" for d in done["result"]["diagnostics"])
    assert done["artifacts"] == []


def test_a_job_survives_its_client_going_away(server, db, owner):
    model = stored_model(db, "olga", synthetic_model(1000), name="big")
    token = owner.headers["authorization"].split()[1]
    with server.client(token) as short_lived:
        job = short_lived.post(f"/api/models/{model['id']}/jobs", json={"kind": "check"}).json()
    with connect(f"{server.ws}/ws/jobs/{job['id']}", additional_headers=auth(owner)) as ws:
        json.loads(ws.recv(timeout=10))  # watch a moment, then hang up
    with server.client(token) as later:
        assert finished(later, job["id"])["state"] == "succeeded"


def test_roles_editor_creates_viewer_reads_others_see_nothing(server, db, owner):
    model = create_model(owner, example_document("goalkeeper"))
    tokens = {name: token_for(db, name) for name in ("eddie", "vera", "nobody")}
    for name, role in (("eddie", "editor"), ("vera", "viewer")):
        assert owner.put(f"/api/models/{model['id']}/members/{name}", json={"role": role}).status_code == 200
    url = f"/api/models/{model['id']}/jobs"
    with server.client(tokens["vera"]) as viewer, server.client(tokens["eddie"]) as editor:
        refused = viewer.post(url, json={"kind": "check"})
        assert refused.status_code == 403 and "viewer" in refused.json()["detail"]
        job = editor.post(url, json={"kind": "check"})
        assert job.status_code == 202
        assert viewer.get(f"/api/jobs/{job.json()['id']}").status_code == 200
    with server.client(tokens["nobody"]) as stranger, server.client() as anonymous:
        assert stranger.post(url, json={"kind": "check"}).status_code == 404
        assert stranger.get(f"/api/jobs/{job.json()['id']}").status_code == 404
        assert anonymous.get(f"/api/jobs/{job.json()['id']}").status_code == 401
    finished(owner, job.json()["id"])


def test_bad_parameters_are_refused_naming_the_field(server, owner):
    model = create_model(owner, example_document("goalkeeper"))
    url = f"/api/models/{model['id']}/jobs"
    bad_target = owner.post(url, json={"kind": "generate", "params": {"targets": ["cobol"]}})
    assert bad_target.status_code == 422
    assert bad_target.json()["detail"][0]["loc"] == ["body", "params", "targets", 0]
    unknown = owner.post(url, json={"kind": "simulate", "params": {"scenario": "../../etc/passwd"}})
    assert unknown.status_code == 422 and unknown.json()["detail"][0]["loc"] == ["body", "params", "scenario"]
    extra = owner.post(url, json={"kind": "check", "params": {"speed": 11}})
    assert extra.status_code == 422 and extra.json()["detail"][0]["loc"] == ["body", "params", "speed"]
    kind = owner.post(url, json={"kind": "dance"})
    assert kind.status_code == 422 and kind.json()["detail"][0]["loc"] == ["body", "kind"]
    revision = owner.post(url, json={"kind": "check", "revision": 999999})
    assert revision.status_code == 404 and revision.json()["detail"][0]["loc"] == ["body", "revision"]
    against = owner.post(url, json={"kind": "benchmark", "params": {"against": 999999}})
    assert against.status_code == 404 and against.json()["detail"][0]["loc"] == ["body", "params", "against"]
    assert owner.get("/api/jobs/999999").status_code == 404


def test_a_restart_fails_the_jobs_a_previous_server_left_running(app, db, admin, model):
    with db.session(write=True) as session:
        left = [
            Job(model_id=model["id"], revision_id=model["head"], kind="generate", params={}, state=state)
            for state in ("queued", "running", "succeeded")
        ]
        session.add_all(left)
        session.commit()
        ids = [job.id for job in left]
    with LiveServer(app):  # the startup of a new server process
        pass
    with db.session() as session:
        rows = {job.id: job for job in session.query(Job).filter(Job.id.in_(ids))}
    queued, running, succeeded = (rows[i] for i in ids)
    for job in (queued, running):
        assert job.state == "failed" and job.error == RESTARTED and job.finished_at is not None
    assert succeeded.state == "succeeded" and succeeded.error is None


def test_stopping_the_server_fails_the_jobs_it_was_running(app, db):
    token = token_for(db, "olga")
    model = stored_model(db, "olga", synthetic_model(3000), name="huge")
    server = LiveServer(app).start()
    with server.client(token) as owner:
        # Checking and generating every target of 3,000 processors takes many seconds.
        job = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "generate"}).json()
        wait_for(lambda: owner.get(f"/api/jobs/{job['id']}").json()["state"] == "running")
    server.stop()
    # Had the server waited for the job, it would have succeeded (no timing: machines are shared).
    with db.session() as session:
        row = session.get(Job, job["id"])
        assert (row.state, row.error) == ("failed", STOPPED), (row.state, row.error, row.message)


def test_build_job_compiles_the_robot_program_and_the_library(server, owner):
    model = create_model(owner, example_document("goalkeeper"))
    job = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "build"}).json()
    done = finished(owner, job["id"])
    assert done["state"] == "succeeded", done
    assert [a["name"] for a in done["artifacts"]] == ["robot", "libmodel.so"]
    for artifact in done["artifacts"]:
        assert owner.get(artifact["url"]).content[:4] == b"\x7fELF"


def test_benchmark_job_compares_two_revisions_over_the_same_seeds(server, owner):
    model = create_model(owner, example_document("goalkeeper"))
    slow = example_document("goalkeeper")
    slow["parameters"]["K_U"] = 0.1  # a sluggish keeper
    saved = owner.post(
        f"/api/models/{model['id']}/revisions",
        json={"base": model["head"], "document": slow, "message": "slow"},
    )
    assert saved.status_code == 201, saved.text
    params = {"against": model["head"], "scenario": "penalty", "seconds": 5.0, "seeds": 2}
    job = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "benchmark", "params": params}).json()
    assert job["revision_id"] == saved.json()["id"]
    done = finished(owner, job["id"])
    assert done["state"] == "succeeded", done
    result = done["result"]
    assert result["seeds"] == [0, 1]
    for side in ("revision", "against"):
        assert [m["cycles"] for m in result["runs"][side]] == [250, 250]
        assert result["summary"][side]["runs"] == 2 and result["summary"][side]["save_rate"] is not None
    # Seeded runs are deterministic: the slower keeper's save rate differs from the original's.
    assert result["summary"]["revision"]["save_rate"] != result["summary"]["against"]["save_rate"]
    # Per figure over the seeds: the mean, and Student's t interval (1 degree of freedom: t = 12.706).
    rates = {
        side: [m["shots"]["saved"] / m["shots"]["on_target"] for m in result["runs"][side]]
        for side in ("revision", "against")
    }
    for side, values in rates.items():
        figure = result["summary"][side]["metrics"]["save rate (saved / on target)"]
        half = 12.706 * statistics.stdev(values) / math.sqrt(2)
        assert figure["values"] == values and figure["mean"] == pytest.approx(statistics.mean(values))
        assert figure["ci95"] == pytest.approx(
            [statistics.mean(values) - half, statistics.mean(values) + half]
        )
    paired = [a - b for a, b in zip(rates["revision"], rates["against"], strict=True)]
    assert result["difference"]["save rate (saved / on target)"]["values"] == pytest.approx(paired)
    assert [a["name"] for a in done["artifacts"]] == ["benchmark.json"]


def test_a_worker_that_dies_fails_its_job_and_the_next_job_gets_a_new_one(server, db, owner):
    psutil = pytest.importorskip("psutil")
    model = stored_model(db, "olga", synthetic_model(3000), name="huge")
    job = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "generate"}).json()
    wait_for(lambda: owner.get(f"/api/jobs/{job['id']}").json()["state"] == "running")
    # The pool's workers are the children of the forkserver, a child of this process.
    forkservers = [p for p in psutil.Process().children() if "forkserver" in " ".join(p.cmdline())]
    workers = [worker for server_process in forkservers for worker in server_process.children()]
    assert workers
    for worker in workers:
        worker.kill()
    died = finished(owner, job["id"])
    assert died["state"] == "failed" and died["error"] == "the worker process running the job died"
    small = create_model(owner, example_document("goalkeeper"))
    again = owner.post(f"/api/models/{small['id']}/jobs", json={"kind": "check"}).json()
    assert finished(owner, again["id"])["state"] == "succeeded"


def test_job_progress_is_only_for_readers(server, db, owner):
    model = create_model(owner, example_document("goalkeeper"))
    job = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "check"}).json()
    stranger = {"Authorization": f"Bearer {token_for(db, 'nobody')}"}
    url = f"{server.ws}/ws/jobs/{job['id']}"
    with connect(url, additional_headers=stranger) as ws, pytest.raises(ConnectionClosed) as closed:
        ws.recv(timeout=10)
    assert closed.value.rcvd.code == 4404
    finished(owner, job["id"])


def test_a_simulation_that_cannot_reach_its_monitoring_stream_fails_saying_so(settings, db):
    # DD_PUBLIC_URL at the discard port: nobody listens
    app = create_app(replace(settings, public_url="http://127.0.0.1:9"), database=db)
    with LiveServer(app) as server, server.client(token_for(db, "olga")) as owner:
        model = create_model(owner, example_document("goalkeeper"))
        params = {"scenario": "penalty", "seconds": 1.0}
        job = owner.post(
            f"/api/models/{model['id']}/jobs", json={"kind": "simulate", "params": params}
        ).json()
        done = finished(owner, job["id"])
        assert done["state"] == "failed"
        assert done["error"].startswith("cannot stream the run to ws://127.0.0.1:9/ws/ingest/job-")
        assert owner.get("/api/runs").json() == []  # the run that never got its source is gone


def test_time_limits_come_from_the_settings_and_a_paced_run_adds_its_wall_time(monkeypatch):
    monkeypatch.setenv("DD_JOB_TIME_LIMIT", "120")
    monkeypatch.setenv("DD_JOB_TIME_LIMIT_BUILD", "30")
    limits = Settings.from_env().job_limits
    assert limits == JobLimits(default=120.0, kinds={"build": 30.0})
    assert time_limit("check", {}, limits) == (120.0, "DD_JOB_TIME_LIMIT")
    assert time_limit("build", {}, limits) == (30.0, "DD_JOB_TIME_LIMIT_BUILD")
    assert time_limit("simulate", {"speed": 0.0, "seconds": 60}, limits) == (120.0, "DD_JOB_TIME_LIMIT")
    assert time_limit("simulate", {"speed": 2.0, "seconds": 60}, limits) == (
        150.0,
        "DD_JOB_TIME_LIMIT 120 s + the run's 60 s at speed 2",
    )
    # Without `seconds` the scenario's own length counts (penalty: 160 s).
    assert time_limit("simulate", {"speed": 1.0, "scenario": "penalty", "seconds": None}, limits)[0] == 280.0
    assert time_limit("check", {}, JobLimits(default=0)) == (None, "")
    assert Settings().job_limits == JobLimits(default=600.0)


def test_a_job_over_its_time_limit_is_stopped_and_fails_naming_the_limit(settings, db):
    app = create_app(replace(settings, job_limits=JobLimits(kinds={"simulate": 0.2})), database=db)
    token = token_for(db, "olga")
    with LiveServer(app) as server, server.client(token) as owner:
        model = create_model(owner, example_document("goalkeeper"))
        # The whole penalty suite (2,836 cycles), as fast as it goes: far more than 0.2 s.
        params = {"scenario": "penalty", "seed": 1, "stream": False}
        job = owner.post(
            f"/api/models/{model['id']}/jobs", json={"kind": "simulate", "params": params}
        ).json()
        done = finished(owner, job["id"])
        assert done["state"] == "failed", done
        assert done["error"] == "stopped after 0.2 s (DD_JOB_TIME_LIMIT_SIMULATE)"
        assert done["progress"] < 1.0 and done["result"] is None and done["artifacts"] == []
        # Other kinds keep the default limit.
        check = owner.post(f"/api/models/{model['id']}/jobs", json={"kind": "check"}).json()
        assert finished(owner, check["id"])["state"] == "succeeded"
