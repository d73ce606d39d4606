"""The browser's generated client matches the service: regenerated, it is what is committed."""

from __future__ import annotations

import pytest

from backend.openapi import CLIENT_DIR, FRONTEND, write_client


def test_the_committed_client_is_what_the_service_schema_generates(tmp_path):
    if not (FRONTEND / "node_modules" / ".bin" / "openapi-typescript").exists():
        pytest.fail("frontend/node_modules is missing: run `make frontend` (make test does)")
    written = write_client(tmp_path)
    assert [p.name for p in written] == ["schema.gen.ts", "language.gen.ts"]
    drifted = [p.name for p in written if p.read_text() != (CLIENT_DIR / p.name).read_text()]
    assert not drifted, f"{drifted} differ from the service's schema: run `make client` and commit them"


def test_the_client_carries_the_service_enums_and_websocket_messages():
    schema = (CLIENT_DIR / "schema.gen.ts").read_text()
    assert 'JobState: "queued" | "running" | "succeeded" | "failed" | "cancelled";' in schema
    assert 'JobKind: "check" | "generate" | "build" | "simulate" | "benchmark";' in schema
    for message in ("LiveAnswer", "RunMessage", "IngestMessage", "JobEvent", "DraftMessage"):
        assert f"        {message}: " in schema, message
