"""`dd-designer bench NAME`: the benchmarks, one sub-subcommand per module `backend.bench.NAME`.

Each module in BENCHES has `register(subparsers)` adding its parser and setting `func(args) -> int`.
"""

import importlib

BENCHES = ["check", "codegen", "sim", "service", "editor"]


def register(subparsers) -> None:
    p = subparsers.add_parser("bench", help="benchmarks: " + ", ".join(BENCHES))
    inner = p.add_subparsers(dest="bench", required=True, metavar="BENCH")
    for name in BENCHES:
        importlib.import_module(f"backend.bench.{name}").register(inner)
