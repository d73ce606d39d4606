"""`dd-designer bench service`: latency of the service as a client sees it, on loopback.

- save, load and validate (`POST /api/models/{id}/revisions`, `GET /api/models/{id}`,
  `POST /api/validate`) and the live-validation round trip of a one-processor edit
  (`/ws/models/{id}/live`) for every example and a synthetic 1,000-processor model;
- monitoring fan-out: a 4 vs 4 match (8 robots, every state of each, about 230 values per robot)
  simulated at 50 Hz and pushed to `/ws/ingest/NAME`, watched by 10 websocket clients; the
  end-to-end latency runs from the simulation step (the `sent` stamp the source puts on each
  frame right after the engine's step) to the client's receipt, and the frames dropped are the
  clients' `dropped` counters (plus any seq gap, which should never happen); see fanout.py.

The service runs in a child process (uvicorn, a fresh SQLite database in a temporary folder), the
simulation in another, the clients here. Medians and p99 are nearest-rank over all samples.
"""

from __future__ import annotations

import asyncio
import copy
import json
import sys
import time

import yaml

from backend.bench.fanout import fanout
from backend.bench.server import Service, summary
from backend.core.config import REPO_ROOT

ROUNDS = 20  # requests per operation and model
BIG_ROUNDS = 6  # for the 1,000-processor model (a save checks it: about a second each)


def synthetic(n: int) -> dict:
    from codegen.model.synthetic import synthetic_model

    return synthetic_model(n)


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
