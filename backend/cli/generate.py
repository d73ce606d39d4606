"""`dd-designer generate MODEL --target python|cpp|protocol|docs|monitor|all --out DIR`.

Checks the model first: with errors it prints the diagnostics and writes nothing (exit 1); a file
that cannot be read exits 2. Otherwise it writes every file of the targets and prints each path.
"""

import sys
from pathlib import Path

from backend.cli.modelfile import read_model, result_for
from codegen.project import TARGETS, TargetError, generate


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "generate", help="generate the Python and C++ programs, team protocol, docs and monitor config"
    )
    p.add_argument("model", help="a model file (YAML or JSON)")
    p.add_argument(
        "--target",
        action="append",
        choices=[*TARGETS, "all"],
        help="what to generate; repeat for several (default: all)",
    )
    p.add_argument("--out", required=True, type=Path, help="the folder to write into (created if needed)")
    p.set_defaults(func=run)


def run(args) -> int:
    model = read_model(args.model)
    result = result_for(model)
    for d in result.diagnostics:
        if d.severity != "info":
            print(d, file=sys.stderr)
    if model.problems is not None:
        return 2
    if not result.ok:
        print(f"{args.model}: not generated, the model has errors", file=sys.stderr)
        return 1
    targets = args.target or ["all"]
    layout = {k: list(v) for k, v in result.document.layout.items()} if result.document else None
    try:
        program = result.program
        assert program is not None  # a model without errors has its IR
        written = generate(program, targets, args.out, layout=layout)
    except TargetError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"error: cannot write to {args.out}: {exc}", file=sys.stderr)
        return 2
    print(f"{args.model}: wrote {len(written)} files for {', '.join(targets)} to {args.out}")
    for path in written:
        print(f"  {path}")
    return 0
