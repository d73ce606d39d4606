"""The service's command line: `dd-designer db upgrade`, `users create`, `serve` (as subprocesses)."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest
import yaml

from backend.core.config import REPO_ROOT, Settings
from backend.core.db import Database, current_revision, make_engine
from backend.crud import users


def _env(database_url: str, data_dir: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("DD_")}
    return env | {"DD_DATABASE_URL": database_url, "DD_DATA_DIR": str(data_dir)}


def _cli(args: list[str], env: dict, stdin: str = "") -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "backend", *args],
        input=stdin,
        env=env,
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=60,
    )


def test_db_upgrade_migrates_an_empty_database(empty_database_url, tmp_path):
    result = _cli(["db", "upgrade"], _env(empty_database_url, tmp_path))
    assert result.returncode == 0, result.stderr
    engine = make_engine(empty_database_url)
    try:
        assert current_revision(engine) == result.stdout.strip()
    finally:
        engine.dispose()


def test_default_database_is_sqlite_in_the_data_dir(tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("DD_")} | {
        "DD_DATA_DIR": str(tmp_path / "d")
    }
    assert _cli(["db", "upgrade"], env).returncode == 0
    assert (tmp_path / "d" / "dd-designer.sqlite3").exists()


def test_users_create_reads_the_password_from_stdin(empty_database_url, tmp_path):
    env = _env(empty_database_url, tmp_path)
    result = _cli(["users", "create", "ada", "--admin"], env, stdin="a long password\n")
    assert result.returncode == 0, result.stderr
    assert "ada" in result.stdout
    assert _cli(["users", "create", "ada"], env, stdin="a long password\n").returncode == 1
    assert _cli(["users", "create", "bob"], env, stdin="short\n").returncode == 2
    assert _cli(["users", "create", "not a name"], env, stdin="a long password\n").returncode == 2
    db = Database(Settings(database_url=empty_database_url, data_dir=tmp_path))
    try:
        with db.session() as session:
            ada = users.authenticate(session, "ada", "a long password")
            assert ada is not None and ada.is_admin
            assert users.get_by_name(session, "bob") is None
    finally:
        db.dispose()
    assert "ada  (admin)" in _cli(["users", "list"], env).stdout


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.mark.slow
def test_serve_migrates_seeds_and_says_how_to_create_the_first_user(empty_database_url, tmp_path):
    port = _free_port()
    env = _env(empty_database_url, tmp_path)
    built = tmp_path / "frontend"  # a built browser IDE, wherever DD_FRONTEND_DIR says
    built.mkdir()
    (built / "index.html").write_text("<!doctype html><title>the IDE</title>")
    env["DD_FRONTEND_DIR"] = str(built)
    process = subprocess.Popen(
        [sys.executable, "-m", "backend", "serve", "--port", str(port), "--allow-anonymous-read"],
        env=env,
        cwd=REPO_ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 30
        while True:
            assert process.poll() is None, process.stdout.read()
            try:
                listed = httpx.get(f"{base}/api/models", timeout=2)
                break
            except httpx.TransportError:
                assert time.monotonic() < deadline, "serve did not start listening"
                time.sleep(0.1)
        examples = sorted(REPO_ROOT.glob("examples/*.yaml"))
        expected = {yaml.safe_load(p.read_text()).get("name", p.stem) for p in examples}
        assert {m["name"] for m in listed.json()} == expected
        platforms = {p["name"] for p in httpx.get(f"{base}/api/platforms").json()}
        assert "gmd-robot" in platforms
        assert "<title>the IDE</title>" in httpx.get(f"{base}/").text
    finally:
        process.terminate()
        output, _ = process.communicate(timeout=20)
    assert "dd-designer users create NAME --admin" in output


@pytest.mark.slow
def test_serve_on_an_existing_database_does_not_seed_examples_again(empty_database_url, tmp_path):
    from backend.cli.serve import prepare

    settings = Settings(database_url=empty_database_url, data_dir=tmp_path)
    for _ in range(2):
        db, has_users = prepare(settings)
        db.dispose()
    assert has_users is False
    db = Database(settings)
    try:
        with db.session() as session:
            from backend.models import Model, Platform

            assert session.query(Model).count() == len(list(REPO_ROOT.glob("examples/*.yaml")))
            assert session.query(Platform).count() == len(list(REPO_ROOT.glob("platforms/*.yaml")))
    finally:
        db.dispose()
