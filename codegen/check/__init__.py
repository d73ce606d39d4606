"""The checker's stage: a model document in, diagnostics, the static schedule and the IR out.

`checker` runs the stage; beside it the architecture's rules (`rules`), the symbol table
(`symbols`), the connectivity checks (`connectivity`), the schedule (`schedule`) and the
assembly of the IR (`lowering`).
"""

from codegen.check.checker import Checker, CheckResult, check_document, content_hash, resolve_platform

__all__ = ["CheckResult", "Checker", "check_document", "content_hash", "resolve_platform"]
