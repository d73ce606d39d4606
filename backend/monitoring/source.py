"""`MonitorSource`: push a monitoring stream into the service (blocking; for simulation jobs, the
command line and the benchmark). The format is the ingest half of backend/monitoring/frames.py.

    with MonitorSource("ws://127.0.0.1:8000/ws/ingest/my-run", token=API_TOKEN) as source:
        source.describe({"cycle": 0.02, "robots": [{"name": "keeper", "width": 3}]})
        source.frame(0, 0.0, [[1.0, 2.0, 3.0]])
"""

from __future__ import annotations

import json
import time
from typing import Any
from urllib.parse import quote

from websockets.sync.client import connect


class MonitorSource:
    def __init__(
        self, url: str, *, token: str | None = None, key: str | None = None, open_timeout: float = 10
    ):
        if key:
            url += ("&" if "?" in url else "?") + "key=" + quote(key)
        headers = {"Authorization": f"Bearer {token}"} if token else None
        # uncompressed: the service does not offer permessage-deflate on monitoring paths anyway
        self.ws = connect(
            url, additional_headers=headers, open_timeout=open_timeout, max_size=None, compression=None
        )

    def describe(self, description: dict[str, Any]) -> None:
        self.ws.send(json.dumps(description))

    def frame(
        self, cycle: int, time_s: float, states: list[list[float] | None], sent: float | None = None
    ) -> None:
        """One cycle; `sent` defaults to now (the end-to-end latency is measured from it)."""
        frame = {
            "cycle": cycle,
            "time": time_s,
            "states": states,
            "sent": time.time() if sent is None else sent,
        }
        self.ws.send(json.dumps(frame, separators=(",", ":")))

    def frames(self, frames: list[dict[str, Any]]) -> None:
        """Several cycles in one message (each a dict like `frame` takes); `sent` is set to now."""
        now = time.time()
        batch = [{**f, "sent": f.get("sent", now)} for f in frames]
        self.ws.send(json.dumps({"frames": batch}, separators=(",", ":")))

    def close(self) -> None:
        self.ws.close()

    def __enter__(self) -> MonitorSource:
        return self

    def __exit__(self, *_exc) -> None:
        self.close()
