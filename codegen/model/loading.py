"""Reading model and platform files, with messages that name the file, the place in it and what was expected."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from codegen.diagnostics import Diagnostic, Location, error

MAX_FILE_BYTES = 16 * 1024 * 1024

M = TypeVar("M", bound=BaseModel)


class LoadError(Exception):
    """A file that cannot be read as what it should be; `diagnostics` says every problem found."""

    def __init__(self, diagnostics: list[Diagnostic]):
        self.diagnostics = diagnostics
        super().__init__("\n".join(d.message for d in diagnostics))


# Any below: a document before validation is whatever YAML or JSON gives (pydantic's locations too).
def location(loc: tuple[Any, ...]) -> str:
    """('processors', 3, 'kind') -> 'processors[3].kind'."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def _document_name(data: Any, loc: tuple[Any, ...]) -> str | None:
    """The name of the processor or state a validation error sits in, when it has one."""
    if len(loc) >= 2 and loc[0] in ("processors", "states") and isinstance(loc[1], int):
        try:
            name = data[loc[0]][loc[1]].get("name")
        except (KeyError, IndexError, TypeError, AttributeError):
            return None
        return name if isinstance(name, str) else None
    return None


def validation_diagnostics(exc: ValidationError, source: str, data: Any = None) -> list[Diagnostic]:
    diagnostics = []
    for err in exc.errors(include_url=False):
        loc = tuple(p for p in err["loc"] if not (isinstance(p, str) and p.startswith("function-")))
        # Pydantic reports a union's every branch; the tag in the location only adds noise.
        loc = tuple(p for p in loc if p not in ("str", "dict[str,any]", "list[any]", "bool", "int", "float"))
        message = err["msg"].removeprefix("Value error, ")
        if loc and loc[-1] == "[key]" and (isinstance(err.get("input"), bool) or err.get("input") is None):
            # YAML 1.1 reads unquoted on/off/yes/no/true/false/null as booleans or null.
            message += f" ({err.get('input')!r} is how YAML reads an unquoted ON, OFF, YES, NO or NULL: quote the name)"
        name = _document_name(data, loc)
        where: Location = {}
        if name and loc[0] == "processors":
            where["processor"] = name
        elif name:
            where["state"] = name
        place = location(loc)
        if len(loc) >= 2 and loc[-1] == "[key]":
            place = f"{location(loc[:-2])}, the name {err.get('input')!r}"
        diagnostics.append(error("E001", f"{source}: {place}: {message}", **where))
    return diagnostics


def validate(model: type[M], data: Any, source: str) -> M:
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise LoadError(validation_diagnostics(exc, source, data)) from None


def parse_structured(text: str, source: str) -> Any:
    """YAML (a superset of JSON) text to plain data; a syntax error names the line and column."""
    try:
        if source.endswith(".json"):
            return json.loads(text)
        return yaml.safe_load(text)
    except json.JSONDecodeError as exc:
        raise LoadError(
            [error("E000", f"{source}: line {exc.lineno}, column {exc.colno}: {exc.msg}")]
        ) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise LoadError([error("E000", f"{source}: {where}{problem}")]) from None
    except RecursionError:
        raise LoadError([error("E000", f"{source}: the document is nested too deeply")]) from None


def read_structured(path: Path) -> Any:
    source = str(path)
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise LoadError(
                [error("E000", f"{source}: the file is {size:,} bytes; the limit is {MAX_FILE_BYTES:,}")]
            )
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise LoadError([error("E000", f"{source}: no such file")]) from None
    except IsADirectoryError:
        raise LoadError([error("E000", f"{source}: is a folder, not a model file")]) from None
    except UnicodeDecodeError as exc:
        raise LoadError([error("E000", f"{source}: not UTF-8 text (byte {exc.start})")]) from None
    except OSError as exc:
        raise LoadError([error("E000", f"{source}: cannot be read: {exc.strerror}")]) from None
    return parse_structured(text, source)
