"""The team protocol target (paper 3.5): a Python and a C++ codec of the public states, and test vectors.

`render(program)` gives `protocol.py`, `protocol.hpp` and `protocol_vectors.json`; the layout
and its version hash are in `codegen.targets.protocol.layout`.
"""

from __future__ import annotations

import json

from codegen.ir import Program
from codegen.project import with_header
from codegen.targets import GeneratedFile, templates
from codegen.targets.protocol.layout import ProtocolLayout, layout, vectors

__all__ = ["ProtocolLayout", "layout", "render"]

_env = templates("codegen.targets.protocol")
# Only checked identifiers and numbers reach the codecs; a JSON string is a valid Python string.
_env.filters["pystr"] = json.dumps
_env.filters["json"] = json.dumps
_env.filters["json_rows"] = lambda rows: (
    "[\n" + ",\n".join("    " + json.dumps(r) for r in rows) + "\n  ]" if rows else "[]"
)


def render(program: Program) -> list[GeneratedFile]:
    lay = layout(program)
    context = {
        "model": program.name,
        "revision": program.revision,
        "version": lay.version,
        "version_hex": f"0x{lay.version:08X}",
        "size": lay.size,
        "fields": lay.fields,
        # Traceability: the processor that writes each public state.
        "writers": {st.name: st.writer or "the platform" for st in program.public},
        "body_format": lay.body_format,
        "field_table": [
            {"name": f.name, "type": f.type, "offset": f.offset, "size": f.size} for f in lay.fields
        ],
        "messages": vectors(lay),
    }
    files = [
        GeneratedFile(name, _env.get_template(f"{name}.j2").render(context))
        for name in ("protocol.py", "protocol.hpp", "protocol_vectors.json")
    ]
    return [GeneratedFile(f.path, with_header(program, f)) for f in files]
