"""The generated files of the examples (every target) are the committed golden files, byte for byte.

A change to a template or a printer shows up here as a diff to review; accept it with
`python -m tests.golden.regen` (`make regen`) and commit the golden files with the change.
"""

from __future__ import annotations

import difflib

import pytest

from tests.golden.regen import COMMAND, EXAMPLES, HERE, MODELS, TARGETS, rendered


@pytest.mark.parametrize("target", TARGETS)
@pytest.mark.parametrize("name", MODELS)
def test_generated_files_match_the_golden_files(name, target):
    if not (EXAMPLES / f"{name}.yaml").exists():
        pytest.skip(f"examples/{name}.yaml is not there yet")
    folder = HERE / name / target
    fresh = rendered(name, target)
    golden = {p.name: p.read_text() for p in folder.iterdir()} if folder.is_dir() else {}
    assert set(fresh) == set(golden), f"the files differ from tests/golden/{name}/{target}; run `{COMMAND}`"
    for path, text in fresh.items():
        if text != golden[path]:
            diff = "".join(
                list(difflib.unified_diff(golden[path].splitlines(True), text.splitlines(True), path, path))[
                    :60
                ]
            )
            pytest.fail(f"tests/golden/{name}/{target}/{path} is out of date; run `{COMMAND}`\n{diff}")
