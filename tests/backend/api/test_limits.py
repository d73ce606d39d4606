"""Limits and bad input: a clear 4xx naming the field, never a 500."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from backend.app import create_app
from backend.core.config import Limits
from tests.backend.conftest import TestClient, sample_document


@pytest.fixture
def small(settings, db, admin):
    """An app with small limits, and the admin's token."""
    limits = Limits(
        max_body_bytes=20_000, max_processors=3, max_code_chars=100, max_name_chars=20, max_document_depth=8
    )
    app = create_app(replace(settings, limits=limits), database=db)
    with TestClient(app, headers=dict(admin.headers)) as client:
        yield client


def _loc(response):
    return response.json()["detail"][0]["loc"]


def test_a_body_over_the_size_limit_is_413(small):
    big = sample_document(code="x = 1;\n" * 10_000)
    response = small.post("/api/validate", json={"document": big})
    assert response.status_code == 413
    assert _loc(response) == ["body"]
    assert "20000 bytes" in response.json()["detail"][0]["msg"]


def test_a_chunked_body_over_the_limit_is_413(small):
    def chunks():
        for _ in range(100):
            yield b" " * 1000

    response = small.post("/api/validate", content=chunks(), headers={"content-type": "application/json"})
    assert response.status_code == 413


def test_too_many_processors_is_413_naming_the_field(small):
    document = sample_document()
    document["processors"] = [{"name": f"p{i}", "code": ""} for i in range(4)]
    response = small.post("/api/models", json={"document": document})
    assert response.status_code == 413
    assert _loc(response) == ["body", "document", "processors"]


def test_code_too_long_is_413_naming_the_processor(small, model):
    document = sample_document(code="x" * 101)
    response = small.post(
        f"/api/models/{model['id']}/revisions", json={"base": model["head"], "document": document}
    )
    assert response.status_code == 413
    assert _loc(response) == ["body", "document", "processors", 0, "code"]


def test_names_too_long_are_422(small):
    response = small.post("/api/models", json={"document": sample_document("n" * 21)})
    assert response.status_code == 422 and _loc(response) == ["body", "document", "name"]
    document = sample_document()
    document["states"][0]["name"] = "s" * 21
    response = small.post("/api/validate", json={"document": document})
    assert response.status_code == 422 and _loc(response) == ["body", "document", "states", 0, "name"]
    response = small.post("/api/models", json={"name": "m" * 201, "document": sample_document()})
    assert response.status_code == 422 and _loc(response) == ["body", "name"]


def test_deep_nesting_is_422(small, admin):
    deep: dict = {"name": "deep"}
    node = deep
    for _ in range(10):
        node["x"] = {}
        node = node["x"]
    assert small.post("/api/validate", json={"document": deep}).status_code == 422
    # far deeper than Python's recursion limit, within the default body limit
    text = '{"document": ' + "[" * 100_000 + "]" * 100_000 + "}"
    response = admin.post("/api/validate", content=text, headers={"content-type": "application/json"})
    assert response.status_code == 422


def test_nan_is_refused(admin, model):
    text = json.dumps({"base": model["head"], "document": {"name": "nan", "cycle": float("nan")}})
    response = admin.post(
        f"/api/models/{model['id']}/revisions", content=text, headers={"content-type": "application/json"}
    )
    assert response.status_code == 422 and _loc(response) == ["document"]


@pytest.mark.parametrize(
    ("url", "body"),
    [
        ("/api/models", {"document": "not an object"}),
        ("/api/models", {"document": sample_document(), "message": "nul \x00 byte"}),
        ("/api/models", {"name": "\x00", "document": sample_document()}),
        ("/api/validate", {}),
        ("/api/validate", []),
        ("/api/auth/login", {"username": 1}),
    ],
)
def test_malformed_bodies_are_422(admin, url, body):
    assert admin.post(url, json=body).status_code == 422


def test_broken_json_is_422(admin):
    response = admin.post("/api/models", content=b"{not json", headers={"content-type": "application/json"})
    assert response.status_code == 422


def test_huge_ids_are_not_a_500(admin, model):
    huge = 2**70
    assert admin.get(f"/api/models/{huge}").status_code in (404, 422)
    response = admin.post(f"/api/models/{model['id']}/revisions", json={"base": huge, "document": {}})
    assert response.status_code == 422
