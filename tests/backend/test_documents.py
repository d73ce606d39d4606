"""backend/documents.py: canonical JSON, content hash, limits."""

from __future__ import annotations

import datetime as dt
import json
import random

import pytest
from hypothesis import given
from hypothesis import strategies as st

from backend.core.config import Limits
from backend.documents import DocumentError, canonical_json, content_hash, enforce_limits, from_yaml_value

json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False, allow_infinity=False) | st.text(),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(), children, max_size=4),
    max_leaves=30,
)


def _shuffled(value, rng):
    if isinstance(value, dict):
        items = list(value.items())
        rng.shuffle(items)
        return {k: _shuffled(v, rng) for k, v in items}
    if isinstance(value, list):
        return [_shuffled(v, rng) for v in value]
    return value


@given(st.dictionaries(st.text(), json_values, max_size=6), st.integers())
def test_the_hash_ignores_key_order_and_round_trips(document, seed):
    shuffled = _shuffled(document, random.Random(seed))
    assert content_hash(shuffled) == content_hash(document)
    assert json.loads(canonical_json(document)) == document


def test_canonical_form():
    assert canonical_json({"b": [1, 2.5], "a": "ü"}) == '{"a":"ü","b":[1,2.5]}'.encode()


@pytest.mark.parametrize("value", [float("nan"), float("inf"), "\ud800", {1, 2}])
def test_unstorable_values(value):
    with pytest.raises(DocumentError):
        canonical_json({"x": value})


def test_limits_name_the_field():
    limits = Limits(max_processors=2, max_code_chars=5, max_name_chars=4, max_document_depth=3)
    cases = [
        ({"processors": [{}, {}, {}]}, ["body", "document", "processors"], 413),
        ({"processors": [{"code": "123456"}]}, ["body", "document", "processors", 0, "code"], 413),
        ({"processors": [{"name": "long!"}]}, ["body", "document", "processors", 0, "name"], 422),
        ({"name": "long!"}, ["body", "document", "name"], 422),
        ({"a": {"b": {"c": {}}}}, ["body", "document"], 422),
        (["not", "a", "mapping"], ["body", "document"], 422),
    ]
    for document, loc, status in cases:
        with pytest.raises(DocumentError) as caught:
            enforce_limits(document, limits)
        assert (caught.value.loc, caught.value.status) == (loc, status), document
    enforce_limits({"name": "ok", "processors": [{"name": "p", "code": "x;"}], "a": {"b": {}}}, limits)


def test_yaml_values_become_json_values():
    assert from_yaml_value({"d": dt.date(2001, 1, 2), 3: [dt.datetime(2001, 1, 2, 3, 4)]}) == {
        "d": "2001-01-02",
        "3": ["2001-01-02T03:04:00"],
    }
    with pytest.raises(DocumentError):
        from_yaml_value({"b": b"bytes"})
