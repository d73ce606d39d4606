"""Models: list, create, get, update, import, export, members and roles."""

from __future__ import annotations

import json

import yaml

from tests.backend.conftest import sample_document


def test_list_gives_id_name_head(admin, model):
    listed = admin.get("/api/models").json()
    assert listed == [{"id": model["id"], "name": "demo", "head": model["head"]}]


def test_get_gives_the_head_revision_with_its_document(admin, model):
    detail = admin.get(f"/api/models/{model['id']}").json()
    assert detail["head"] == model["head"] == detail["revision"]["id"]
    assert detail["document"] == sample_document()
    assert detail["branches"] == [
        {"name": "main", "head": model["head"], "created_at": detail["branches"][0]["created_at"]}
    ]
    assert detail["role"] == "owner"


def test_create_takes_the_name_from_the_document_or_the_body(admin):
    named = admin.post("/api/models", json={"name": "other", "document": sample_document()})
    assert named.status_code == 201 and named.json()["name"] == "other"
    nameless = admin.post("/api/models", json={"document": {"dd": 1}})
    assert nameless.status_code == 422
    assert nameless.json()["detail"][0]["loc"] == ["body", "name"]


def test_unknown_model_is_404(admin):
    assert admin.get("/api/models/999999").status_code == 404


def test_private_models_are_hidden_from_non_members(people, model):
    ada = people.client("ada")
    assert ada.get("/api/models").json() == []
    assert ada.get(f"/api/models/{model['id']}").status_code == 404


def test_visibility_users_lets_every_signed_in_user_read(people, admin, model):
    ada = people.client("ada")
    assert admin.patch(f"/api/models/{model['id']}", json={"visibility": "users"}).status_code == 200
    assert [m["id"] for m in ada.get("/api/models").json()] == [model["id"]]
    save = {"base": model["head"], "document": sample_document(code="x = 2;\n")}
    assert ada.post(f"/api/models/{model['id']}/revisions", json=save).status_code == 403


def test_roles_gate_every_write(people, admin, model):
    mid, head = model["id"], model["head"]
    clients = {}
    for role in ("owner", "editor", "reviewer", "viewer"):
        clients[role] = people.client(f"u_{role}")
        assert admin.put(f"/api/models/{mid}/members/u_{role}", json={"role": role}).status_code == 200
    members = {m["user"]: m["role"] for m in admin.get(f"/api/models/{mid}/members").json()}
    assert members["u_editor"] == "editor" and members["admin"] == "owner"

    def save(client, base):
        body = {"base": base, "document": sample_document(code=f"x = {base};\n"), "message": "m"}
        return client.post(f"/api/models/{mid}/revisions", json=body)

    for role in ("reviewer", "viewer"):
        assert save(clients[role], head).status_code == 403
    saved = save(clients["editor"], head)
    assert saved.status_code == 201
    head = saved.json()["id"]
    assert save(clients["owner"], head).status_code == 201

    review = {"state": "approved"}
    url = f"/api/models/{mid}/revisions/{head}/review"
    assert clients["editor"].put(url, json=review).status_code == 403
    assert clients["viewer"].put(url, json=review).status_code == 403
    assert clients["reviewer"].put(url, json=review).status_code == 200

    comment = {"body": "looks fine"}
    url = f"/api/models/{mid}/revisions/{head}/comments"
    assert clients["viewer"].post(url, json=comment).status_code == 403
    for role in ("reviewer", "editor", "owner"):
        assert clients[role].post(url, json=comment).status_code == 201
    assert len(clients["viewer"].get(url).json()) == 3

    for role in ("editor", "reviewer", "viewer"):
        assert clients[role].patch(f"/api/models/{mid}", json={"name": "x"}).status_code == 403
        assert (
            clients[role].put(f"/api/models/{mid}/members/u_viewer", json={"role": "owner"}).status_code
            == 403
        )
    assert clients["owner"].patch(f"/api/models/{mid}", json={"name": "renamed"}).json()["name"] == "renamed"


def test_the_last_owner_stays(people, admin, model):
    people.create("ada")
    mid = model["id"]
    assert admin.put(f"/api/models/{mid}/members/admin", json={"role": "viewer"}).status_code == 409
    assert admin.delete(f"/api/models/{mid}/members/admin").status_code == 409
    admin.put(f"/api/models/{mid}/members/ada", json={"role": "owner"})
    assert admin.delete(f"/api/models/{mid}/members/admin").status_code == 200
    assert admin.put(f"/api/models/{mid}/members/nobody", json={"role": "viewer"}).status_code == 404


def test_import_yaml_and_json_files(admin):
    document = sample_document("imported")
    as_yaml = yaml.safe_dump(document).encode()
    response = admin.post("/api/models/import", files={"file": ("goalie.yaml", as_yaml, "application/yaml")})
    assert response.status_code == 201, response.text
    assert response.json()["document"] == document
    assert response.json()["revision"]["message"] == "Imported from goalie.yaml"
    as_json = json.dumps(document).encode()
    response = admin.post(
        "/api/models/import",
        files={"file": ("m.json", as_json, "application/json")},
        data={"name": "from json"},
    )
    assert response.status_code == 201 and response.json()["name"] == "from json"


def test_import_refuses_bad_files_with_422(admin):
    for content in (
        b"a: [unclosed",
        b"- just\n- a list\n",
        b"\xff\xfe",
        b"x: &a [1]\ny: !!python/object:os.system {}\n",
    ):
        response = admin.post("/api/models/import", files={"file": ("bad.yaml", content, "application/yaml")})
        assert response.status_code == 422, content
        assert response.json()["detail"][0]["loc"] == ["file"]


def test_import_survives_a_yaml_alias_bomb(admin):
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 9)]
    lines.append("name: bomb")
    bomb = "\n".join(lines).encode()
    response = admin.post("/api/models/import", files={"file": ("bomb.yaml", bomb, "application/yaml")})
    assert response.status_code == 413


def test_import_turns_yaml_dates_into_strings(admin):
    response = admin.post(
        "/api/models/import", files={"file": ("d.yaml", b"name: dated\nsince: 2000-07-01\n", "text/yaml")}
    )
    assert response.status_code == 201 and response.json()["document"]["since"] == "2000-07-01"


def test_export_as_yaml_and_json(admin, model):
    mid = model["id"]
    as_yaml = admin.get(f"/api/models/{mid}/export")
    assert as_yaml.status_code == 200
    assert as_yaml.headers["content-type"].startswith("application/yaml")
    assert as_yaml.headers["content-disposition"] == 'attachment; filename="demo.yaml"'
    assert yaml.safe_load(as_yaml.text) == model["document"]
    as_json = admin.get(f"/api/models/{mid}/export", params={"format": "json", "revision": model["head"]})
    assert as_json.headers["content-disposition"] == 'attachment; filename="demo.json"'
    assert json.loads(as_json.text) == model["document"]
    assert admin.get(f"/api/models/{mid}/export", params={"revision": 999999}).status_code == 404
    assert admin.get(f"/api/models/{mid}/export", params={"format": "xml"}).status_code == 422


def test_export_then_import_round_trips(admin, model):
    exported = admin.get(f"/api/models/{model['id']}/export").content
    again = admin.post("/api/models/import", files={"file": ("demo.yaml", exported, "application/yaml")})
    assert again.json()["revision"]["content_hash"] == model["revision"]["content_hash"]


def test_root_redirects_to_docs_while_the_frontend_is_not_built(client):
    response = client.get("/", follow_redirects=False)
    assert response.status_code in (302, 307) and response.headers["location"] == "/docs"


def test_a_built_frontend_is_served_at_the_root_beside_the_api(settings, db):
    from dataclasses import replace

    from fastapi.testclient import TestClient

    from backend.app import create_app

    built = settings.frontend_dir
    (built / "assets").mkdir(parents=True)
    (built / "index.html").write_text("<!doctype html><title>DD-Designer</title>")
    (built / "assets" / "app.js").write_text("console.log(1);")
    with TestClient(create_app(replace(settings), database=db)) as client:
        page = client.get("/")
        assert page.status_code == 200 and "<title>DD-Designer</title>" in page.text
        assert client.get("/assets/app.js").text == "console.log(1);"
        assert client.get("/api/models").status_code == 401  # the API is not hidden by the files
        assert client.get("/openapi.json").status_code == 200
        assert client.get("/assets/missing.js").status_code == 404


def test_import_of_a_deeply_nested_file_is_a_4xx(admin):
    for filename, content in (
        ("deep.yaml", b"[" * 50_000 + b"]" * 50_000),
        ("deep.json", b"[" * 50_000 + b"]" * 50_000),
    ):
        response = admin.post(
            "/api/models/import", files={"file": (filename, content, "application/octet-stream")}
        )
        assert response.status_code == 422, (filename, response.text[:200])
