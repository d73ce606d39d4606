"""What every file of the C++ target shares: its Jinja environment, its flags, and the two ways
model text may enter C++ (string literals of names and hashes, and comments)."""

from __future__ import annotations

import re

from codegen.targets import templates
from codegen.targets.comment import comment_lines

__all__ = ["FLAGS", "WARNINGS", "cstr", "env", "note"]

# The flags that make the C++ arithmetic the one of docs/arithmetic.md (see build.py).
FLAGS = ["-std=c++17", "-O2", "-ffp-contract=off", "-fno-builtin", "-fno-fast-math"]
WARNINGS = ["-Wall", "-Wextra", "-Werror"]

_SAFE_STRING = re.compile(r"^[A-Za-z0-9_.:\-]*$")


def cstr(text: str) -> str:
    """Text for a C++ string literal: only names, hex digests and numbers ever get there."""
    if not _SAFE_STRING.match(text):
        raise ValueError(f"refusing to put {text!r} into a C++ string literal")
    return text


def note(unit: str | None, doc: str | None) -> str:
    """A one-line trailing comment of a member: `[unit] doc`, its first line, at most 160 characters."""
    text = " ".join(x for x in (unit and f"[{unit}]", doc) if x)
    return (comment_lines(text) or [""])[0][:160]


env = templates("codegen.targets.cpp")
env.filters["cstr"] = cstr
