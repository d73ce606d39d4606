"""Code generation targets: each subpackage renders an `ir.Program` into files.

Every target exposes `render(program) -> list[GeneratedFile]`; paths are relative
to the output folder the caller chooses.
"""

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from jinja2 import Environment, PackageLoader, StrictUndefined

__all__ = ["Context", "GeneratedFile", "templates"]

# One entry of a template's context: names, literals, flags and nested entries, as the template
# reads them (Any: Jinja looks values up by name at render time; StrictUndefined checks them).
Context = dict[str, Any]


@dataclass(frozen=True)
class GeneratedFile:
    """One generated file: `path` relative to the output folder, and its text."""

    path: str
    content: str


def templates(package: str, autoescape: bool | Callable[[str | None], bool] = False) -> Environment:
    """The Jinja environment of a target's `templates/` folder: every name defined (StrictUndefined),
    block tags on their own lines leave no blank lines, files end as their templates do."""
    return Environment(
        loader=PackageLoader(package, "templates"),
        undefined=StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=autoescape,
    )


def nest(flat: list[str], dims: tuple[int, ...], brackets: str) -> str:
    """Literals of an array in row-major order, nested as `dims` with `brackets` ("[]" for Python,
    "{}" for C++): nest(["1", "2", "3", "4"], (2, 2), "[]") == "[[1, 2], [3, 4]]"."""
    open_, close = brackets[0], brackets[1]
    if len(dims) == 1:
        return open_ + ", ".join(flat) + close
    step = len(flat) // dims[0]
    parts = (nest(flat[i * step : (i + 1) * step], dims[1:], brackets) for i in range(dims[0]))
    return open_ + ", ".join(parts) + close
