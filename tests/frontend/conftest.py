"""The browser IDE in a real browser: Debian's chromium (/usr/bin/chromium) driven by Playwright,
against the service on a free loopback port with a SQLite database of its own (seeded with the
shipped examples and platforms, and a user) and the built frontend (frontend/dist).

`make test` builds the frontend (`make frontend`) and installs chromium (`make browser`) first; a
plain `pytest` without them fails here, saying which is missing.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from argon2 import profiles
from playwright.sync_api import expect

from backend.app import create_app
from backend.core import security
from backend.core.config import REPO_ROOT, Settings
from backend.core.db import Database, make_engine, upgrade
from backend.crud import users
from backend.seed import seed
from tests.backend.live_server import LiveServer

# DD_TEST_FRONTEND_DIR: another build (e.g. `npx vite build --outDir /tmp/x` while frontend/dist is in use).
FRONTEND = Path(os.environ.get("DD_TEST_FRONTEND_DIR") or REPO_ROOT / "frontend" / "dist")
CHROMIUM = Path("/usr/bin/chromium")
USER, PASSWORD = "ada", "correct horse battery"
TIMEOUT_MS = 15_000  # for each wait of a test on the page (the machines are shared)

security.use_parameters(profiles.CHEAPEST)
expect.set_options(timeout=TIMEOUT_MS)


@pytest.fixture(scope="session")
def browser():
    if not (FRONTEND / "index.html").is_file():
        pytest.fail("frontend/dist is not built: run `make frontend` (make test does)")
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: run `make browser` (make test does)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        # --no-sandbox: CI runs as root, where chromium's sandbox does not start.
        chromium = playwright.chromium.launch(
            executable_path=str(CHROMIUM), headless=True, args=["--no-sandbox"]
        )
        yield chromium
        chromium.close()


@pytest.fixture
def service(tmp_path) -> Iterator[LiveServer]:
    """The service with the built frontend, examples seeded, user `ada` (an admin) with a password."""
    settings = Settings(
        data_dir=tmp_path / "data",
        database_url=f"sqlite:///{tmp_path / 'dd.sqlite3'}",
        frontend_dir=FRONTEND,
    )
    engine = make_engine(settings.url)
    upgrade(engine)
    engine.dispose()
    db = Database(settings)
    with db.session(write=True) as session:
        seed(session, settings)
        users.create_user(session, USER, PASSWORD, is_admin=True)
        session.commit()
    try:
        with LiveServer(create_app(settings, database=db)) as live:
            live.db = db
            yield live
    finally:
        db.dispose()


@pytest.fixture
def page(browser, service):
    """A fresh browser page on the service; the test fails if the page raised a JavaScript error."""
    context = browser.new_context(base_url=service.http, viewport={"width": 1400, "height": 900})
    context.set_default_timeout(TIMEOUT_MS)
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    yield page
    context.close()
    assert not errors, f"the page raised: {errors}"


@pytest.fixture
def signed_in(page):
    """The page signed in as `ada` (through the API: the session cookie is the browser context's)."""
    response = page.request.post("/api/auth/login", data={"username": USER, "password": PASSWORD})
    assert response.ok, response.text()
    page.goto("/")
    page.get_by_test_id("user").wait_for()
    return page
