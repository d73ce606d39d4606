"""The wire layout of the team protocol (paper 3.5), synthesized from a program's public states.

A message is a 16-byte header (magic b"DDTP", version, robot id, cycle: little-endian uint32s)
followed by the public values in `Program.public` order: float as an IEEE double, int as an
int32, bool as one byte 0 or 1, all little-endian with no padding. The version is a 32-bit hash
of the public-state layout (names, types, order), so robots only accept messages of their own layout.
"""

from __future__ import annotations

import hashlib
import math
import random
import struct
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TypedDict

from codegen.ir import Program
from codegen.targets.mangle import mangle

MAGIC = b"DDTP"
# Revision of the framing itself (header, encodings); it is hashed into every version.
WIRE_FORMAT = 1
HEADER = struct.Struct("<4sIII")
HEADER_SIZE = HEADER.size

# type -> (struct code, size in bytes, C++ member type)
ENCODINGS = {
    "float": ("d", 8, "double"),
    "int": ("i", 4, "std::int32_t"),
    "bool": ("B", 1, "bool"),
}

# The header members of `dd_protocol::Message`; a public state of one of these names needs another.
_HEADER_MEMBERS = frozenset({"robot_id", "cycle"})


def cpp_members(names: list[str]) -> dict[str, str]:
    """The `dd_protocol::Message` members of the public states: `["new", "cycle", "x"]` ->
    `{"new": "_k_new", "cycle": "_k_cycle", "x": "x"}`.

    The same mangling as every other target (codegen.targets.mangle), so that the C++ program names a
    public state alike in its state struct and in the message; names with a leading `_` belong
    to the generator, so the header members' stand-ins cannot meet a model name.
    """
    return {n: "_k_" + n if n in _HEADER_MEMBERS else mangle(n) for n in names}


@dataclass(frozen=True, slots=True)
class Field:
    name: str
    type: str  # float, int or bool
    offset: int  # bytes from the start of the message
    size: int
    member: str  # the C++ member name (see cpp_members)

    @property
    def code(self) -> str:
        return ENCODINGS[self.type][0]

    @property
    def cpp_type(self) -> str:
        return ENCODINGS[self.type][2]


@dataclass(frozen=True, slots=True)
class ProtocolLayout:
    version: int
    size: int
    fields: tuple[Field, ...]

    @property
    def body_format(self) -> str:
        return "<" + "".join(f.code for f in self.fields)

    def encode(self, robot_id: int, cycle: int, values: Mapping[str, float]) -> bytes:
        """The reference encoding the test vectors are made with (the generated codecs must agree)."""
        body = []
        for f in self.fields:
            v = values[f.name]
            body.append(float(v) if f.type == "float" else int(v))
        return HEADER.pack(MAGIC, self.version, robot_id, cycle) + struct.pack(self.body_format, *body)


def version_of(fields: list[tuple[str, str]]) -> int:
    """The 32-bit layout hash: `[("a_keep", "float")]` -> the first 4 bytes of a sha256, little-endian."""
    text = f"dd-team-protocol/{WIRE_FORMAT}\n" + "".join(f"{name}:{t}\n" for name, t in fields)
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:4], "little")


def layout(program: Program) -> ProtocolLayout:
    """The message layout of a program's public states (scalars only, the checker ensures it)."""
    fields, offset = [], HEADER_SIZE
    members = cpp_members([s.name for s in program.public])
    for s in program.public:
        size = ENCODINGS[s.type.base][1]
        fields.append(Field(s.name, s.type.base, offset, size, members[s.name]))
        offset += size
    return ProtocolLayout(version_of([(f.name, f.type) for f in fields]), offset, tuple(fields))


class Message(TypedDict):
    """A test vector: a message (header fields and values) with the bytes it encodes to, as hex."""

    robot_id: int
    cycle: int
    values: dict[str, float]  # ints and bools as themselves (floats to a type checker)
    hex: str


def vectors(lay: ProtocolLayout, count: int = 8) -> list[Message]:
    """Messages with their expected bytes: zeros, simple values, the extremes, then seeded random ones."""
    extremes: dict[str, list[float]] = {
        "float": [-0.0, 5e-324, 1.7976931348623157e308, -math.pi],
        "int": [-(2**31), 2**31 - 1],
    }
    samples: list[tuple[int, int, dict[str, float]]] = [
        (0, 0, {f.name: _zero(f.type) for f in lay.fields}),
        (1, 1, {f.name: {"float": 1.5, "int": 7, "bool": True}[f.type] for f in lay.fields}),
        (
            2**32 - 1,
            2**32 - 1,
            {
                f.name: (i % 2 == 0) if f.type == "bool" else extremes[f.type][i % len(extremes[f.type])]
                for i, f in enumerate(lay.fields)
            },
        ),
    ]
    rng = random.Random(lay.version)
    while len(samples) < count:
        values: dict[str, float] = {}
        for f in lay.fields:
            if f.type == "float":
                values[f.name] = rng.uniform(-1000.0, 1000.0)
            elif f.type == "int":
                values[f.name] = rng.randint(-(2**31), 2**31 - 1)
            else:
                values[f.name] = rng.random() < 0.5
        samples.append((rng.randint(0, 15), rng.randint(0, 2**32 - 1), values))
    return [{"robot_id": r, "cycle": c, "values": v, "hex": lay.encode(r, c, v).hex()} for r, c, v in samples]


def _zero(t: str) -> float:
    return {"float": 0.0, "int": 0, "bool": False}[t]
