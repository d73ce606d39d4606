"""A real uvicorn server on a free loopback port, in a thread of the test process, so that tests
can talk HTTP and websockets to it and still look at the app's state (its run hub, its jobs).

Used by test_jobs, test_live, test_monitoring and test_dask; `token_for` gives API tokens.
"""

from __future__ import annotations

import threading
import time

import httpx
import uvicorn

from backend.core.db import Database
from backend.crud import users
from backend.models import User
from backend.monitoring.transport import MonitoringProtocol


class LiveServer:
    def __init__(self, app):
        self.app = app
        config = uvicorn.Config(
            app,
            host="127.0.0.1",
            port=0,
            log_level="warning",
            lifespan="on",
            # uvicorn's sans-I/O websockets (the legacy one is deprecated: a warning, an error here)
            # with a bounded kernel send buffer, as the service runs it
            ws=MonitoringProtocol,
        )
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self.server.run, name="uvicorn", daemon=True)

    def start(self) -> LiveServer:
        self.thread.start()
        deadline = time.monotonic() + 20
        while not self.server.started:
            if not self.thread.is_alive() or time.monotonic() > deadline:
                raise RuntimeError("the test server did not start")
            time.sleep(0.01)
        self.port = self.server.servers[0].sockets[0].getsockname()[1]
        return self

    @property
    def http(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    @property
    def ws(self) -> str:
        return f"ws://127.0.0.1:{self.port}"

    def client(self, token: str | None = None) -> httpx.Client:
        headers = {"Authorization": f"Bearer {token}"} if token else {}
        return httpx.Client(base_url=self.http, headers=headers, timeout=30)

    def stop(self) -> None:
        self.server.should_exit = True
        self.thread.join(timeout=30)

    def __enter__(self) -> LiveServer:
        return self.start()

    def __exit__(self, *_exc) -> None:
        self.stop()


def token_for(db: Database, name: str, *, admin: bool = False) -> str:
    """Create user `name` and give back a personal API token of theirs. The user has no password
    (hashing one with argon2 takes most of a second, and these tests sign in by token only)."""
    with db.session(write=True) as session:
        user = User(name=name, password_hash="!no password", is_admin=admin)
        session.add(user)
        session.commit()
        _token, secret = users.create_token(session, user, "tests")
    return secret


def wait_for(predicate, timeout: float = 20.0, interval: float = 0.02):
    """Poll `predicate()` until it gives something truthy; that value, or AssertionError."""
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s")
        time.sleep(interval)
