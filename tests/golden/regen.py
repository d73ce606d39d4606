"""Regenerates the golden outputs: `python -m tests.golden.regen` (or `make regen`).

For every example model and every target listed here, the rendered files go to
tests/golden/<model>/<target>/; tests/codegen/test_golden.py compares them with a fresh render.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import yaml

from codegen.check import check_document

HERE = Path(__file__).resolve().parent
EXAMPLES = HERE.parents[1] / "examples"
MODELS = ("goalkeeper", "field_player")
TARGETS = ("python", "cpp", "protocol", "docs", "monitor")
COMMAND = "python -m tests.golden.regen"


def program(name: str):
    path = EXAMPLES / f"{name}.yaml"
    result = check_document(yaml.safe_load(path.read_text()), source=str(path), base_dir=EXAMPLES)
    if not result.ok:
        raise SystemExit(f"{path} does not check: {[str(d) for d in result.diagnostics]}")
    return result.program


def rendered(name: str, target: str) -> dict[str, str]:
    import importlib

    render = importlib.import_module(f"codegen.targets.{target}").render
    return {f.path: f.content for f in render(program(name))}


def main() -> int:
    for name in MODELS:
        if not (EXAMPLES / f"{name}.yaml").exists():
            continue
        for target in TARGETS:
            folder = HERE / name / target
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir(parents=True)
            for path, content in rendered(name, target).items():
                (folder / path).write_text(content)
                print(folder.relative_to(HERE.parents[1]) / path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
