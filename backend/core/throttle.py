"""`LoginThrottle`: failed sign-ins counted per user name and per client address in a sliding
window, so that guessing a password stays slow.

Once a key has `limit` failures within the window, sign-ins for it are refused (429, with the
seconds until its oldest failure leaves the window) without the password being checked; refused
attempts are not counted, so the wait does not grow. A successful sign-in forgets the name's
failures. The counts live in this server process's memory: each process counts on its own, and a
restart forgets them. At most `max_keys` keys are tracked; beyond that the least recently failed
one is forgotten first.

    throttle = LoginThrottle(LoginLimits(max_failures=5, window_s=300))
    throttle.wait("ada", "10.0.0.7")  # None, or (seconds to wait, what is blocked)
"""

from __future__ import annotations

import threading
import time
from collections import OrderedDict, deque
from collections.abc import Callable

from backend.core.config import LoginLimits


class LoginThrottle:
    def __init__(self, limits: LoginLimits, clock: Callable[[], float] = time.monotonic):
        self.limits, self.clock = limits, clock
        self._lock = threading.Lock()
        # key -> the times of its most recent failures (at most its limit), least recent key first
        self._failures: OrderedDict[tuple[str, str], deque[float]] = OrderedDict()

    def _keys(self, name: str, address: str | None) -> list[tuple[tuple[str, str], int]]:
        keys = [(("name", name.casefold()), self.limits.max_failures)]
        if address:
            keys.append((("address", address), self.limits.max_failures_per_address))
        return [(key, limit) for key, limit in keys if limit > 0]

    def _recent(self, key: tuple[str, str], now: float) -> deque[float] | None:
        failures = self._failures.get(key)
        if failures is not None:
            while failures and failures[0] <= now - self.limits.window_s:
                failures.popleft()
            if not failures:
                del self._failures[key]
                return None
        return failures

    def wait(self, name: str, address: str | None) -> tuple[float, str] | None:
        """None if a sign-in as `name` from `address` may be tried now, else the seconds to wait
        and what is blocked ("name" or "address")."""
        now = self.clock()
        longest: tuple[float, str] | None = None
        with self._lock:
            for key, limit in self._keys(name, address):
                failures = self._recent(key, now)
                if failures is not None and len(failures) >= limit:
                    seconds = failures[0] + self.limits.window_s - now
                    if longest is None or seconds > longest[0]:
                        longest = (seconds, key[0])
        return longest

    def failed(self, name: str, address: str | None) -> None:
        now = self.clock()
        with self._lock:
            for key, limit in self._keys(name, address):
                failures = self._recent(key, now)
                if failures is None:
                    failures = self._failures[key] = deque(maxlen=limit)
                failures.append(now)
                self._failures.move_to_end(key)
            while len(self._failures) > self.limits.max_keys:
                self._failures.popitem(last=False)

    def succeeded(self, name: str) -> None:
        with self._lock:
            self._failures.pop(("name", name.casefold()), None)

    def __len__(self) -> int:
        """How many names and addresses are tracked."""
        with self._lock:
            return len(self._failures)
