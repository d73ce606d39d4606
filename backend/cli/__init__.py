"""The `dd-designer` command line: one subcommand per module of this package.

Each command module has `register(subparsers)`, which adds its parser and sets `func`,
a callable taking the parsed arguments and returning the exit code.
"""

import argparse
import importlib
import sys

# Modules of this package that provide subcommands, in the order `--help` lists them.
COMMANDS = ["check", "schedule", "generate", "verify", "bench", "serve", "db", "users", "sim", "view"]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dd-designer",
        description="Robot behavior engineering with Dual Dynamics models.",
    )
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"{__name__}.{name}").register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
