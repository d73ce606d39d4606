"""Structural diff of two model documents, for team review.

Processors and states are matched by name, parameters by key; each changed processor carries a
unified diff of its `code`. A change that touches nothing but `layout` (editor positions) is marked
layout-only, so that reviewers can skip it. Documents are taken as they are stored: anything that is
not the expected shape (a list where a mapping should be, an unnamed entry) is still compared.
"""

from __future__ import annotations

import difflib
from typing import Any

from backend.documents import canonical_json

# Top-level fields with their own section in the diff.
SECTIONS = ("processors", "states", "parameters", "layout")


def _by_name(items: Any) -> dict[str, Any]:
    """Entries of a processors/states list keyed by name; an unnamed or duplicate entry by position."""
    if not isinstance(items, list):
        return {} if items is None else {"#": items}
    keyed: dict[str, Any] = {}
    for i, item in enumerate(items):
        name = item.get("name") if isinstance(item, dict) else None
        key = name if isinstance(name, str) and name not in keyed else f"#{i}"
        keyed[key] = item
    return keyed


def _field_changes(old: Any, new: Any, skip: tuple[str, ...] = ("name",)) -> list[dict[str, Any]]:
    if not isinstance(old, dict) or not isinstance(new, dict):
        return [] if old == new else [{"field": "", "old": old, "new": new}]
    changes = []
    for key in sorted(set(old) | set(new), key=str):
        if key in skip:
            continue
        if old.get(key) != new.get(key) or (key in old) != (key in new):
            changes.append({"field": str(key), "old": old.get(key), "new": new.get(key)})
    return changes


def code_diff(name: str, old: Any, new: Any) -> str | None:
    """Unified diff of two code texts, None if equal.

    >>> print(code_diff("p", "x = 1;\\n", "x = 2;\\n"), end="")
    --- a/p
    +++ b/p
    @@ -1 +1 @@
    -x = 1;
    +x = 2;
    """
    old_text = "" if old is None else str(old)
    new_text = "" if new is None else str(new)
    if old_text == new_text:
        return None
    lines = difflib.unified_diff(
        old_text.splitlines(keepends=True), new_text.splitlines(keepends=True), f"a/{name}", f"b/{name}"
    )
    return "".join(line if line.endswith("\n") else line + "\n" for line in lines)


def _keyed_diff(old: dict[str, Any], new: dict[str, Any]) -> tuple[list[str], list[str], list[str]]:
    added = [k for k in new if k not in old]
    removed = [k for k in old if k not in new]
    common = [k for k in new if k in old and old[k] != new[k]]
    return added, removed, common


def diff_documents(old: Any, new: Any) -> dict[str, Any]:
    """The structural difference from `old` to `new` (the Diff wire model without revision ids)."""
    old = old if isinstance(old, dict) else {}
    new = new if isinstance(new, dict) else {}

    old_p, new_p = _by_name(old.get("processors")), _by_name(new.get("processors"))
    added, removed, common = _keyed_diff(old_p, new_p)
    processors = {
        "added": added,
        "removed": removed,
        "changed": [
            {
                "name": name,
                "changes": _field_changes(old_p[name], new_p[name], skip=("name", "code")),
                "code_diff": code_diff(
                    name,
                    old_p[name].get("code") if isinstance(old_p[name], dict) else None,
                    new_p[name].get("code") if isinstance(new_p[name], dict) else None,
                ),
            }
            for name in common
        ],
    }

    old_s, new_s = _by_name(old.get("states")), _by_name(new.get("states"))
    added, removed, common = _keyed_diff(old_s, new_s)
    states = {
        "added": added,
        "removed": removed,
        "changed": [{"name": n, "changes": _field_changes(old_s[n], new_s[n])} for n in common],
    }

    old_par = old.get("parameters") if isinstance(old.get("parameters"), dict) else {}
    new_par = new.get("parameters") if isinstance(new.get("parameters"), dict) else {}
    added, removed, common = _keyed_diff(old_par, new_par)
    parameters = {
        "added": {k: new_par[k] for k in added},
        "removed": {k: old_par[k] for k in removed},
        "changed": [{"field": k, "old": old_par[k], "new": new_par[k]} for k in common],
    }

    other = _field_changes(
        {k: v for k, v in old.items() if k not in SECTIONS},
        {k: v for k, v in new.items() if k not in SECTIONS},
        skip=(),
    )
    for key, section in (("processors", processors), ("states", states), ("parameters", parameters)):
        differs = old.get(key) != new.get(key) or (key in old) != (key in new)
        if differs and not any(section.values()):
            # A change the section cannot show (not a list/mapping, null against missing): as a whole.
            other.append({"field": key, "old": old.get(key), "new": new.get(key)})
    layout_changed = old.get("layout") != new.get("layout") or ("layout" in old) != ("layout" in new)
    identical = canonical_json(old) == canonical_json(new)
    structural = bool(
        processors["added"]
        or processors["removed"]
        or processors["changed"]
        or states["added"]
        or states["removed"]
        or states["changed"]
        or parameters["added"]
        or parameters["removed"]
        or parameters["changed"]
        or other
    )
    return {
        "identical": identical,
        "layout_only": layout_changed and not structural,
        "layout_changed": layout_changed,
        "processors": processors,
        "states": states,
        "parameters": parameters,
        "other": other,
    }
