"""The monitor target (paper 3.4): `monitor.json`, the key to the flat trace vector of a program.

The monitoring dashboard, the simulator's trace files and external tools decode a trace with it:
every traceable state (and every static of a finite state machine, as "processor.name") with its
class, type, unit, range, owning processor and its offset and size in the vector of doubles.
"""

from __future__ import annotations

import hashlib
import json
import math
from typing import NotRequired, TypedDict

from jinja2 import Environment, PackageLoader, StrictUndefined

from codegen.ir import Program
from codegen.project import with_header
from codegen.targets import GeneratedFile

__all__ = ["FORMAT", "FORMAT_VERSION", "describe", "layout_hash", "render"]

FORMAT = "dd-designer.monitor"
FORMAT_VERSION = 1

_env = Environment(
    loader=PackageLoader("codegen.targets.monitor", "templates"),
    undefined=StrictUndefined,
    keep_trailing_newline=True,
    autoescape=False,
)
_env.filters["json"] = lambda value: json.dumps(value, allow_nan=False)
_env.filters["json_rows"] = lambda rows: (
    "[\n" + ",\n".join("    " + json.dumps(r, allow_nan=False) for r in rows) + "\n  ]" if rows else "[]"
)


# One trace slot as monitor.json describes it (functional form: "class" is a keyword).
SlotEntry = TypedDict(
    "SlotEntry",
    {
        "name": str,
        "class": str,
        "type": str,
        "base": str,
        "dims": list[int],
        "unit": str | None,
        "range": list[float | int | bool | str] | None,
        "processor": str | None,
        "offset": int,
        "size": int,
        "public": bool,
        "doc": str | None,
        "integrated": NotRequired[bool],
    },
)


def _number(x: float | int | bool) -> float | int | bool | str:
    """JSON has no infinities: they (and NaN) are written as the strings "inf", "-inf", "nan"."""
    if isinstance(x, float) and not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    return x


def describe(program: Program) -> list[SlotEntry]:
    """One entry per trace slot, in trace order: what a decoder needs to know about it."""
    states = {s.name: s for s in program.states}
    statics = {st.qualified: st for st in program.statics}
    entries = []
    for slot in program.trace_layout():
        s = states.get(slot.name)
        entry: SlotEntry = {
            "name": slot.name,
            "class": slot.cls,
            "type": str(slot.type),
            "base": slot.type.base,
            "dims": list(slot.type.dims),
            "unit": s.unit if s else None,
            "range": [_number(x) for x in s.range] if s and s.range else None,
            "processor": slot.processor,
            "offset": slot.offset,
            "size": slot.type.size,
            "public": bool(s and s.public),
            "doc": s.doc if s else None,
        }
        if s is None and slot.name in statics:
            entry["integrated"] = statics[slot.name].integrated
        elif s is not None:
            entry["integrated"] = s.integrated
        entries.append(entry)
    return entries


def layout_hash(slots: list[SlotEntry]) -> str:
    """16 hex digits of the sha256 of the slots' "name:type:offset" lines: equal hashes, equal traces."""
    text = "".join(f"{e['name']}:{e['type']}:{e['offset']}\n" for e in slots)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def render(program: Program) -> list[GeneratedFile]:
    slots = describe(program)
    context = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "model": program.name,
        "revision": program.revision,
        "cycle": program.cycle,
        "team_size": program.team_size,
        "length": sum(e["size"] for e in slots),
        "layout_hash": layout_hash(slots),
        "states": slots,
        "parameters": [
            {"name": p.name, "type": str(p.type), "value": _number(p.value)} for p in program.parameters
        ],
    }
    file = GeneratedFile("monitor.json", _env.get_template("monitor.json.j2").render(context))
    return [GeneratedFile(file.path, with_header(program, file))]
