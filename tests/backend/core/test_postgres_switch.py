"""The PostgreSQL switch of the service tests: skipped with a reason without DD_TEST_POSTGRES_URL,
a failure (not a skip) when it names a server that does not answer."""

from __future__ import annotations

import os
import socket
import subprocess
import sys

import pytest

from backend.core.config import REPO_ROOT

SELECTED = "tests/backend/core/test_migrations.py::test_orm_models_match_migrations"


def _pytest(env_url: str | None) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "DD_TEST_POSTGRES_URL"}
    if env_url is not None:
        env["DD_TEST_POSTGRES_URL"] = env_url
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", SELECTED],
        env=env,
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )


@pytest.mark.slow
def test_without_the_url_the_postgres_variant_is_skipped_and_says_why():
    result = _pytest(None)
    assert result.returncode == 0, result.stdout
    assert "1 passed, 1 skipped" in result.stdout
    assert "DD_TEST_POSTGRES_URL is not set" in result.stdout


@pytest.mark.slow
def test_an_unreachable_server_fails_the_run():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]  # nothing listens here once the socket is closed
    result = _pytest(f"postgresql://postgres@127.0.0.1:{port}/test")
    assert result.returncode != 0, result.stdout
    assert "1 passed, 1 error" in result.stdout
    assert "skipped" not in result.stdout
