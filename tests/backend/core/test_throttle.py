"""Sign-in throttling: after repeated failures for a user name (or from an address) the service
answers 429 with Retry-After without checking the password, until the window has passed; a
success resets the name's count; other users are not affected; memory stays bounded."""

from __future__ import annotations

import pytest

from backend.api.routes import auth
from backend.core.config import LoginLimits, Settings
from backend.core.throttle import LoginThrottle
from tests.backend.conftest import PASSWORD

LIMITS = LoginLimits(max_failures=5, max_failures_per_address=12, window_s=300.0)


class Clock:
    """A clock the test moves by hand, so that a window passes without sleeping."""

    def __init__(self):
        self.now = 1000.0

    def __call__(self) -> float:
        return self.now


@pytest.fixture
def clock(app) -> Clock:
    clock = Clock()
    app.state.login_throttle = LoginThrottle(LIMITS, clock=clock)
    return clock


def login(client, name: str, password: str):
    return client.post("/api/auth/login", json={"username": name, "password": password})


def test_repeated_failures_get_429_with_retry_after_until_the_window_passes(
    client, people, clock, monkeypatch
):
    people.create("ada")
    for _ in range(5):
        clock.now += 10
        assert login(client, "ada", "guess").status_code == 401
    first_failure = 1010.0

    # Blocked now, even with the right password, and the password is not checked.
    checked = []
    monkeypatch.setattr(auth.users, "authenticate", lambda *args: checked.append(args))
    clock.now += 2
    refused = login(client, "ada", PASSWORD)
    assert refused.status_code == 429
    assert first_failure + 300 - clock.now == 258
    assert refused.headers["retry-after"] == "258"
    assert refused.json()["detail"] == "too many failed sign-ins for this user name; try again in 4 min 18 s"
    assert checked == []
    assert "set-cookie" not in refused.headers
    monkeypatch.undo()

    # Waiting part of it is not enough; refused attempts do not make the wait longer.
    clock.now += 200
    assert login(client, "ada", "guess").status_code == 429
    assert login(client, "ADA", PASSWORD).headers["retry-after"] == "58"  # the name, whatever its case

    # Once the oldest failure has left the window, one more try is checked.
    clock.now += 58
    assert login(client, "ada", PASSWORD).status_code == 200


def test_a_success_resets_the_count_of_that_name(client, people, clock):
    people.create("ada")
    for _ in range(4):
        assert login(client, "ada", "guess").status_code == 401
    assert login(client, "ada", PASSWORD).status_code == 200
    for _ in range(4):
        assert login(client, "ada", "guess").status_code == 401
    assert login(client, "ada", PASSWORD).status_code == 200  # 4 + 4 failures, never 5 in a row


def test_another_user_is_not_affected(client, people, clock):
    people.create("ada")
    people.create("bob")
    for _ in range(5):
        assert login(client, "ada", "guess").status_code == 401
    assert login(client, "ada", PASSWORD).status_code == 429
    assert login(client, "bob", PASSWORD).status_code == 200
    assert login(client, "bob", "guess").status_code == 401


def test_unknown_names_count_too_and_one_address_trying_many_names_is_slowed(client, people, clock):
    people.create("ada")
    for _ in range(5):
        assert login(client, "nobody", "guess").status_code == 401
    assert login(client, "nobody", "guess").status_code == 429  # no hint that the name does not exist
    # 12 failures from one address (the test client's), spread over names that are each below 5:
    for i in range(7):
        assert login(client, f"user{i}", "guess").status_code == 401
    refused = login(client, "ada", PASSWORD)
    assert refused.status_code == 429
    assert refused.json()["detail"].startswith("too many failed sign-ins from this address; try again in ")
    clock.now += 301
    assert login(client, "ada", PASSWORD).status_code == 200


def test_memory_is_bounded_and_expired_failures_are_forgotten():
    clock = Clock()
    throttle = LoginThrottle(LoginLimits(max_failures=2, window_s=60.0, max_keys=100), clock=clock)
    for i in range(1000):
        throttle.failed(f"user{i}", None)
    assert len(throttle) == 100
    throttle.failed("ada", "10.0.0.7")
    throttle.failed("ada", "10.0.0.7")
    assert throttle.wait("ada", None) == (60.0, "name")
    assert throttle.wait("bob", "10.0.0.7") is None  # 2 of the address's 50
    clock.now += 60
    assert throttle.wait("ada", None) is None


def test_the_limits_come_from_the_environment(monkeypatch):
    monkeypatch.setenv("DD_LOGIN_MAX_FAILURES", "3")
    monkeypatch.setenv("DD_LOGIN_MAX_FAILURES_PER_ADDRESS", "30")
    monkeypatch.setenv("DD_LOGIN_WINDOW", "60")
    assert Settings.from_env().login == LoginLimits(
        max_failures=3, max_failures_per_address=30, window_s=60.0
    )
    assert Settings().login == LoginLimits(max_failures=5, max_failures_per_address=50, window_s=300.0)
    assert (
        auth.duration(45) == "45 s" and auth.duration(120) == "2 min" and auth.duration(252) == "4 min 12 s"
    )
