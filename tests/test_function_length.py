"""No function in codegen/, backend/ or sim/ runs over 80 lines, unless the comment on the line above
it says why (`# Over 80 lines: ...`). Long functions hide the steps they take (issue 14)."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("codegen", "backend", "sim")
LIMIT = 80
REASON = "# Over 80 lines:"


def long_functions(source: str) -> list[tuple[str, int, int]]:
    """(name, first line, length) of each function over LIMIT lines without a REASON comment above."""
    lines = source.splitlines()
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            first = min([d.lineno for d in node.decorator_list] + [node.lineno])
            length = (node.end_lineno or node.lineno) - first + 1
            above = lines[first - 2].strip() if first >= 2 else ""
            if length > LIMIT and not above.startswith(REASON):
                found.append((node.name, first, length))
    return found


def test_a_long_function_is_found_and_a_reason_lets_it_pass():
    body = "".join(f"    x = {i}\n" for i in range(LIMIT))
    assert long_functions(f"def f():\n{body}") == [("f", 1, LIMIT + 1)]
    assert long_functions(f"{REASON} a table\ndef f():\n{body}") == []
    assert long_functions("def f():\n    return 1\n") == []


def test_no_function_in_the_packages_is_over_80_lines_without_a_reason():
    offenders = [
        f"{path.relative_to(ROOT)}:{line} {name} ({length} lines)"
        for package in PACKAGES
        for path in sorted((ROOT / package).rglob("*.py"))
        for name, line, length in long_functions(path.read_text())
    ]
    assert not offenders, "split these, or say why above them (# Over 80 lines: ...):\n" + "\n".join(
        offenders
    )
