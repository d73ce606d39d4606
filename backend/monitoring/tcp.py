"""The TCP ingest port: the generated C++ robot program's monitoring stream (`main --monitor
HOST:PORT`, codegen/targets/cpp/templates/main.cpp.j2) becomes a live run of the hub.

The robot sends, per cycle, `"DDMN"`, then version (1), cycle and n as little-endian uint32, then
n little-endian doubles: its trace in the order of the model's monitor.json. It sends no
description, so the run's description names one robot of width n; a dashboard pairs it with the
model's monitor description. Each connection is one run, `robot-HOST` (then `robot-HOST-PORT`
if that name is live). The stream carries no credentials: the port listens on loopback unless
the settings say otherwise (`DD_INGEST_HOST`), and is off unless they give a port (`DD_INGEST_PORT`).
"""

from __future__ import annotations

import asyncio
import logging
import struct
import time

import numpy as np

from backend.monitoring.hub import Run, RunConflict, RunHub, RunRefused

logger = logging.getLogger(__name__)

HEADER = struct.Struct("<4sIII")
MAGIC, VERSION = b"DDMN", 1
MAX_VALUES = 1_000_000


def _open_run(hub: RunHub, host: str, port: int) -> Run:
    host = host.replace(":", "_")  # an IPv6 address, in a run name
    for name in (f"robot-{host}", f"robot-{host}-{port}"):
        try:
            return hub.open(name, source="tcp")
        except RunConflict:
            continue
    raise RunConflict(f"robot-{host}-{port}")


async def _serve_robot(hub: RunHub, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
    host, port = writer.get_extra_info("peername")[:2]
    run: Run | None = None
    started = time.monotonic()
    try:
        while True:
            magic, version, cycle, n = HEADER.unpack(await reader.readexactly(HEADER.size))
            if magic != MAGIC or version != VERSION or n > MAX_VALUES:
                logger.warning(
                    "robot %s:%s: not a DDMN v1 frame (%r, version %s); closing", host, port, magic, version
                )
                return
            values = np.frombuffer(await reader.readexactly(8 * n), dtype="<f8")
            if run is None:
                try:
                    run = _open_run(hub, host, port)
                except (RunConflict, RunRefused) as exc:
                    logger.warning("robot %s:%s refused: %s", host, port, exc)
                    return
                run.attached = True
                run.describe({"source": "tcp", "robots": [{"name": run.name, "width": n}]})
            elif n != run.widths[0]:
                logger.warning(
                    "robot %s:%s changed its trace width from %d to %d; closing", host, port, run.widths[0], n
                )
                return
            if not np.isfinite(values).all():
                continue  # frames carry finite numbers only (frames.py); a NaN trace is the robot's fault
            run.publish(
                {
                    "cycle": cycle,
                    "time": time.monotonic() - started,
                    "sent": None,
                    "states": [values.tolist()],
                }
            )
    except (asyncio.IncompleteReadError, ConnectionError):
        pass
    finally:
        if run is not None:
            hub.close(run)
        writer.close()


async def start(hub: RunHub, host: str, port: int | None) -> asyncio.Server | None:
    """Listen on `host`:`port` (Settings.ingest_host, .ingest_port) if a port is given; else None."""
    if port is None:
        return None
    server = await asyncio.start_server(lambda r, w: _serve_robot(hub, r, w), host, port)
    logger.info("TCP monitoring ingest on %s", ", ".join(str(s.getsockname()) for s in server.sockets))
    return server
