"""The monitoring fan-out of `dd-designer bench service`: a 4 vs 4 match (8 robots, every state)
simulated at 50 Hz in a child process and pushed to `/ws/ingest/NAME`, watched by N websocket
clients here. The end-to-end latency runs from the `sent` stamp the source puts on each frame
right after the engine's step to the client's receipt; the frames dropped are the clients'
`dropped` counters (plus any seq gap, which should never happen).
"""

from __future__ import annotations

import asyncio
import json
import multiprocessing
import re
import statistics
import time

from backend.bench.server import Service, percentile


def _source(url: str, token: str, seconds: float, hz: float, ready, go, report) -> None:
    """The simulation process: a 4 vs 4 match stepped at `hz`, every cycle pushed with its `sent`
    stamp taken right after the step. Falls back to random values if the simulator is missing."""
    import random

    from backend.monitoring.source import MonitorSource

    frames = int(seconds * hz)
    try:
        from backend.jobs.simulation import describe
        from sim.controllers import controller_factory
        from sim.engine import Engine
        from sim.scenario import load_scenario, scenario_path

        path = scenario_path("match-4v4")
        scenario, field = load_scenario(path, {"seconds": seconds + 1.0})
        engine = Engine(scenario, field, controller_factory(scenario, path))
        description, kind = describe(engine), "sim match-4v4"
    except Exception as exc:  # the simulator is not in this build: same shape, random values
        engine, kind = None, f"synthetic ({type(exc).__name__}: {exc})"
        description = {"cycle": 1 / hz, "robots": [{"name": f"r{i}", "width": 230} for i in range(8)]}
    widths = [r["width"] for r in description["robots"]]
    steps, sends, late = [], [], 0
    with MonitorSource(url, token=token) as source:
        source.describe(description)
        ready.set()
        go.wait(120)
        start = time.perf_counter()
        for k in range(frames):
            t0 = time.perf_counter()
            if engine is not None:
                engine.step()
                w = engine.writer
                i = w.count - 1
                states = [
                    row[:n].tolist() if a else None
                    for row, a, n in zip(w.states[i], w.active[i], widths, strict=True)
                ]
            else:
                states = [[random.random() for _ in range(n)] for n in widths]
            t1 = time.perf_counter()
            steps.append(t1 - t0)
            source.frame(k, k / hz, states)
            sends.append(time.perf_counter() - t1)
            wait = start + (k + 1) / hz - time.perf_counter()
            if wait < 0:
                late += 1
            time.sleep(max(0.0, wait))
        wall = time.perf_counter() - start
    report.put(
        {
            "source": kind,
            "frames": frames,
            "late_cycles": late,
            "step_ms_median": statistics.median(steps) * 1e3,
            "send_ms_median": statistics.median(sends) * 1e3,
            "source_wall_s": wall,
            "robots": len(widths),
            "states_per_robot": widths,
        }
    )


# A client here only timestamps what arrives: the numbers of each frame are not parsed, because
# ten clients decoding 35 KB of JSON 50 times a second in one Python process would measure this
# process, not the service (a browser tab decodes in its own process). Frames carry one `seq` and
# one `sent` each; the states hold numbers only, so these patterns find exactly those.
_SEQ = re.compile(rb'"seq":\s*(\d+)')
_SENT = re.compile(rb'"sent":\s*(-?[0-9][0-9.eE+-]*)')
_DROPPED_TOTAL = re.compile(rb'"dropped_total":\s*(\d+)')


async def _watch(url: str, headers: dict) -> dict:
    from websockets.asyncio.client import connect

    latencies, seqs, dropped, total = [], [], 0, 0
    async with connect(url, additional_headers=headers, max_size=None) as ws:
        while True:
            raw = await ws.recv(decode=False)
            now = time.time()
            if raw.startswith(b'{"type":"frames"'):
                latencies += [now - float(sent) for sent in _SENT.findall(raw)]
                seqs += [int(seq) for seq in _SEQ.findall(raw)]
                found = _DROPPED_TOTAL.search(raw)
                assert found is not None  # every batch carries it (backend/monitoring/frames.py)
                dropped = int(found.group(1))
                continue
            message = json.loads(raw)
            if message["type"] == "end":
                total = message["frames"]
                break
    gaps = total - len(seqs) - dropped  # frames neither received nor reported dropped: none expected
    return {
        "latencies": latencies,
        "received": len(seqs),
        "dropped": dropped,
        "unaccounted": gaps,
        "in_order": seqs == sorted(seqs) and len(latencies) == len(seqs),
    }


def fanout(service: Service, clients: int, seconds: float, hz: float) -> dict:
    context = multiprocessing.get_context("spawn")
    ready, go, report = context.Event(), context.Event(), context.Queue()
    name = "bench-fanout"
    process = context.Process(
        target=_source, args=(f"{service.ws}/ws/ingest/{name}", service.token, seconds, hz, ready, go, report)
    )
    process.start()
    if not ready.wait(120):
        raise RuntimeError("the simulation source did not start")
    headers = {"Authorization": f"Bearer {service.token}"}

    async def run_clients():
        tasks = [
            asyncio.ensure_future(_watch(f"{service.ws}/ws/runs/{name}", headers)) for _ in range(clients)
        ]
        deadline = time.monotonic() + 30
        while True:
            runs = service.http.get("/api/runs").json()
            if any(r["name"] == name and r["clients"] == clients for r in runs):
                break
            if time.monotonic() > deadline:
                raise RuntimeError("the clients did not all connect")
            await asyncio.sleep(0.05)
        go.set()
        return await asyncio.gather(*tasks)

    watched = asyncio.run(run_clients())
    source = report.get(timeout=120)
    process.join(timeout=30)
    report.close()
    report.join_thread()
    latencies = [x for w in watched for x in w["latencies"]]
    ms = [x * 1e3 for x in latencies]
    return {
        **source,
        "clients": clients,
        "hz": hz,
        "seconds": seconds,
        "latency_p50_ms": percentile(ms, 50),
        "latency_p99_ms": percentile(ms, 99),
        "latency_max_ms": max(ms),
        "received_per_client": [w["received"] for w in watched],
        "dropped_per_client": [w["dropped"] for w in watched],
        "unaccounted_frames": sum(w["unaccounted"] for w in watched),
        "in_order": all(w["in_order"] for w in watched),
    }
