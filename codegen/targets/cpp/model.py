"""The model's own C++ files: `<model>.hpp/.cpp` (the `State` struct, `dd_reset`, `dd_step`),
`<model>_capi.cpp` (the C ABI for ctypes), `ddrt.hpp` (the arithmetic) and, when the model calls
extension functions, `platform_ext.hpp`. What the shared library is built from.

Each `_name(program, ...)` below gives one part of the template context as data; the templates
(model.hpp.j2, model.cpp.j2, capi.cpp.j2) decide how it is spelled.
"""

from __future__ import annotations

from codegen import ir
from codegen.model.document import StateClass
from codegen.project import header_lines
from codegen.targets import Context, GeneratedFile, nest
from codegen.targets.comment import comment_lines
from codegen.targets.cpp.environment import cstr, env, note
from codegen.targets.cpp.printer import CppPrinter, cpp_type, float_literal, literal, zero
from codegen.targets.mangle import static_names
from codegen.targets.printer import derivative_name, ident, parameter_value

__all__ = ["model_files"]

_GROUPS = (
    (StateClass.SENSOR, "sensors (platform)"),
    (StateClass.SENSOR_VAR, "sensor variables"),
    (StateClass.ACTIVATION, "activations"),
    (StateClass.TARGET, "targets"),
    (StateClass.ACTUATOR, "actuators (the superposition)"),
)


def _init_value(s: ir.State) -> str:
    if s.init is None:
        return zero(s.type)
    if isinstance(s.init, tuple):
        return "{" + nest([literal(c.value, s.type) for c in s.init], s.type.dims, "{}") + "}"
    return literal(s.init.value, s.type)


def _variables(program: ir.Program, statics: dict[tuple[str, str], str]) -> list[Context]:
    """Every state, then every static: its member and initial value (trace order)."""
    out = [{"member": ident(s.name), "init": _init_value(s)} for s in program.states]
    for st in program.statics:
        init = literal(st.init.value, st.type) if st.init is not None else zero(st.type)
        out.append({"member": statics[(st.processor, st.name)], "init": init})
    return out


def _member_groups(program: ir.Program, statics: dict[tuple[str, str], str]) -> list[Context]:
    """The members of `State` in groups, each under its comment: states by class, parameters, statics,
    the mates' values."""

    def member(type_: str, name: str, note_: str = "") -> dict[str, str]:
        return {"type": type_, "name": name, "note": note_}

    groups = [
        {
            "title": title,
            "members": [member(cpp_type(s.type), ident(s.name), note(s.unit, s.doc)) for s in states],
        }
        for cls, title in _GROUPS
        if (states := program.states_of(cls))
    ]
    groups.append(
        {
            "title": "parameters",
            "members": [member(cpp_type(p.type), ident(p.name)) for p in program.parameters],
        }
    )
    groups.append(
        {
            "title": "statics: persistent processor-local variables",
            "members": [
                member(cpp_type(st.type), statics[(st.processor, st.name)], st.qualified)
                for st in program.statics
            ],
        }
    )
    mates = []
    for s in program.public:
        mates.append(member(f"std::array<{cpp_type(s.type)}, {program.team_size}>", f"_m_{ident(s.name)}"))
        mates.append(member("std::int32_t", f"_mn_{ident(s.name)}"))
    groups.append(
        {"title": "the mates' public states: the first _mn_NAME values are present", "members": mates}
    )
    return groups


def _processors(program: ir.Program, printer: CppPrinter) -> list[Context]:
    """Each processor in schedule order with its statements printed (at depth 0, one text each)."""
    out = []
    for p in program.processors:
        printer.begin(p)
        statements = [{"line": s.line, "code": "\n".join(printer.stmt(s, 0))} for s in p.body]
        out.append(
            {
                "name": p.name,
                "kind": p.kind,
                "level": p.level,
                "doc": comment_lines(p.doc),
                "statements": statements,
            }
        )
    return out


def _integrations(program: ir.Program, statics: dict[tuple[str, str], str]) -> list[Context]:
    return [
        {
            "name": it.name,
            "member": statics[(it.processor, it.name)] if it.kind == "static" else ident(it.name),
            "slot": derivative_name(statics, it.processor, it.kind, it.name),
            "type": cpp_type(it.type),
            "zero": zero(it.type),
            "array": bool(it.type.dims),
        }
        for it in program.integrations
    ]


def _superposition(program: ir.Program) -> list[Context]:
    return [
        {
            "name": cstr(sp.actuator),
            "member": ident(sp.actuator),
            "terms": [(ident(t.activation), ident(t.target)) for t in sp.terms],
            "range": None if sp.range is None else [float_literal(sp.range[0]), float_literal(sp.range[1])],
        }
        for sp in program.superposition
    ]


def _platform_file(program: ir.Program) -> GeneratedFile:
    """platform_ext.hpp: the platform's C++ implementation of its functions, copied."""
    path = program.platform.implementation_path("cpp")
    if path is None or not path.is_file():
        raise ValueError(f"platform {program.platform.name!r} has no C++ implementation of its functions")
    lines = [*header_lines(program), f"copied from the platform {program.platform.name}"]
    return GeneratedFile("platform_ext.hpp", "".join(f"// {line}\n" for line in lines) + path.read_text())


def model_files(program: ir.Program) -> list[GeneratedFile]:
    """The model itself: header, source, C ABI and runtime (what the shared library is built from)."""
    name = ident(program.name)
    statics = static_names(program.statics)
    printer = CppPrinter(program, statics)
    processors = _processors(program, printer)  # first: it finds the extension functions called
    variables = _variables(program, statics)
    layout = program.trace_layout()
    context = {
        "header": header_lines(program),
        "model": cstr(program.name),
        "revision": cstr(program.revision),
        "doc": comment_lines(program.doc),
        "cycle": float_literal(program.cycle),
        "team_size": program.team_size,
        "trace_size": sum(t.type.size for t in layout),
        "groups": _member_groups(program, statics),
        "hpp": f"{name}.hpp",
        "params": [
            {"name": cstr(p.name), "member": ident(p.name), "value": literal(parameter_value(p), p.type)}
            for p in program.parameters
        ],
        "variables": variables,
        "integrations": _integrations(program, statics),
        "processors": processors,
        "superposition": _superposition(program),
        "ext": bool(printer.extensions),
        "slots": [
            {"name": cstr(t.name), "offset": t.offset, "size": t.type.size, "member": v["member"]}
            for t, v in zip(layout, variables, strict=True)
        ],
        "n_sensors": len(program.states_of(StateClass.SENSOR)),
        "n_sensor_values": sum(s.type.size for s in program.states_of(StateClass.SENSOR)),
        "public": [{"name": cstr(s.name), "member": ident(s.name)} for s in program.public],
    }
    files = [
        GeneratedFile(f"{name}.hpp", env.get_template("model.hpp.j2").render(context)),
        GeneratedFile(f"{name}.cpp", env.get_template("model.cpp.j2").render(context)),
        GeneratedFile(f"{name}_capi.cpp", env.get_template("capi.cpp.j2").render(context)),
        GeneratedFile("ddrt.hpp", env.get_template("ddrt.hpp.j2").render(context)),
    ]
    if printer.extensions:
        files.append(_platform_file(program))
    return files
