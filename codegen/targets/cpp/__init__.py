"""The C++ target: the robot's control program (C++17, standard library only).

`render(program)` gives `<model>.hpp/.cpp` (the `State` struct, `dd_reset`, `dd_step`),
`<model>_capi.cpp` (the C ABI for ctypes), `ddrt.hpp` (the arithmetic), `platform.hpp` (one
wrapper per sensor and actuator), `platform_sim.cpp` (lock-step TCP link to a simulator),
`main.cpp` (the fixed-period main loop, team communication, monitoring), `CMakeLists.txt`, and
`platform_ext.hpp` (the platform's function wrappers) when the model calls extension functions.
"""

from __future__ import annotations

import re

from codegen import ir
from codegen.comment import comment_lines
from codegen.document import StateClass
from codegen.mangle import static_names
from codegen.targets import GeneratedFile, nest, templates
from codegen.targets.cpp.printer import CppPrinter, cpp_type, float_literal, literal, zero
from codegen.targets.printer import ident, parameter_value

__all__ = ["FLAGS", "cpp_type", "render"]

# The flags that make the C++ arithmetic the one of docs/arithmetic.md (see build.py).
FLAGS = ["-std=c++17", "-O2", "-ffp-contract=off", "-fno-builtin", "-fno-fast-math"]
WARNINGS = ["-Wall", "-Wextra", "-Werror"]

_env = templates("codegen.targets.cpp")
_SAFE_STRING = re.compile(r"^[A-Za-z0-9_.:\-]*$")


def _cstr(text: str) -> str:
    """Text for a C++ string literal: only names, hex digests and numbers ever get there."""
    if not _SAFE_STRING.match(text):
        raise ValueError(f"refusing to put {text!r} into a C++ string literal")
    return text


_env.filters["cstr"] = _cstr


def _init_value(s: ir.State) -> str:
    if s.init is None:
        return zero(s.type)
    if isinstance(s.init, tuple):
        return "{" + nest([literal(c.value, s.type) for c in s.init], s.type.dims, "{}") + "}"
    return literal(s.init.value, s.type)


def model_files(program: ir.Program) -> list[GeneratedFile]:
    """The model itself: header, source, C ABI and runtime (what the shared library is built from)."""
    from codegen.project import header_lines

    header = header_lines(program)
    name = ident(program.name)
    statics = static_names(program.statics)
    printer = CppPrinter(program, statics)
    members = []
    for cls, title in (
        (StateClass.SENSOR, "sensors (platform)"),
        (StateClass.SENSOR_VAR, "sensor variables"),
        (StateClass.ACTIVATION, "activations"),
        (StateClass.TARGET, "targets"),
        (StateClass.ACTUATOR, "actuators (the superposition)"),
    ):
        for i, s in enumerate(program.states_of(cls)):
            note = " ".join(x for x in (s.unit and f"[{s.unit}]", s.doc) if x)
            members.append(
                {
                    "comment": title if i == 0 else None,
                    "type": cpp_type(s.type),
                    "name": ident(s.name),
                    "note": (comment_lines(note) or [""])[0][:160],
                }
            )
    for i, p in enumerate(program.parameters):
        members.append(
            {
                "comment": "parameters" if i == 0 else None,
                "type": cpp_type(p.type),
                "name": ident(p.name),
                "note": "",
            }
        )
    for i, st in enumerate(program.statics):
        members.append(
            {
                "comment": "statics: persistent processor-local variables" if i == 0 else None,
                "type": cpp_type(st.type),
                "name": statics[(st.processor, st.name)],
                "note": st.qualified,
            }
        )
    for i, s in enumerate(program.public):
        n = ident(s.name)
        members.append(
            {
                "comment": "the mates' public states: the first _mn_NAME values are present"
                if i == 0
                else None,
                "type": f"std::array<{cpp_type(s.type)}, {program.team_size}>",
                "name": f"_m_{n}",
                "note": "",
            }
        )
        members.append({"comment": None, "type": "std::int32_t", "name": f"_mn_{n}", "note": ""})

    resets = [f"_st->{ident(s.name)} = {_init_value(s)};" for s in program.states]
    resets += [
        f"_st->{statics[(st.processor, st.name)]} = "
        f"{literal(st.init.value, st.type) if st.init is not None else zero(st.type)};"
        for st in program.statics
    ]
    for s in program.public:
        n = ident(s.name)
        resets += [f"_st->_m_{n} = {{}};", f"_st->_mn_{n} = 0;"]

    body = []
    deriv = {}
    for it in program.integrations:
        d = "_d" + statics[(it.processor, it.name)] if it.kind == "static" else f"_d_{ident(it.name)}"
        deriv[(it.processor, it.kind, it.name)] = d
        body.append(f"    {cpp_type(it.type)} {d} = {zero(it.type)};  // derivative slot of {it.name}")
    for p in program.processors:
        printer.begin(p)
        body.append("")
        body.append(f"    // --- {p.name} ({p.kind}{f', level {p.level}' if p.level else ''})")
        body += [f"    // {line}".rstrip() for line in comment_lines(p.doc)]
        body.append("    {")
        for s in p.body:
            body.append(f"        // line {s.line}")
            body += printer.stmt(s, 2)
        body.append("    }")
    if program.integrations:
        body += ["", "    // explicit Euler, after all processors: x = x + CYCLE * x'"]
    for it in program.integrations:
        var = statics[(it.processor, it.name)] if it.kind == "static" else ident(it.name)
        d = deriv[(it.processor, it.kind, it.name)]
        c = float_literal(program.cycle)
        if it.type.dims:
            body.append(f"    ddrt::euler(_st->{var}, {c}, {d});")
        else:
            body.append(f"    _st->{var} = _st->{var} + {c} * {d};")
    body += ["", "    // the superposition: actuator = sum of activation * target, clamped to the range"]
    for sp in program.superposition:
        a = f"_st->{ident(sp.actuator)}"
        terms = [f"_st->{ident(t.activation)} * _st->{ident(t.target)}" for t in sp.terms]
        body.append(f"    {a} = {' + '.join(terms) if terms else '0.0'};")
        if sp.range is not None:
            lo, hi = float_literal(sp.range[0]), float_literal(sp.range[1])
            body.append(f"    {a} = {a} < {lo} ? {lo} : {a};")
            body.append(f"    {a} = {hi} < {a} ? {hi} : {a};")

    trace = [f"ddrt::put(_st->{ident(s.name)}, out);" for s in program.states]
    trace += [f"ddrt::put(_st->{statics[(st.processor, st.name)]}, out);" for st in program.statics]
    slots = [
        {"name": _cstr(t.name), "offset": t.offset, "size": t.type.size, "member": m}
        for t, m in zip(
            program.trace_layout(),
            [ident(s.name) for s in program.states]
            + [statics[(st.processor, st.name)] for st in program.statics],
            strict=True,
        )
    ]
    ext = bool(printer.extensions)
    context = {
        "header": header,
        "model": _cstr(program.name),
        "revision": _cstr(program.revision),
        "doc": comment_lines(program.doc),
        "cycle": float_literal(program.cycle),
        "team_size": program.team_size,
        "trace_size": sum(t.type.size for t in program.trace_layout()),
        "members": members,
        "hpp": f"{name}.hpp",
        "params": [
            {"name": ident(p.name), "member": ident(p.name), "value": literal(parameter_value(p), p.type)}
            for p in program.parameters
        ],
        "resets": resets,
        "body": body,
        "trace": trace,
        "ext": ext,
        "slots": slots,
        "n_sensors": len(program.states_of(StateClass.SENSOR)),
        "n_sensor_values": sum(s.type.size for s in program.states_of(StateClass.SENSOR)),
        "public": [{"name": _cstr(s.name), "member": ident(s.name)} for s in program.public],
        "actuators": [
            {"name": _cstr(sp.actuator), "member": ident(sp.actuator)} for sp in program.superposition
        ],
    }
    cap_params = [{"name": _cstr(p.name), "member": ident(p.name)} for p in program.parameters]
    files = [
        GeneratedFile(f"{name}.hpp", _env.get_template("model.hpp.j2").render(context)),
        GeneratedFile(f"{name}.cpp", _env.get_template("model.cpp.j2").render(context)),
        GeneratedFile(
            f"{name}_capi.cpp", _env.get_template("capi.cpp.j2").render({**context, "params": cap_params})
        ),
        GeneratedFile("ddrt.hpp", _env.get_template("ddrt.hpp.j2").render(context)),
    ]
    if ext:
        path = program.platform.implementation_path("cpp")
        if path is None or not path.is_file():
            raise ValueError(f"platform {program.platform.name!r} has no C++ implementation of its functions")
        copied = "".join(
            f"// {line}\n" for line in [*header, f"copied from the platform {program.platform.name}"]
        )
        files.append(GeneratedFile("platform_ext.hpp", copied + path.read_text()))
    return files


def render(program: ir.Program) -> list[GeneratedFile]:
    from codegen.targets.cpp.robot import robot_files

    return model_files(program) + robot_files(program)
