"""The compiler: model document -> checked model (diagnostics, schedule) -> IR -> target files.

One sub-package per stage: `model` (the format), `lang` (the equation language), `check` (the
checker, which lowers a clean model to the IR), `ir` and `targets`; `project` writes a target's
files into an output folder. Nothing here imports `sim` or `backend`.
"""

__version__ = "0.1.0"
