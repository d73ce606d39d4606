"""Code generation targets: each subpackage renders an `ir.Program` into files.

Every target exposes `render(program) -> list[GeneratedFile]`; paths are relative
to the output folder the caller chooses.
"""

from dataclasses import dataclass

__all__ = ["GeneratedFile"]


@dataclass(frozen=True)
class GeneratedFile:
    """One generated file: `path` relative to the output folder, and its text."""

    path: str
    content: str
