"""The service under test for `dd-designer bench service`: a child process serving the app on a
fresh SQLite database in a temporary folder, with one administrator; and latency statistics."""

from __future__ import annotations

import math
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx


def percentile(samples: list[float], q: float) -> float:
    """Nearest-rank percentile: percentile([1, 2, 3, 4], 50) == 2."""
    ordered = sorted(samples)
    return ordered[max(0, math.ceil(q / 100 * len(ordered)) - 1)]


def summary(samples_s: list[float]) -> dict:
    ms = [s * 1e3 for s in samples_s]
    return {"n": len(ms), "median_ms": statistics.median(ms), "p99_ms": percentile(ms, 99)}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _serve(data_dir: str, port: int) -> None:
    """The child process: the app on a migrated SQLite database in `data_dir`."""
    import uvicorn

    from backend.app import create_app
    from backend.core.config import Settings
    from backend.monitoring.transport import MonitoringProtocol

    app = create_app(Settings(data_dir=Path(data_dir)))
    # A file the service's cProfile is written to on SIGUSR1 (DD_BENCH_PROFILE); the served
    # settings are the defaults on a fresh folder, whatever the environment says otherwise.
    profile = Settings.from_env().bench_profile
    if profile:
        import cProfile
        import signal

        profiler = cProfile.Profile()
        signal.signal(signal.SIGUSR1, lambda *_: profiler.dump_stats(profile))
        profiler.enable()
    uvicorn.run(app, host="127.0.0.1", port=port, log_level="warning", ws=MonitoringProtocol)


class Service:
    """A service in a child process with one administrator; `.token` signs in as them."""

    def __enter__(self) -> Service:
        from backend.core.config import Settings
        from backend.core.db import Database, upgrade
        from backend.crud import users

        self.folder = tempfile.TemporaryDirectory(prefix="dd-bench-service-")
        settings = Settings(data_dir=Path(self.folder.name))
        db = Database(settings)
        upgrade(db.engine, settings=settings)
        with db.session(write=True) as session:
            user = users.create_user(session, "bench", os.urandom(16).hex(), is_admin=True)
            _row, self.token = users.create_token(session, user, "bench")
        db.dispose()
        self.port = _free_port()
        code = "import sys; from backend.bench.server import _serve; _serve(sys.argv[1], int(sys.argv[2]))"
        self.process = subprocess.Popen([sys.executable, "-c", code, self.folder.name, str(self.port)])
        self.http = httpx.Client(
            base_url=f"http://127.0.0.1:{self.port}",
            headers={"Authorization": f"Bearer {self.token}"},
            timeout=60,
        )
        deadline = time.monotonic() + 60
        while True:
            try:
                self.http.get("/api/platforms")
                return self
            except httpx.TransportError:
                if self.process.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError("the service did not start") from None
                time.sleep(0.1)

    @property
    def ws(self) -> str:
        return f"ws://127.0.0.1:{self.port}"

    def __exit__(self, *_exc) -> None:
        from backend.core.config import Settings

        self.http.close()
        if Settings.from_env().bench_profile:
            import signal

            self.process.send_signal(signal.SIGUSR1)
            time.sleep(1.0)
        self.process.terminate()
        self.process.wait(timeout=30)
        self.folder.cleanup()
