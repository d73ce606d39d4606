"""Fixtures for the service tests: a migrated database per test, SQLite always and PostgreSQL when
DD_TEST_POSTGRES_URL is set (then an unreachable server is an error, not a skip).

SQLite: the schema is migrated once into a template file, copied for each test.
PostgreSQL: one fresh schema per test session (dropped at the end), migrated once; every test
starts from empty tables (TRUNCATE), so runs on the same server do not interfere.
"""

from __future__ import annotations

import os
import shutil
import uuid
import warnings
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from urllib.parse import quote

import pytest
import yaml
from argon2 import profiles
from sqlalchemy import create_engine, text
from starlette.exceptions import StarletteDeprecationWarning

from backend.app import create_app
from backend.core import security
from backend.core.config import REPO_ROOT, Settings
from backend.core.db import Database, make_engine, normalize_url, upgrade
from backend.crud import users
from backend.models import Base

with warnings.catch_warnings():
    # starlette asks for httpx2, which is not a dependency of this project (yet); httpx works.
    warnings.simplefilter("ignore", StarletteDeprecationWarning)
    from starlette.testclient import TestClient

# Real argon2id hashes, at the cheapest cost: the suite creates hundreds of users.
security.use_parameters(profiles.CHEAPEST)

PG_URL = os.environ.get("DD_TEST_POSTGRES_URL")
PG_SKIP_REASON = "DD_TEST_POSTGRES_URL is not set: the PostgreSQL variant of the service tests is skipped"
PASSWORD = "correct horse battery"


def _pg_schema_url(base: str, schema: str) -> str:
    separator = "&" if "?" in base else "?"
    return f"{normalize_url(base)}{separator}options={quote(f'-csearch_path={schema}')}"


class PgSchema:
    """A throwaway schema on the PostgreSQL test server."""

    def __init__(self, base_url: str):
        self.name = f"dd_test_{uuid.uuid4().hex[:12]}"
        self.admin = create_engine(normalize_url(base_url), isolation_level="AUTOCOMMIT")
        with self.admin.connect() as conn:
            conn.execute(text(f'CREATE SCHEMA "{self.name}"'))
        self.url = _pg_schema_url(base_url, self.name)

    def drop(self) -> None:
        with self.admin.connect() as conn:
            conn.execute(text(f'DROP SCHEMA IF EXISTS "{self.name}" CASCADE'))
        self.admin.dispose()


@pytest.fixture(scope="session", params=["sqlite", pytest.param("postgres", marks=pytest.mark.postgres)])
def backend_kind(request) -> str:
    if request.param == "postgres" and not PG_URL:
        pytest.skip(PG_SKIP_REASON)
    return request.param


@pytest.fixture(scope="session")
def migrated_template(backend_kind, tmp_path_factory) -> Iterator[str]:
    """A database at head: for SQLite the path of a template file, for PostgreSQL the URL."""
    if backend_kind == "sqlite":
        path = tmp_path_factory.mktemp("template") / "template.sqlite3"
        engine = make_engine(f"sqlite:///{path}")
        upgrade(engine)
        engine.dispose()
        yield str(path)
        return
    schema = PgSchema(PG_URL)
    try:
        engine = make_engine(schema.url)
        upgrade(engine)
        engine.dispose()
        yield schema.url
    finally:
        schema.drop()


@pytest.fixture
def database_url(backend_kind, migrated_template, tmp_path) -> str:
    """A migrated, empty database for this test."""
    if backend_kind == "sqlite":
        path = tmp_path / "test.sqlite3"
        shutil.copyfile(migrated_template, path)
        return f"sqlite:///{path}"
    engine = make_engine(migrated_template)
    with engine.begin() as conn:
        tables = ", ".join(f'"{t.name}"' for t in Base.metadata.sorted_tables)
        conn.execute(text(f"TRUNCATE {tables} RESTART IDENTITY CASCADE"))
    engine.dispose()
    return migrated_template


@pytest.fixture
def empty_database_url(backend_kind, tmp_path) -> Iterator[str]:
    """A database without any schema (for the migration tests)."""
    if backend_kind == "sqlite":
        yield f"sqlite:///{tmp_path / 'empty.sqlite3'}"
        return
    schema = PgSchema(PG_URL)
    try:
        yield schema.url
    finally:
        schema.drop()


@pytest.fixture
def settings(database_url, tmp_path) -> Settings:
    examples = tmp_path / "examples"
    examples.mkdir()
    return Settings(
        data_dir=tmp_path / "data",
        database_url=database_url,
        examples_dir=examples,
        platforms_dir=REPO_ROOT / "platforms",
        frontend_dir=tmp_path / "frontend",  # not built: tests of the API do not depend on it
    )


@pytest.fixture
def db(settings) -> Iterator[Database]:
    database = Database(settings)
    yield database
    database.dispose()


@pytest.fixture
def app(settings, db):
    return create_app(settings, database=db)


@pytest.fixture
def client(app) -> Iterator[TestClient]:
    with TestClient(app) as test_client:
        yield test_client


class Users:
    """Creates users and clients that act as them (each with its own API token)."""

    def __init__(self, app, db: Database):
        self.app = app
        self.db = db
        self._clients: list[TestClient] = []

    def create(self, name: str, *, admin: bool = False) -> None:
        with self.db.session(write=True) as session:
            users.create_user(session, name, PASSWORD, is_admin=admin)

    def client(self, name: str, *, admin: bool = False) -> TestClient:
        """A client signed in as `name` by API token (the user is created)."""
        self.create(name, admin=admin)
        with self.db.session(write=True) as session:
            _token, secret = users.create_token(session, users.get_by_name(session, name), "tests")
        client = TestClient(self.app, headers={"Authorization": f"Bearer {secret}"})
        self._clients.append(client)
        return client

    def anonymous(self, **settings_overrides) -> TestClient:
        app = self.app
        if settings_overrides:
            app = create_app(replace(app.state.settings, **settings_overrides), database=self.db)
        client = TestClient(app)
        self._clients.append(client)
        return client

    def close(self) -> None:
        for client in self._clients:
            client.close()


@pytest.fixture
def people(app, db) -> Iterator[Users]:
    registry = Users(app, db)
    yield registry
    registry.close()


@pytest.fixture
def admin(people) -> TestClient:
    return people.client("admin", admin=True)


def sample_document(name: str = "demo", code: str = "x = 1;\n", **extra) -> dict:
    """A small model document (the checker may or may not accept it; the service stores it anyway)."""
    document = {
        "dd": 1,
        "name": name,
        "platform": "gmd-robot",
        "cycle": 0.02,
        "parameters": {"GAMMA": 0.1},
        "states": [{"name": "x", "class": "sensor_var", "type": "float"}],
        "processors": [
            {"name": "filter", "kind": "sensor_filter", "reads": [], "writes": ["x"], "code": code}
        ],
    }
    document.update(extra)
    return document


@pytest.fixture
def model(admin) -> dict:
    """A stored model (its ModelDetail), created by the admin client."""
    response = admin.post("/api/models", json={"document": sample_document(), "message": "first"})
    assert response.status_code == 201, response.text
    return response.json()


def examples_dir() -> Path:
    return REPO_ROOT / "examples"


def example_document(name: str) -> dict:
    """The document of a shipped example model (examples/NAME.yaml)."""
    return yaml.safe_load((examples_dir() / f"{name}.yaml").read_text())
