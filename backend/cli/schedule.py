"""`dd-designer schedule MODEL`: the static schedule, each entry with the reason it sits where it sits."""

from backend.cli.modelfile import read_model, result_for


def register(subparsers) -> None:
    p = subparsers.add_parser("schedule", help="print the static schedule with its reasons")
    p.add_argument("model", help="a model file (YAML or JSON)")
    p.set_defaults(func=run)


def run(args) -> int:
    result = result_for(read_model(args.model))
    for d in result.diagnostics:
        if d.severity == "error":
            print(d)
    for i, e in enumerate(result.schedule, 1):
        level = f", level {e.level}" if e.level else ""
        print(f"{i:3d}. {e.processor} [{e.kind}{level}]\n     {e.reason}")
    return 0 if result.ok else 1
