"""`dd-designer check MODEL [--json]`: the diagnostics and the schedule of a model file.

Exit 0 when there is no error, 1 when there is (warnings do not fail); a file that cannot be read
is an error (E000) like any other.
"""

import json
import sys

from backend.cli.modelfile import read_model, result_for


def register(subparsers) -> None:
    p = subparsers.add_parser("check", help="check a model: connectivity, code, cycles, schedule")
    p.add_argument("model", help="a model file (YAML or JSON)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    result = result_for(read_model(args.model))
    if args.json:
        json.dump(result.to_json(), sys.stdout, indent=2)
        print()
        return 0 if result.ok else 1
    for d in result.diagnostics:
        print(d)
    counts = {s: sum(1 for d in result.diagnostics if d.severity == s) for s in ("error", "warning", "info")}
    print(f"{args.model}: {counts['error']} errors, {counts['warning']} warnings, {counts['info']} notes")
    if result.schedule:
        print("schedule:")
        for i, e in enumerate(result.schedule, 1):
            level = f" level {e.level}" if e.level else ""
            print(f"  {i:3d}. {e.processor} ({e.kind}{level})")
    return 0 if result.ok else 1
