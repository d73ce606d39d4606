"""The checker as the service runs it: on `POST /api/validate` and on every save.

The checker lives in codegen (`codegen.check.Checker`, behind `check_document`); it never raises for
a bad document, it answers with diagnostics. If it does raise, that is a checker bug: the service logs it and
answers with one error diagnostic instead of a 500, so that a save is never lost to it.
"""

from __future__ import annotations

import logging
import queue
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from codegen.check import Checker

logger = logging.getLogger(__name__)

# A Checker keeps parse caches and its last run (for incremental re-checks) in plain attributes, so
# one may serve one thread at a time; requests run in a thread pool. A few Checkers, lent out one
# per check, let a quick validation pass a slow one without one cache per pool thread.
# LIFO: the most recently used Checker has the warmest cache.
CHECKERS = 4
_checkers: queue.LifoQueue[Checker] = queue.LifoQueue()
_lent = 0


@contextmanager
def _checker() -> Iterator[Checker]:
    global _lent
    try:
        checker = _checkers.get_nowait()
    except queue.Empty:
        if _lent < CHECKERS:
            # Racing threads may both create one here: at worst a Checker too many, never too few.
            _lent += 1
            checker = Checker()
        else:
            checker = _checkers.get()
    try:
        yield checker
    finally:
        _checkers.put(checker)


# Diagnostic code of a checker crash (service-side; the checker's own codes are E*/W*/I* numbers).
CHECKER_CRASH = "E_CHECKER_CRASH"


def check(document: dict[str, Any]) -> dict[str, Any]:
    """The checker's answer `{"ok", "diagnostics", "schedule"}` for `document`."""
    try:
        with _checker() as checker:
            return checker.check(document).to_json()
    except Exception as exc:
        logger.exception("the checker raised on a document")
        return {
            "ok": False,
            "diagnostics": [
                {
                    "severity": "error",
                    "code": CHECKER_CRASH,
                    "message": f"the checker failed on this document ({type(exc).__name__}: {exc}); "
                    "this is a bug in the checker, please report it",
                    "processor": None,
                    "state": None,
                    "line": None,
                    "column": None,
                }
            ],
            "schedule": [],
        }
