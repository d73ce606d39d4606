"""Team review over the API: diff between revisions, anchored comments, review verdicts."""

from __future__ import annotations

from tests.backend.conftest import sample_document


def _save(client, model_id, base, document):
    response = client.post(f"/api/models/{model_id}/revisions", json={"base": base, "document": document})
    assert response.status_code == 201, response.text
    return response.json()["id"]


def test_diff_between_two_revisions(admin, model):
    mid, base = model["id"], model["head"]
    changed = sample_document(code="x = 2;\n")
    changed["parameters"]["H"] = 2.0
    changed["states"].append({"name": "a_keep", "class": "activation"})
    head = _save(admin, mid, base, changed)
    diff = admin.get(f"/api/models/{mid}/diff", params={"base": base, "head": head}).json()
    assert diff["base"] == base and diff["head"] == head
    assert diff["identical"] is False and diff["layout_only"] is False
    assert diff["parameters"]["added"] == {"H": 2.0}
    assert diff["states"]["added"] == ["a_keep"]
    [processor] = diff["processors"]["changed"]
    assert processor["name"] == "filter"
    assert "-x = 1;\n+x = 2;\n" in processor["code_diff"]


def test_a_layout_only_change_is_marked(admin, model):
    head = _save(admin, model["id"], model["head"], sample_document(layout={"filter": [10, 20]}))
    diff = admin.get(f"/api/models/{model['id']}/diff", params={"base": model["head"], "head": head}).json()
    assert diff["layout_only"] is True and diff["layout_changed"] is True


def test_diff_needs_revisions_of_this_model(admin, model):
    other = admin.post("/api/models", json={"document": sample_document("other")}).json()
    params = {"base": model["head"], "head": other["head"]}
    assert admin.get(f"/api/models/{model['id']}/diff", params=params).status_code == 404


def test_comments_anchored_to_revision_processor_state_and_line(admin, model):
    url = f"/api/models/{model['id']}/revisions/{model['head']}/comments"
    plain = admin.post(url, json={"body": "overall fine"})
    assert plain.status_code == 201 and plain.json()["processor"] is None
    on_line = admin.post(url, json={"body": "why 1?", "processor": "filter", "line": 1})
    assert on_line.status_code == 201
    assert on_line.json() | {"id": 0, "created_at": ""} == {
        "id": 0,
        "revision_id": model["head"],
        "author": "admin",
        "body": "why 1?",
        "processor": "filter",
        "state": None,
        "line": 1,
        "created_at": "",
    }
    assert admin.post(url, json={"body": "unit?", "state": "x"}).status_code == 201
    assert [c["body"] for c in admin.get(url).json()] == ["overall fine", "why 1?", "unit?"]
    assert [c["body"] for c in admin.get(url, params={"processor": "filter"}).json()] == ["why 1?"]


def test_comment_anchors_must_exist(admin, model):
    url = f"/api/models/{model['id']}/revisions/{model['head']}/comments"
    for body, field in (
        ({"body": "?", "processor": "nope"}, "processor"),
        ({"body": "?", "state": "nope"}, "state"),
        ({"body": "?", "processor": "filter", "line": 2}, "line"),
        ({"body": "?", "line": 1}, "line"),
    ):
        response = admin.post(url, json=body)
        assert response.status_code == 422, body
        assert response.json()["detail"][0]["loc"] == ["body", field]
    assert admin.post(url, json={"body": ""}).status_code == 422


def test_review_state_follows_the_newest_verdict(people, admin, model):
    mid, rev = model["id"], model["head"]
    url = f"/api/models/{mid}/revisions/{rev}/review"
    assert admin.get(url).json() == {"revision_id": rev, "state": "open", "history": []}
    reviewer = people.client("rita")
    admin.put(f"/api/models/{mid}/members/rita", json={"role": "reviewer"})
    assert reviewer.put(url, json={"state": "changes_requested", "comment": "units"}).json()["state"] == (
        "changes_requested"
    )
    status = reviewer.put(url, json={"state": "approved"}).json()
    assert status["state"] == "approved"
    assert [(h["state"], h["reviewer"]) for h in status["history"]] == [
        ("changes_requested", "rita"),
        ("approved", "rita"),
    ]
    assert admin.get(f"/api/models/{mid}/revisions/{rev}").json()["review_state"] == "approved"
    assert admin.get(f"/api/models/{mid}/revisions").json()[0]["review_state"] == "approved"
    assert reviewer.put(url, json={"state": "merged"}).status_code == 422
