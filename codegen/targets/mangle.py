"""Identifiers of a model as they appear in generated code, the same in every target.

Model names are validated by `codegen.model.names` (a letter first, no `__`). A name that would collide
with a keyword, builtin or standard name of Python or C++ (or a C/POSIX macro) becomes `_k_NAME`;
names that start with `_` belong to the generator, so no mangled name can meet a model name.
"""

from __future__ import annotations

import builtins
import keyword
from collections.abc import Sequence
from functools import cache
from pathlib import Path

from codegen.ir import Static

_PYTHON = frozenset(keyword.kwlist) | frozenset(keyword.softkwlist) | frozenset(dir(builtins))

_CPP_KEYWORDS = frozenset(
    [
        "alignas",
        "alignof",
        "and",
        "and_eq",
        "asm",
        "auto",
        "bitand",
        "bitor",
        "bool",
        "break",
        "case",
        "catch",
        "char",
        "char8_t",
        "char16_t",
        "char32_t",
        "class",
        "compl",
        "concept",
        "const",
        "consteval",
        "constexpr",
        "constinit",
        "const_cast",
        "continue",
        "co_await",
        "co_return",
        "co_yield",
        "decltype",
        "default",
        "delete",
        "do",
        "double",
        "dynamic_cast",
        "else",
        "enum",
        "explicit",
        "export",
        "extern",
        "false",
        "final",
        "float",
        "for",
        "friend",
        "goto",
        "if",
        "import",
        "inline",
        "int",
        "long",
        "module",
        "mutable",
        "namespace",
        "new",
        "noexcept",
        "not",
        "not_eq",
        "nullptr",
        "operator",
        "or",
        "or_eq",
        "override",
        "private",
        "protected",
        "public",
        "reflexpr",
        "register",
        "reinterpret_cast",
        "requires",
        "return",
        "short",
        "signed",
        "sizeof",
        "static",
        "static_assert",
        "static_cast",
        "struct",
        "switch",
        "synchronized",
        "template",
        "this",
        "thread_local",
        "throw",
        "true",
        "try",
        "typedef",
        "typeid",
        "typename",
        "union",
        "unsigned",
        "using",
        "virtual",
        "void",
        "volatile",
        "wchar_t",
        "while",
        "xor",
        "xor_eq",
    ]
)

# Names the generated code itself uses unqualified, and the C and POSIX names a model file may
# meet at namespace scope (types, functions, objects of <cmath>, <cstdint>, <cstdio>, ...).
_GENERATED = frozenset(
    [
        "self",
        "sensors",
        "mates",
        "math",
        "std",
        "main",
        "ddrt",
        "dd_model",
        "dd_platform",
        "dd_protocol",
        "dd_reset",
        "dd_step",
        "State",
        "Controller",
        "MONITOR",
        "int8_t",
        "int16_t",
        "int32_t",
        "int64_t",
        "uint8_t",
        "uint16_t",
        "uint32_t",
        "uint64_t",
        "size_t",
        "ssize_t",
        "ptrdiff_t",
        "intptr_t",
        "uintptr_t",
        "nullptr_t",
        "max_align_t",
        "time_t",
        "clock_t",
        "timespec",
        "printf",
        "fprintf",
        "sprintf",
        "snprintf",
        "puts",
        "exit",
        "abort",
        "malloc",
        "free",
        "memcpy",
        "memset",
        "strlen",
        "signal",
        "socket",
        "bind",
        "listen",
        "accept",
        "connect",
        "send",
        "recv",
        "close",
        "read",
        "write",
        "poll",
        "select",
        "sleep",
        "usleep",
        "time",
        "clock",
        "nanosleep",
        "clock_nanosleep",
        "environ",
        "errno",
        "stdin",
        "stdout",
        "stderr",
        "NULL",
        "EOF",
    ]
)
# The members of the generated Python Controller and C++ State besides the model's names.
_MEMBERS = frozenset(
    {"step", "reset", "get", "set", "set_param", "params", "public", "trace", "cycle_count"}
    | {"MODEL", "REVISION", "SENSORS", "ACTUATORS", "PUBLIC", "PARAMETERS", "TRACE_SIZE", "TEAM_SIZE"}
    | {"dd_defaults", "dd_trace"}
)


@cache
def _macros() -> frozenset[str]:
    path = Path(__file__).parent / "cpp" / "macros.txt"
    lines = path.read_text().splitlines()
    return frozenset(line.strip() for line in lines if line.strip() and not line.startswith("#"))


def reserved() -> frozenset[str]:
    """Every identifier a model name must not become verbatim in Python or C++."""
    return _PYTHON | _CPP_KEYWORDS | _GENERATED | _MEMBERS | _macros()


@cache
def mangle(name: str) -> str:
    """The identifier for model name `name` in generated code: `class` -> `_k_class`, `phi` -> `phi`."""
    return "_k_" + name if name in reserved() else name


def static_names(statics: Sequence[Static]) -> dict[tuple[str, str], str]:
    """Generated names of the statics (processor, name) -> `_s_PROC_NAME`, indexed if two would meet."""
    names = {(s.processor, s.name): f"_s_{s.processor}_{s.name}" for s in statics}
    if len(set(names.values())) != len(names):
        names = {(s.processor, s.name): f"_s{i}_{s.name}" for i, s in enumerate(statics)}
    return names
