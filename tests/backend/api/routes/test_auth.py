"""Sign-in with a session cookie, API tokens, anonymous access, administrators."""

from __future__ import annotations

from backend.core.security import token_hash
from backend.models import ApiToken, User
from tests.backend.conftest import PASSWORD


def test_login_sets_an_httponly_samesite_cookie(client, people):
    people.create("ada")
    response = client.post("/api/auth/login", json={"username": "ada", "password": PASSWORD})
    assert response.status_code == 200
    assert response.json()["name"] == "ada"
    cookie = response.headers["set-cookie"]
    assert cookie.startswith("dd_session=")
    assert "HttpOnly" in cookie
    assert "samesite=lax" in cookie.lower()
    assert client.get("/api/users/me").json()["name"] == "ada"


def test_wrong_password_and_unknown_user_get_401(client, people):
    people.create("ada")
    assert client.post("/api/auth/login", json={"username": "ada", "password": "nope"}).status_code == 401
    assert client.post("/api/auth/login", json={"username": "bob", "password": PASSWORD}).status_code == 401
    assert (
        "set-cookie" not in client.post("/api/auth/login", json={"username": "ada", "password": "x"}).headers
    )


def test_logout_ends_the_session(client, people):
    people.create("ada")
    client.post("/api/auth/login", json={"username": "ada", "password": PASSWORD})
    cookie = client.cookies.get("dd_session")
    assert client.post("/api/auth/logout").status_code == 200
    client.cookies.set("dd_session", cookie)
    assert client.get("/api/users/me").status_code == 401


def test_passwords_are_stored_as_argon2_hashes(client, people, db):
    people.create("ada")
    with db.session() as session:
        stored = session.query(User).filter_by(name="ada").one().password_hash
    assert stored.startswith("$argon2id$")
    assert PASSWORD not in stored


def test_api_token_lifecycle(people, db):
    ada = people.client("ada")
    created = ada.post("/api/users/me/tokens", json={"name": "ci script"})
    assert created.status_code == 201
    secret = created.json()["token"]
    assert secret.startswith("ddt_")
    with db.session() as session:
        row = session.get(ApiToken, created.json()["id"])
        assert row.token_hash == token_hash(secret) and secret not in row.token_hash
    script = people.anonymous()
    script.headers["Authorization"] = f"Bearer {secret}"
    assert script.get("/api/users/me").json()["name"] == "ada"
    listed = ada.get("/api/users/me/tokens").json()
    assert "ci script" in [t["name"] for t in listed] and all("token" not in t for t in listed)
    assert ada.delete(f"/api/users/me/tokens/{created.json()['id']}").status_code == 200
    assert script.get("/api/users/me").status_code == 401


def test_a_bad_token_is_401(people):
    client = people.anonymous()
    client.headers["Authorization"] = "Bearer ddt_not-a-token"
    assert client.get("/api/models").status_code == 401


def test_anonymous_sees_nothing_by_default(people, model):
    anonymous = people.anonymous()
    assert anonymous.get("/api/models").status_code == 401
    assert anonymous.get(f"/api/models/{model['id']}").status_code == 401
    assert anonymous.get("/api/platforms").status_code == 401
    assert anonymous.post("/api/validate", json={"document": {}}).status_code == 401


def test_anonymous_read_when_allowed_but_no_writes(people, model):
    anonymous = people.anonymous(allow_anonymous_read=True)
    assert [m["id"] for m in anonymous.get("/api/models").json()] == [model["id"]]
    assert anonymous.get(f"/api/models/{model['id']}").json()["document"]["name"] == "demo"
    save = {"base": model["head"], "document": model["document"], "message": "anon"}
    assert anonymous.post(f"/api/models/{model['id']}/revisions", json=save).status_code == 401
    assert anonymous.post("/api/models", json={"document": model["document"]}).status_code == 401


def test_only_admins_create_and_list_users(people, admin):
    ada = people.client("ada")
    body = {"name": "bob", "password": "long enough password"}
    assert ada.post("/api/users", json=body).status_code == 403
    assert ada.get("/api/users").status_code == 403
    created = admin.post("/api/users", json=body)
    assert created.status_code == 201 and created.json()["is_admin"] is False
    assert admin.post("/api/users", json=body).status_code == 409
    assert {"admin", "ada", "bob"} <= {u["name"] for u in admin.get("/api/users").json()}
    bob = people.anonymous()
    assert (
        bob.post("/api/auth/login", json={"username": "bob", "password": "long enough password"}).status_code
        == 200
    )


def test_user_names_and_passwords_are_validated(admin):
    assert admin.post("/api/users", json={"name": "no spaces", "password": "long enough"}).status_code == 422
    assert admin.post("/api/users", json={"name": "short", "password": "short"}).status_code == 422


def test_change_password(people, client):
    ada = people.client("ada")
    wrong = ada.put("/api/users/me/password", json={"current": "wrong", "new": "a new password"})
    assert wrong.status_code == 403
    assert (
        ada.put("/api/users/me/password", json={"current": PASSWORD, "new": "a new password"}).status_code
        == 200
    )
    assert client.post("/api/auth/login", json={"username": "ada", "password": PASSWORD}).status_code == 401
    assert (
        client.post("/api/auth/login", json={"username": "ada", "password": "a new password"}).status_code
        == 200
    )


def test_logout_with_a_stale_cookie_still_clears_it(client):
    client.cookies.set("dd_session", "not-a-session")
    response = client.post("/api/auth/logout")
    assert response.status_code == 200
    assert 'dd_session=""' in response.headers["set-cookie"] or "Max-Age=0" in response.headers["set-cookie"]


def test_expired_sessions_are_refused(client, people, db):
    from datetime import UTC, datetime, timedelta

    from backend.models import LoginSession

    people.create("ada")
    client.post("/api/auth/login", json={"username": "ada", "password": PASSWORD})
    with db.begin() as session:
        for login in session.query(LoginSession):
            login.expires_at = datetime.now(UTC) - timedelta(seconds=1)
    assert client.get("/api/users/me").status_code == 401


def test_a_stale_cookie_reads_as_anonymous_where_anonymous_reading_is_allowed(people, model):
    anonymous = people.anonymous(allow_anonymous_read=True)
    anonymous.cookies.set("dd_session", "stale")
    assert anonymous.get(f"/api/models/{model['id']}").status_code == 200
    assert anonymous.get("/api/users/me").status_code == 401


def test_with_anonymous_reading_a_signed_in_user_reads_as_much_as_a_visitor(people, model, app, db):
    from dataclasses import replace as replace_settings

    from backend.app import create_app
    from tests.backend.conftest import TestClient

    ada = people.client("ada")
    assert ada.get(f"/api/models/{model['id']}").status_code == 404
    open_app = create_app(replace_settings(app.state.settings, allow_anonymous_read=True), database=db)
    with TestClient(open_app, headers=dict(ada.headers)) as ada_open:
        assert [m["id"] for m in ada_open.get("/api/models").json()] == [model["id"]]
        assert ada_open.get(f"/api/models/{model['id']}").status_code == 200
        save = {"base": model["head"], "document": model["document"]}
        assert ada_open.post(f"/api/models/{model['id']}/revisions", json=save).status_code == 403
