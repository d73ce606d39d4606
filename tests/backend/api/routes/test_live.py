"""Live validation over `/ws/models/{id}/live` against a real server: drafts in, diagnostics and
schedule out, incremental processor edits, error frames that keep the connection open, roles."""

from __future__ import annotations

import json

import pytest
import yaml
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from backend.messages import LiveAnswer
from tests.backend.conftest import examples_dir
from tests.backend.live_server import LiveServer, token_for


@pytest.fixture
def server(app):
    with LiveServer(app) as live:
        yield live


@pytest.fixture
def keeper() -> dict:
    return yaml.safe_load((examples_dir() / "goalkeeper.yaml").read_text())


@pytest.fixture
def setup(server, db, keeper):
    tokens = {name: token_for(db, name) for name in ("olga", "vera", "nobody")}
    with server.client(tokens["olga"]) as owner:
        model = owner.post("/api/models", json={"document": keeper}).json()
        owner.put(f"/api/models/{model['id']}/members/vera", json={"role": "viewer"})
    return model, tokens


def live(server, model_id: int, token: str | None):
    headers = {"Authorization": f"Bearer {token}"} if token else None
    return connect(f"{server.ws}/ws/models/{model_id}/live", additional_headers=headers)


def ask(ws, message) -> dict:
    """Send `message`, return the answer; every answer fits backend.messages.LiveAnswer."""
    ws.send(message if isinstance(message, str) else json.dumps(message))
    answer = json.loads(ws.recv(timeout=30))
    LiveAnswer.model_validate(answer)
    return answer


def test_a_good_draft_is_ok_with_its_schedule_a_broken_one_gets_diagnostics(server, setup, keeper):
    model, tokens = setup
    with live(server, model["id"], tokens["vera"]) as ws:
        good = ask(ws, {"document": keeper, "seq": 1})
        assert good["type"] == "check" and good["seq"] == 1 and good["ok"] is True
        assert {entry["processor"] for entry in good["schedule"]} >= {p["name"] for p in keeper["processors"]}

        broken = ask(ws, {"processor": "goal_line", "code": "phi = atan2(ir[6] - ;\n", "seq": 2})
        assert broken["seq"] == 2 and broken["ok"] is False
        errors = [d for d in broken["diagnostics"] if d["severity"] == "error"]
        assert errors and all(d["processor"] == "goal_line" for d in errors)
        assert errors[0]["line"] == 1

        unknown_state = dict(keeper, processors=[dict(p) for p in keeper["processors"]])
        unknown_state["processors"][1]["code"] = "theta = no_such_state;\n"
        answer = ask(ws, {"document": unknown_state})
        assert answer["ok"] is False and answer["seq"] == 2 + 1  # the server counts when no seq is given
        assert any(d["processor"] == "ball_bearing" for d in answer["diagnostics"])

        fixed = ask(ws, {"processor": "ball_bearing", "code": keeper["processors"][1]["code"], "seq": 4})
        assert fixed["ok"] is True and fixed["schedule"] == good["schedule"]


def test_the_draft_starts_as_the_head_and_processor_edits_answer_in_order(server, setup, keeper):
    model, tokens = setup
    code = keeper["processors"][0]["code"]
    with live(server, model["id"], tokens["olga"]) as ws:
        first = ask(ws, {"processor": "goal_line", "code": code})  # no document sent: the head's
        assert first["ok"] is True
        for i in range(30):
            edited = code.replace("IR_BASE", f"(IR_BASE + {i}.0)") if i % 2 else code
            answer = ask(ws, {"processor": "goal_line", "code": edited, "seq": i})
            assert answer["seq"] == i and answer["ok"] is True
    # (The round trip's latency, target < 50 ms, is measured by `dd-designer bench service`.)


def test_malformed_messages_get_an_error_frame_and_the_connection_stays(server, setup, keeper):
    model, tokens = setup
    with live(server, model["id"], tokens["olga"]) as ws:
        assert ask(ws, "{not json")["type"] == "error"
        assert "JSON object" in ask(ws, "[1, 2]")["error"]
        missing = ask(ws, {"processor": "no_such", "code": "x = 1;", "seq": 7})
        assert (missing["type"], missing["seq"], missing["loc"]) == ("error", 7, ["processor"])
        assert ask(ws, {"processor": "goal_line", "code": 3})["loc"] == ["code"]
        assert ask(ws, {"document": [1]})["loc"] == ["document"]
        assert "expected {document" in ask(ws, {"draft": {}})["error"]
        ws.send(b"\x00binary")
        assert "JSON text" in json.loads(ws.recv(timeout=10))["error"]
        assert ask(ws, {"document": keeper})["ok"] is True  # still open, still checking


def test_strangers_and_anonymous_visitors_are_refused(server, setup):
    model, tokens = setup
    for token, code in ((tokens["nobody"], 4404), (None, 4401)):
        with live(server, model["id"], token) as ws, pytest.raises(ConnectionClosed) as closed:
            ws.recv(timeout=10)
        assert closed.value.rcvd.code == code
