"""Loading YAML documents (fields, scenarios, platforms) into pydantic models with readable errors.

A bad file never gives a traceback: `ScenarioError` names the file, the path inside the
document (``teams[0].robots[1].pose``) and what was expected.
"""

from pathlib import Path
from typing import TypeVar

import pydantic
import yaml
from pydantic_core import ErrorDetails

M = TypeVar("M", bound=pydantic.BaseModel)


class ScenarioError(Exception):
    """A field, scenario or platform file that cannot be used, with every problem found in it."""

    def __init__(self, file: str | Path, problems: list[tuple[str, str]]) -> None:
        super().__init__(file, problems)
        self.file = str(file)
        self.problems = problems  # (location inside the document, what was expected)

    def __str__(self) -> str:
        lines = [
            f"{self.file}: {where}: {what}" if where else f"{self.file}: {what}"
            for where, what in self.problems
        ]
        return "\n".join(lines)


def location(loc: tuple[str | int, ...]) -> str:
    """A pydantic error location as a document path: ("teams", 0, "robots") -> "teams[0].robots"."""
    text = ""
    for part in loc:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += f".{part}" if text else str(part)
    return text


def load_yaml(path: str | Path) -> object:
    """The parsed YAML of a file; a missing file or a syntax error is a `ScenarioError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise ScenarioError(path, [("", f"cannot read the file ({error.strerror})")]) from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ScenarioError(path, [(where, f"not valid YAML ({getattr(error, 'problem', error)})")]) from None


def validate(model: type[M], document: object, path: str | Path) -> M:
    """`document` checked against `model`; every problem becomes a line of one `ScenarioError`."""
    if not isinstance(document, dict):
        raise ScenarioError(
            path, [("", f"expected a mapping at the top level, got {type(document).__name__}")]
        )
    try:
        return model.model_validate(document)
    except pydantic.ValidationError as error:
        problems = []
        for item in error.errors(include_url=False):
            loc = tuple(p for p in item["loc"] if not (isinstance(p, str) and p.startswith("function-")))
            problems.append((location(loc), expectation(item)))
        raise ScenarioError(path, problems) from None


def expectation(item: ErrorDetails) -> str:
    """What a pydantic error says was expected, with the value given when it is short."""
    message = item["msg"].removeprefix("Value error, ")
    if item["type"] == "missing":
        return "required field is missing"
    if item["type"] == "extra_forbidden":
        return "unknown field"
    given = item.get("input")
    if given is not None and not isinstance(given, dict | list):
        return f"{message} (got {given!r})"
    return message


def load(model: type[M], path: str | Path) -> M:
    """Read and check a YAML file as `model`."""
    return validate(model, load_yaml(path), path)
