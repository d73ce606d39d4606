"""Model documents as the service stores them: canonical JSON, content hash, size limits.

A document is an open JSON object; the checker judges its content. Here we only make sure it can
be stored and hashed the same way on every database: JSON-compatible, no NaN, bounded in size.
"""

from __future__ import annotations

import datetime as dt
import hashlib
import json
from typing import Any

import yaml

from backend.core.config import Limits


class DocumentError(ValueError):
    """A document the service refuses to store; `loc` names the offending field, as in a 422 answer."""

    def __init__(self, loc: list[str | int], message: str, status: int = 422):
        super().__init__(message)
        self.loc = loc
        self.message = message
        self.status = status


def canonical_json(document: Any) -> bytes:
    """The byte string that is hashed: sorted keys, no spaces, UTF-8.

    >>> canonical_json({"b": 1, "a": [True, None]})
    b'{"a":[true,null],"b":1}'
    """
    try:
        text = json.dumps(
            document, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False
        )
        return text.encode("utf-8")
    except ValueError as exc:  # NaN/Infinity, or a lone surrogate that UTF-8 cannot encode
        raise DocumentError(["document"], f"not storable as JSON: {exc}") from None
    except (TypeError, RecursionError) as exc:
        raise DocumentError(["document"], f"not a JSON document: {exc}") from None


def content_hash(document: Any) -> str:
    return hashlib.sha256(canonical_json(document)).hexdigest()


def enforce_limits(document: Any, limits: Limits, loc: list[str | int] | None = None) -> None:
    """Raise DocumentError naming the field when `document` exceeds one of `limits`."""
    loc = loc or ["body", "document"]
    if not isinstance(document, dict):
        raise DocumentError(loc, "a model document must be a JSON object")
    check_shape(document, limits, loc)
    name = document.get("name")
    if isinstance(name, str) and len(name) > limits.max_name_chars:
        raise DocumentError([*loc, "name"], f"longer than {limits.max_name_chars} characters")
    processors = document.get("processors")
    if isinstance(processors, list):
        if len(processors) > limits.max_processors:
            raise DocumentError(
                [*loc, "processors"],
                f"{len(processors)} processors, more than the limit of {limits.max_processors}",
                status=413,
            )
        for i, processor in enumerate(processors):
            if not isinstance(processor, dict):
                continue
            code = processor.get("code")
            if isinstance(code, str) and len(code) > limits.max_code_chars:
                raise DocumentError(
                    [*loc, "processors", i, "code"],
                    f"code of {len(code)} characters, more than the limit of {limits.max_code_chars}",
                    status=413,
                )
            _check_name(processor, limits, [*loc, "processors", i])
    states = document.get("states")
    if isinstance(states, list):
        if len(states) > limits.max_states:
            raise DocumentError(
                [*loc, "states"],
                f"{len(states)} states, more than the limit of {limits.max_states}",
                status=413,
            )
        for i, state in enumerate(states):
            if isinstance(state, dict):
                _check_name(state, limits, [*loc, "states", i])


def _check_name(item: dict, limits: Limits, loc: list[str | int]) -> None:
    name = item.get("name")
    if isinstance(name, str) and len(name) > limits.max_name_chars:
        raise DocumentError([*loc, "name"], f"longer than {limits.max_name_chars} characters")


# Upper bound on JSON nodes: a YAML file with nested aliases can expand to far more than its size.
MAX_NODES = 2_000_000


def check_shape(document: Any, limits: Limits, loc: list[str | int]) -> None:
    """Depth and node count, iteratively (a recursive walk would itself overflow on deep input)."""
    stack: list[tuple[Any, int]] = [(document, 1)]
    nodes = 0
    while stack:
        value, depth = stack.pop()
        nodes += 1
        if nodes > MAX_NODES:
            raise DocumentError(loc, f"more than {MAX_NODES} values", status=413)
        if isinstance(value, dict | list):
            if depth > limits.max_document_depth:
                raise DocumentError(loc, f"nested deeper than {limits.max_document_depth} levels")
            children = value.values() if isinstance(value, dict) else value
            stack.extend((child, depth + 1) for child in children)


def from_yaml_value(value: Any, path: str = "") -> Any:
    """Turn what yaml.safe_load gives into plain JSON values: dates become ISO strings, keys strings.

    >>> from_yaml_value({1: dt.date(2000, 7, 1)})
    {'1': '2000-07-01'}
    """
    if isinstance(value, dict):
        return {str(k): from_yaml_value(v, f"{path}.{k}") for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [from_yaml_value(v, f"{path}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, dt.date | dt.datetime):
        return value.isoformat()
    if value is None or isinstance(value, str | int | float | bool):
        return value
    raise DocumentError(["file"], f"{path or 'document'}: {type(value).__name__} is not a JSON value")


def parse_file(filename: str, data: bytes, limits: Limits) -> dict[str, Any]:
    """A model document from an uploaded file: JSON if it is named *.json, else YAML (which reads
    JSON too). Problems are DocumentErrors located at `file`."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise DocumentError(["file"], f"not UTF-8 text: {exc}") from None
    try:
        loaded = json.loads(text) if filename.lower().endswith(".json") else yaml.safe_load(text)
    except (ValueError, yaml.YAMLError) as exc:
        raise DocumentError(["file"], f"{filename}: not valid YAML/JSON: {exc}") from None
    if not isinstance(loaded, dict):
        raise DocumentError(["file"], f"{filename}: a model document must be a mapping at the top level")
    # Bound size and depth before converting: nested YAML aliases expand far beyond the file size.
    check_shape(loaded, limits, ["file"])
    return from_yaml_value(loaded)
