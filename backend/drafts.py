"""The draft of one live-validation connection (`/ws/models/{id}/live`).

Each connection has its own `codegen.check.Checker`, which remembers the last draft, so that an
edit of one processor's code re-checks only that processor (`Checker.edit_code`) and then the graph.
"""

from __future__ import annotations

from typing import Any

from backend.checking import CHECKER_CRASH
from backend.documents import DocumentError, enforce_limits


class Draft:
    """The draft of one editor connection and its own Checker, which remembers the last draft so
    that a one-processor edit re-checks only that processor (Checker.edit_code)."""

    def __init__(self, document: dict[str, Any] | None, limits):
        from codegen.check import Checker

        self.document, self.limits, self.checker, self.seq = document, limits, Checker(), 0
        self.edit: tuple[str, str] | None = None  # the processor edit to check next, if any

    def apply(self, message: Any) -> tuple[Any, dict[str, Any] | None]:
        """Apply one decoded client message: (seq, None) with the draft updated, or (seq, the
        fields of an error frame)."""
        self.edit = None
        if not isinstance(message, dict):
            return None, {"error": "a message is a JSON object: {document} or {processor, code}", "loc": []}
        seq = message.get("seq")
        if "document" in message:
            document = message["document"]
            try:
                enforce_limits(document, self.limits, ["document"])
            except DocumentError as exc:
                return seq, {"error": exc.message, "loc": exc.loc}
            self.document = document
            return seq, None
        if "processor" in message or "code" in message:
            name, code = message.get("processor"), message.get("code")
            if not isinstance(name, str):
                return seq, {"error": "processor must be a processor's name (a string)", "loc": ["processor"]}
            if not isinstance(code, str):
                return seq, {"error": "code must be the processor's new code (a string)", "loc": ["code"]}
            if len(code) > self.limits.max_code_chars:
                return seq, {
                    "error": f"code longer than {self.limits.max_code_chars} characters",
                    "loc": ["code"],
                }
            processors = (self.document or {}).get("processors")
            target = next(
                (p for p in processors or [] if isinstance(p, dict) and p.get("name") == name),
                None,
            )
            if target is None:
                return seq, {"error": f"no processor {name!r} in the draft", "loc": ["processor"]}
            target["code"] = code
            self.edit = (name, code)
            return seq, None
        return seq, {"error": "expected {document: MODEL} or {processor: NAME, code: TEXT}", "loc": []}

    def check(self) -> dict[str, Any]:
        try:
            result = self.checker.edit_code(*self.edit) if self.edit else None
            if result is None:  # a whole draft, or an edit the checker cannot apply to its last one
                result = self.checker.check(self.document)
            return result.to_json()
        except Exception as exc:  # a checker bug must not close the editor's connection
            return {
                "ok": False,
                "diagnostics": [
                    {
                        "severity": "error",
                        "code": CHECKER_CRASH,
                        "message": f"the checker failed: {type(exc).__name__}: {exc}",
                        "processor": None,
                        "state": None,
                        "line": None,
                        "column": None,
                    }
                ],
                "schedule": [],
            }
