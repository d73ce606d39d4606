"""Many clients saving against the same head, through a real server (uvicorn on a free port):
exactly one save wins each round, the others get 409 with the winner as head, nothing is lost or
stored twice."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest
import uvicorn

from backend.models import Revision
from tests.backend.conftest import sample_document

CLIENTS = 8
ROUNDS = 8


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture
def server(app) -> Iterator[str]:
    port = _free_port()
    config = uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning", lifespan="off")
    instance = uvicorn.Server(config)
    thread = threading.Thread(target=instance.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 10
    while not instance.started:
        assert time.monotonic() < deadline, "the server did not start"
        time.sleep(0.01)
    yield f"http://127.0.0.1:{port}"
    instance.should_exit = True
    thread.join(10)


def _race(
    base_url: str, token: str, model_id: int, base: int, documents: list[dict], branch: str | None = None
):
    barrier = threading.Barrier(len(documents))

    def save(document):
        with httpx.Client(
            base_url=base_url, headers={"Authorization": f"Bearer {token}"}, timeout=60
        ) as client:
            body = {"base": base, "document": document, "message": document["name"]}
            if branch:
                body["branch"] = branch
            barrier.wait()
            response = client.post(f"/api/models/{model_id}/revisions", json=body)
            return response.status_code, response.json()

    with ThreadPoolExecutor(len(documents)) as pool:
        return list(pool.map(save, documents))


@pytest.mark.slow
def test_exactly_one_save_wins_each_round(server, admin, model, db):
    token = admin.headers["Authorization"].removeprefix("Bearer ")
    head = model["head"]
    winners = []
    for round_ in range(ROUNDS):
        documents = [
            sample_document(f"r{round_}c{c}", code=f"x = {round_ * 100 + c};\n") for c in range(CLIENTS)
        ]
        results = _race(server, token, model["id"], head, documents)
        statuses = sorted(status for status, _ in results)
        assert statuses == [201] + [409] * (CLIENTS - 1), statuses
        [winner] = [body for status, body in results if status == 201]
        assert winner["parent"] == head
        for status, body in results:
            if status == 409:
                assert body["head"]["id"] == winner["id"]
        winners.append(winner)
        head = winner["id"]

    with db.session() as session:
        stored = session.query(Revision).filter_by(model_id=model["id"]).order_by(Revision.id).all()
    assert len(stored) == ROUNDS + 1, "a revision was lost or stored twice"
    assert [r.id for r in stored[1:]] == [w["id"] for w in winners]
    assert [r.document["name"] for r in stored[1:]] == [w["document"]["name"] for w in winners]
    assert [r.parent_id for r in stored] == [None] + [r.id for r in stored[:-1]]
    assert len({r.content_hash for r in stored}) == len(stored)


@pytest.mark.slow
def test_one_client_wins_a_new_branch(server, admin, model, db):
    token = admin.headers["Authorization"].removeprefix("Bearer ")
    documents = [sample_document(f"b{c}", code=f"x = {c};\n") for c in range(CLIENTS)]
    results = _race(server, token, model["id"], model["head"], documents, branch="race")
    assert sorted(status for status, _ in results) == [201] + [409] * (CLIENTS - 1)
    with db.session() as session:
        assert session.query(Revision).filter_by(branch="race").count() == 1


def test_a_slow_check_does_not_hold_up_other_saves(admin, model, monkeypatch):
    """On SQLite a writing transaction holds the database's write lock: the checker must run outside
    one, else a long validation (or a save's check) would make every other save wait for it."""
    import codegen.check

    real_check = codegen.check.Checker.check
    release = threading.Event()
    entered = threading.Event()

    def check(self, document, **kwargs):
        if document.get("name") == "slow":
            entered.set()
            assert release.wait(30)
        return real_check(self, document, **kwargs)

    monkeypatch.setattr(codegen.check.Checker, "check", check)
    with ThreadPoolExecutor(2) as pool:
        slow_validate = pool.submit(admin.post, "/api/validate", json={"document": sample_document("slow")})
        slow_save = pool.submit(
            admin.post,
            f"/api/models/{model['id']}/revisions",
            json={"base": model["head"], "document": sample_document("slow"), "branch": "slow"},
        )
        assert entered.wait(10)
        time.sleep(0.2)  # both slow requests are inside the checker now
        quick = admin.post(
            f"/api/models/{model['id']}/revisions",
            json={"base": model["head"], "document": sample_document()},
        )
        # Both slow requests are still held inside the checker: the save did not wait for them.
        held = not slow_validate.done() and not slow_save.done()
        release.set()
        assert quick.status_code == 201
        assert held, "a save waited for a running check"
        assert slow_validate.result().status_code == 200
        assert slow_save.result().status_code == 201
