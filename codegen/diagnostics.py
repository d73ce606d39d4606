"""Diagnostics are values: every problem the checker finds, with a stable code and a location.

The checker collects them and carries on; nothing downstream stops at the first exception.
Codes are stable (acceptance checks and the editor key on them): E* errors, W* warnings, I* notes.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from enum import StrEnum
from typing import TypedDict, Unpack


class Severity(StrEnum):
    ERROR = "error"
    WARNING = "warning"
    INFO = "info"


class Location(TypedDict, total=False):
    """Where a diagnostic is: the location fields of `Diagnostic`, as keyword arguments."""

    processor: str | None
    state: str | None
    line: int | None
    column: int | None


@dataclass(frozen=True, slots=True)
class Diagnostic:
    severity: Severity
    code: str
    message: str
    processor: str | None = None
    state: str | None = None
    line: int | None = None
    column: int | None = None

    def to_json(self) -> dict[str, str | int | None]:
        data = asdict(self)
        data["severity"] = str(self.severity)
        return data

    def located(self, **where: Unpack[Location]) -> Diagnostic:
        """A copy with the given location fields filled in where they are still empty."""
        fields = {k: v for k, v in where.items() if getattr(self, k) is None}
        return self.__class__(**{**asdict(self), **fields}) if fields else self

    @property
    def where(self) -> str:
        """Where it is, for people: "processor goal_line, state phi, line 2:5" ("" when nowhere)."""
        where = []
        if self.processor:
            where.append(f"processor {self.processor}")
        if self.state:
            where.append(f"state {self.state}")
        if self.line is not None:
            where.append(f"line {self.line}" + (f":{self.column}" if self.column is not None else ""))
        return ", ".join(where)

    def __str__(self) -> str:
        suffix = f" ({self.where})" if self.where else ""
        return f"{self.severity} {self.code}: {self.message}{suffix}"


def error(code: str, message: str, **where: Unpack[Location]) -> Diagnostic:
    return Diagnostic(Severity.ERROR, code, message, **where)


def warning(code: str, message: str, **where: Unpack[Location]) -> Diagnostic:
    return Diagnostic(Severity.WARNING, code, message, **where)


def info(code: str, message: str, **where: Unpack[Location]) -> Diagnostic:
    return Diagnostic(Severity.INFO, code, message, **where)


def has_errors(diagnostics: list[Diagnostic]) -> bool:
    return any(d.severity is Severity.ERROR for d in diagnostics)
