"""`dd-designer verify MODEL [--cycles N] [--seed S] [--json]`: Python and C++ back to back.

Generates both targets, compiles the C++, drives both with the same seeded random sensor stream
and mates vectors, and compares every state every cycle. Exit 0 when they agree, 1 on a mismatch
(or a model with errors, or a failed compilation), 2 when the file cannot be read.
`--json` prints {"cycles", "states", "mismatches", "first_mismatch"}: first_mismatch is null or
{"cycle", "state", "python", "cpp"} (cycle 0 is the state after reset; non-finite values as text).
"""

import json
import sys

from backend.cli.modelfile import read_model, result_for


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "verify", help="run the Python and the C++ program back to back, compare every state"
    )
    p.add_argument("model", help="a model file (YAML or JSON)")
    p.add_argument("--cycles", type=int, default=1000, help="cycles to run (default 1000)")
    p.add_argument("--seed", type=int, default=0, help="seed of the random sensor stream (default 0)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    from codegen.targets.cpp.build import CompileError
    from codegen.targets.cpp.verify import verify

    model = read_model(args.model)
    result = result_for(model)
    if model.problems is not None or not result.ok:
        for d in result.diagnostics:
            if d.severity == "error":
                print(d, file=sys.stderr)
        print(f"{args.model}: not verified, the model has errors", file=sys.stderr)
        return 2 if model.problems is not None else 1
    try:
        program = result.program
        assert program is not None  # a model without errors has its IR
        report = verify(program, cycles=max(0, args.cycles), seed=args.seed)
    except CompileError as exc:
        print(f"error: the C++ program does not compile:\n{exc}", file=sys.stderr)
        return 1
    except ValueError as exc:  # e.g. an inline platform without wrappers for its functions
        print(f"error: cannot generate the model: {exc}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(report.to_json(), indent=2))
    else:
        print(
            f"{args.model}: {report.cycles} cycles, {report.states} states, "
            f"{report.mismatches} mismatching values"
        )
        if report.first is not None:
            f = report.first
            print(f"first mismatch: cycle {f.cycle}, state {f.state}: python {f.python!r}, cpp {f.cpp!r}")
            worst = sorted(report.mismatched_states.items(), key=lambda kv: -kv[1])[:10]
            print("mismatching states:", ", ".join(f"{n} ({c})" for n, c in worst))
    return 0 if report.ok else 1
