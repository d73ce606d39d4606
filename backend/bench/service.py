"""`dd-designer bench service`: latency of the service as a client sees it, on loopback.

- save, load and validate (`POST /api/models/{id}/revisions`, `GET /api/models/{id}`,
  `POST /api/validate`) and the live-validation round trip of a one-processor edit
  (`/ws/models/{id}/live`) for every example and a synthetic 1,000-processor model;
- monitoring fan-out: a 4 vs 4 match (8 robots, every state of each, about 230 values per robot)
  simulated at 50 Hz and pushed to `/ws/ingest/NAME`, watched by 10 websocket clients; the
  end-to-end latency runs from the simulation step (the `sent` stamp the source puts on each
  frame right after the engine's step) to the client's receipt, and the frames dropped are the
  clients' `dropped` counters (plus any seq gap, which should never happen).

The service runs in a child process (uvicorn, a fresh SQLite database in a temporary folder), the
simulation in another, the clients here. Medians and p99 are nearest-rank over all samples.
"""

from __future__ import annotations

import asyncio
import copy
import json
import math
import multiprocessing
import os
import re
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import yaml

from backend.core.config import REPO_ROOT

ROUNDS = 20  # requests per operation and model
BIG_ROUNDS = 6  # for the 1,000-processor model (a save checks it: about a second each)


def synthetic(n: int) -> dict:
    from codegen.synthetic import synthetic_model

    return synthetic_model(n)


def percentile(samples: list[float], q: float) -> float:
    """Nearest-rank percentile: percentile([1, 2, 3, 4], 50) == 2."""
    ordered = sorted(samples)
    return ordered[max(0, math.ceil(q / 100 * len(ordered)) - 1)]


def summary(samples_s: list[float]) -> dict:
    ms = [s * 1e3 for s in samples_s]
    return {"n": len(ms), "median_ms": statistics.median(ms), "p99_ms": percentile(ms, 99)}


# --- the service under test, in a child process ---------------------------------------------------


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
    profile = os.environ.get("DD_BENCH_PROFILE")  # a file: the service's cProfile, written on SIGUSR1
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
        code = "import sys; from backend.bench.service import _serve; _serve(sys.argv[1], int(sys.argv[2]))"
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
        self.http.close()
        if os.environ.get("DD_BENCH_PROFILE"):
            import signal

            self.process.send_signal(signal.SIGUSR1)
            time.sleep(1.0)
        self.process.terminate()
        self.process.wait(timeout=30)
        self.folder.cleanup()


# --- save, load, validate, live -------------------------------------------------------------------


def _timed(call) -> float:
    start = time.perf_counter()
    response = call()
    elapsed = time.perf_counter() - start
    if response.status_code >= 400:
        raise RuntimeError(
            f"{response.request.method} {response.request.url}: {response.status_code} {response.text[:300]}"
        )
    return elapsed


def _edit(document: dict, k: int) -> dict:
    """The document with one parameter nudged: a new revision each save."""
    edited = copy.deepcopy(document)
    parameters = edited.setdefault("parameters", {})
    name = next(iter(parameters), "BENCH")
    parameters[name] = float(parameters.get(name, 0.0)) + (k + 1) * 1e-6
    return edited


def requests(service: Service, name: str, document: dict, rounds: int) -> list[dict]:
    http = service.http
    created = http.post("/api/models", json={"name": name, "document": document})
    created.raise_for_status()
    model = created.json()
    head = model["head"]
    saves, loads, validates = [], [], []
    for k in range(rounds):
        body = {"base": head, "document": _edit(document, k), "message": f"bench {k}"}
        start = time.perf_counter()
        saved = http.post(f"/api/models/{model['id']}/revisions", json=body)
        saves.append(time.perf_counter() - start)
        saved.raise_for_status()
        head = saved.json()["id"]
        loads.append(_timed(lambda: http.get(f"/api/models/{model['id']}")))
        validates.append(_timed(lambda: http.post("/api/validate", json={"document": document})))
    live = asyncio.run(_live_round_trips(service, model["id"], document, rounds * 2))
    processors = len(document.get("processors", []))
    return [
        {"operation": op, "model": name, "processors": processors, **summary(samples)}
        for op, samples in (("save", saves), ("load", loads), ("validate", validates), ("live edit", live))
    ]


async def _live_round_trips(service: Service, model_id: int, document: dict, rounds: int) -> list[float]:
    from websockets.asyncio.client import connect

    processor = document["processors"][len(document["processors"]) // 2]
    headers = {"Authorization": f"Bearer {service.token}"}
    times = []
    async with connect(
        f"{service.ws}/ws/models/{model_id}/live", additional_headers=headers, max_size=None
    ) as ws:
        await ws.send(json.dumps({"document": document}))
        json.loads(await ws.recv())
        for k in range(rounds):
            code = processor["code"] + ("\n" * (k % 2))
            start = time.perf_counter()
            await ws.send(json.dumps({"processor": processor["name"], "code": code, "seq": k}))
            answer = json.loads(await ws.recv())
            times.append(time.perf_counter() - start)
            if answer.get("type") != "check":
                raise RuntimeError(f"live validation answered {answer}")
    return times


# --- monitoring fan-out ---------------------------------------------------------------------------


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
                dropped = int(_DROPPED_TOTAL.search(raw).group(1))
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


# --- the command ----------------------------------------------------------------------------------


def models() -> dict[str, dict]:
    found = {p.stem: yaml.safe_load(p.read_text()) for p in sorted((REPO_ROOT / "examples").glob("*.yaml"))}
    found["synthetic-1000"] = synthetic(1000)
    return found


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "service", help="service latency (save, load, validate, live) and monitoring fan-out"
    )
    p.add_argument(
        "--rounds", type=int, default=ROUNDS, help=f"requests per operation and model (default {ROUNDS})"
    )
    p.add_argument("--clients", type=int, default=10, help="monitoring clients (default 10)")
    p.add_argument("--seconds", type=float, default=10.0, help="seconds of monitoring stream (default 10)")
    p.add_argument("--hz", type=float, default=50.0, help="frames per second of the stream (default 50)")
    p.add_argument("--skip-requests", action="store_true", help="only the monitoring fan-out")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    figures: dict = {"requests": [], "fanout": None}
    with Service() as service:
        if not args.skip_requests:
            for name, document in models().items():
                rounds = (
                    min(args.rounds, BIG_ROUNDS)
                    if len(document.get("processors", [])) >= 1000
                    else args.rounds
                )
                print(f"requests: {name} ({rounds} rounds) ...", file=sys.stderr)
                figures["requests"] += requests(service, name, document, rounds)
        print(f"fan-out: {args.clients} clients, {args.seconds:g} s at {args.hz:g} Hz ...", file=sys.stderr)
        figures["fanout"] = fanout(service, args.clients, args.seconds, args.hz)
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    if figures["requests"]:
        print(f"{'operation':<10} {'model':<16} {'procs':>6} {'n':>4} {'median':>10} {'p99':>10}")
        for r in figures["requests"]:
            print(
                f"{r['operation']:<10} {r['model']:<16} {r['processors']:>6} {r['n']:>4}"
                f" {r['median_ms']:>7.1f} ms {r['p99_ms']:>7.1f} ms"
            )
        print()
    f = figures["fanout"]
    print(
        f"fan-out: {f['robots']} robots x {max(f['states_per_robot'])} states ({f['source']}) at {f['hz']:g} Hz,"
        f" {f['clients']} clients, {f['seconds']:g} s"
    )
    print(
        f"  end-to-end latency (simulation step -> client): p50 {f['latency_p50_ms']:.1f} ms, p99 {f['latency_p99_ms']:.1f} ms, max {f['latency_max_ms']:.1f} ms"
    )
    print(
        f"  frames: {f['frames']} sent; received per client {min(f['received_per_client'])}..{max(f['received_per_client'])};"
        f" dropped {sum(f['dropped_per_client'])} in all; unaccounted {f['unaccounted_frames']}; in order: {f['in_order']}"
    )
    print(
        f"  source: {f['step_ms_median']:.1f} ms per simulation step, {f['send_ms_median']:.1f} ms per send"
        f" (medians); {f['late_cycles']} of {f['frames']} cycles later than their {f['hz']:g} Hz slot"
    )
    print("targets: live validation round trip < 50 ms for the examples; fan-out p99 < 50 ms")
    return 0
