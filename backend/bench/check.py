"""`dd-designer bench check`: how fast the checker answers, cold and after a one-processor edit.

Targets (issue 14): for a 1,000-processor model a full cold check under 300 ms and a re-check
after editing one processor's code under 10 ms, growing linearly to 5,000 processors. Cold means
nothing parsed or elaborated before: the checker is new (it holds every cache of bodies). The edit
goes through `Checker.edit_code`, the path the editor's live validation takes; a re-check of the
whole edited document is reported too.
"""

from __future__ import annotations

import copy
import json
import statistics
import sys
import time

from codegen.check import Checker
from codegen.model.synthetic import synthetic_model

SIZES = (100, 1000, 5000)


def measure(n: int, repeats: int = 9) -> dict:
    doc = synthetic_model(n)
    checker = Checker()  # cold: nothing parsed or elaborated yet
    t = time.perf_counter()
    result = checker.check(doc)
    cold = time.perf_counter() - t
    t = time.perf_counter()
    program = result.program
    ir_time = time.perf_counter() - t
    assert result.ok and program is not None, "the synthetic model must check clean"

    target = doc["processors"][n // 2]
    edits, full = [], []
    for k in range(repeats):
        code = target["code"] + f"\n// edit {k}\n"
        t = time.perf_counter()
        checker.edit_code(target["name"], code)
        edits.append(time.perf_counter() - t)
        edited = copy.deepcopy(doc)
        edited["processors"][n // 2]["code"] = code + " "
        t = time.perf_counter()
        checker.check(edited)
        full.append(time.perf_counter() - t)
    return {
        "processors": len(doc["processors"]),
        "states": len(doc["states"]),
        "cold_check_ms": cold * 1e3,
        "ir_ms": ir_time * 1e3,
        "edit_recheck_ms": statistics.median(edits) * 1e3,
        "full_recheck_ms": statistics.median(full) * 1e3,
    }


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "check", help="checker speed on synthetic models of 100, 1,000 and 5,000 processors"
    )
    p.add_argument("--sizes", type=int, nargs="+", default=list(SIZES), metavar="N")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    rows = []
    for i, n in enumerate(args.sizes, 1):
        print(f"[{i}/{len(args.sizes)}] checking a synthetic model of {n:,} processors ...", file=sys.stderr)
        rows.append(measure(n))
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print(
        f"{'processors':>10} {'states':>7} {'cold check':>11} {'+ IR':>7} {'edit re-check':>14} {'full re-check':>14}"
    )
    for r in rows:
        print(
            f"{r['processors']:>10,} {r['states']:>7,} {r['cold_check_ms']:>8.0f} ms {r['ir_ms']:>4.0f} ms"
            f" {r['edit_recheck_ms']:>11.1f} ms {r['full_recheck_ms']:>11.1f} ms"
        )
    print("targets at 1,000 processors: cold check < 300 ms, edit re-check < 10 ms")
    return 0
