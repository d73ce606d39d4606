"""Saving revisions: compare-and-set on the branch head, 409 with the head, branches, immutability."""

from __future__ import annotations

import hashlib
import json

from backend.models import Revision
from tests.backend.conftest import sample_document


def _save(client, model_id, base, code, **extra):
    body = {"base": base, "document": sample_document(code=code), "message": f"code {code!r}", **extra}
    return client.post(f"/api/models/{model_id}/revisions", json=body)


def test_save_answers_201_with_the_new_revision(admin, model):
    response = _save(admin, model["id"], model["head"], "x = 2;\n")
    assert response.status_code == 201
    revision = response.json()
    assert revision["parent"] == model["head"]
    assert revision["branch"] == "main"
    assert revision["author"] == "admin"
    assert revision["message"] == "code 'x = 2;\\n'"
    assert revision["document"]["processors"][0]["code"] == "x = 2;\n"
    assert admin.get(f"/api/models/{model['id']}").json()["head"] == revision["id"]
    assert admin.get("/api/models").json()[0]["head"] == revision["id"]


def test_content_hash_is_the_sha256_of_canonical_json(admin, model):
    document = sample_document()
    canonical = json.dumps(document, sort_keys=True, separators=(",", ":"), ensure_ascii=False).encode()
    assert model["revision"]["content_hash"] == hashlib.sha256(canonical).hexdigest()


def test_a_stale_base_gets_409_with_the_current_head_and_stores_nothing(admin, model, db):
    first = _save(admin, model["id"], model["head"], "x = 2;\n").json()
    stale = _save(admin, model["id"], model["head"], "x = 3;\n")
    assert stale.status_code == 409
    body = stale.json()
    assert body["branch"] == "main"
    assert body["head"]["id"] == first["id"]
    assert body["head"]["document"]["processors"][0]["code"] == "x = 2;\n"
    with db.session() as session:
        assert session.query(Revision).count() == 2


def test_a_draft_that_met_409_can_be_kept_on_a_new_branch(admin, model):
    mid, base = model["id"], model["head"]
    _save(admin, mid, base, "x = 2;\n")
    kept = _save(admin, mid, base, "x = 3;\n", branch="ada/draft")
    assert kept.status_code == 201
    assert kept.json()["branch"] == "ada/draft" and kept.json()["parent"] == base
    branches = {b["name"]: b["head"] for b in admin.get(f"/api/models/{mid}/branches").json()}
    assert branches["ada/draft"] == kept.json()["id"]
    # the branch moves by compare-and-set too
    on_branch = _save(admin, mid, kept.json()["id"], "x = 4;\n", branch="ada/draft")
    assert on_branch.status_code == 201
    assert _save(admin, mid, kept.json()["id"], "x = 5;\n", branch="ada/draft").status_code == 409
    # the query parameter works as well
    via_query = admin.post(
        f"/api/models/{mid}/revisions?branch=other", json={"base": base, "document": sample_document()}
    )
    assert via_query.status_code == 201 and via_query.json()["branch"] == "other"


def test_default_branch_can_be_switched(admin, model):
    mid = model["id"]
    draft = _save(admin, mid, model["head"], "x = 9;\n", branch="next").json()
    assert admin.patch(f"/api/models/{mid}", json={"default_branch": "next"}).json()["head"] == draft["id"]
    assert admin.get("/api/models").json()[0]["head"] == draft["id"]
    missing = admin.patch(f"/api/models/{mid}", json={"default_branch": "nope"})
    assert missing.status_code == 422 and missing.json()["detail"][0]["loc"] == ["body", "default_branch"]


def test_base_must_be_a_revision_of_the_model(admin, model):
    other = admin.post("/api/models", json={"document": sample_document("other")}).json()
    response = _save(admin, model["id"], other["head"], "x = 2;\n")
    assert response.status_code == 422
    assert response.json()["detail"][0]["loc"] == ["body", "base"]
    assert _save(admin, model["id"], 123456789, "x = 2;\n").status_code == 422


def test_revisions_are_immutable(admin, model):
    mid, first = model["id"], model["head"]
    before = admin.get(f"/api/models/{mid}/revisions/{first}").json()
    for i in range(3):
        head = admin.get(f"/api/models/{mid}").json()["head"]
        assert _save(admin, mid, head, f"x = {i};\n").status_code == 201
    assert admin.get(f"/api/models/{mid}/revisions/{first}").json() == before
    listed = admin.get(f"/api/models/{mid}/revisions").json()
    assert [r["id"] for r in listed] == sorted((r["id"] for r in listed), reverse=True)
    assert len(listed) == 4 and listed[-1]["id"] == first
    assert "document" not in listed[0]
    parents = [r["parent"] for r in listed]
    assert parents == [r["id"] for r in listed[1:]] + [None]


def test_revision_list_filters_and_pages(admin, model):
    mid = model["id"]
    _save(admin, mid, model["head"], "x = 1;\n", branch="side")
    assert [
        r["branch"] for r in admin.get(f"/api/models/{mid}/revisions", params={"branch": "side"}).json()
    ] == ["side"]
    assert len(admin.get(f"/api/models/{mid}/revisions", params={"limit": 1}).json()) == 1
    assert len(admin.get(f"/api/models/{mid}/revisions", params={"offset": 5}).json()) == 0


def test_a_revision_of_another_model_is_404(admin, model):
    other = admin.post("/api/models", json={"document": sample_document("other")}).json()
    assert admin.get(f"/api/models/{model['id']}/revisions/{other['head']}").status_code == 404


def test_every_save_stores_the_check_result(admin, model):
    """A document with errors is saved too: the revision records ok=false and the diagnostics."""
    broken = {"dd": 1, "name": "broken", "processors": "not a list"}
    response = admin.post(
        f"/api/models/{model['id']}/revisions", json={"base": model["head"], "document": broken}
    )
    assert response.status_code == 201
    revision = response.json()
    assert revision["ok"] is False
    assert revision["check"]["ok"] is False
    assert any(d["severity"] == "error" for d in revision["check"]["diagnostics"])
    assert admin.get(f"/api/models/{model['id']}").json()["check"] == revision["check"]


def test_a_stored_check_result_of_another_shape_does_not_break_reading(admin, model, db):
    with db.begin() as session:
        revision = session.get(Revision, model["head"])
        revision.check_result = {"ok": True, "diagnostics": [{"severity": "hint"}], "schedule": []}
    answer = admin.get(f"/api/models/{model['id']}/revisions/{model['head']}")
    assert answer.status_code == 200 and answer.json()["check"] is None


def test_an_uploaded_file_is_saved_as_a_revision(admin, model):
    import yaml

    mid = model["id"]
    document = sample_document(code="x = 7;\n")
    upload = {"file": ("demo.yaml", yaml.safe_dump(document).encode(), "application/yaml")}
    saved = admin.post(f"/api/models/{mid}/revisions/import", files=upload, data={"base": str(model["head"])})
    assert saved.status_code == 201, saved.text
    assert saved.json()["document"] == document
    assert saved.json()["message"] == "Imported from demo.yaml" and saved.json()["parent"] == model["head"]
    stale = admin.post(f"/api/models/{mid}/revisions/import", files=upload, data={"base": str(model["head"])})
    assert stale.status_code == 409 and stale.json()["head"]["id"] == saved.json()["id"]
    kept = admin.post(
        f"/api/models/{mid}/revisions/import",
        files=upload,
        data={"base": str(model["head"]), "branch": "upload", "message": "from disk"},
    )
    assert (
        kept.status_code == 201
        and kept.json()["branch"] == "upload"
        and kept.json()["message"] == "from disk"
    )
    bad = admin.post(
        f"/api/models/{mid}/revisions/import",
        files={"file": ("x.json", b"{", "application/json")},
        data={"base": str(model["head"])},
    )
    assert bad.status_code == 422 and bad.json()["detail"][0]["loc"] == ["file"]
