"""The robot program around the model: platform interface, simulator platform, main loop, CMake."""

from __future__ import annotations

from codegen import ir
from codegen.model.document import StateClass
from codegen.project import header_lines
from codegen.targets import Context, GeneratedFile
from codegen.targets.comment import comment_lines
from codegen.targets.cpp.environment import FLAGS, WARNINGS, cstr, env, note
from codegen.targets.cpp.printer import cpp_type, float_literal
from codegen.targets.printer import ident
from codegen.targets.protocol.layout import layout

__all__ = ["robot_files"]


def _sensors(program: ir.Program) -> list[Context]:
    """The sensors with their place in the flat row of sensor values the platform fills."""
    sensors, offset = [], 0
    for s in program.states_of(StateClass.SENSOR):
        sensors.append(
            {
                "name": ident(s.name),
                "member": ident(s.name),
                "type": cpp_type(s.type),
                "base": str(s.type),
                "size": s.type.size,
                "offset": offset,
                "note": note(s.unit, s.doc),
            }
        )
        offset += s.type.size
    return sensors


def robot_files(program: ir.Program) -> list[GeneratedFile]:
    name = ident(program.name)
    sensors = _sensors(program)
    actuators = [
        {
            "name": ident(sp.actuator),
            "member": ident(sp.actuator),
            "note": (comment_lines(program.state(sp.actuator).doc) or [""])[0][:160],
        }
        for sp in program.superposition
    ]
    fields = {f.name: f.member for f in layout(program).fields}
    context = {
        "header": header_lines(program),
        "model": cstr(program.name),
        "revision": cstr(program.revision),
        "platform": cstr(program.platform.name),
        "name": name,
        "hpp": f"{name}.hpp",
        "cycle": float_literal(program.cycle),
        "sensors": sensors,
        "n_values": sum(s["size"] for s in sensors),
        "actuators": actuators,
        "actuator_list": ", ".join(a["name"] for a in actuators) or "none",
        "public": [{"member": ident(s.name), "field": fields[s.name]} for s in program.public],
        "params": [{"name": cstr(p.name), "member": ident(p.name)} for p in program.parameters],
        "flags": " ".join(f for f in [*FLAGS, *WARNINGS] if not f.startswith(("-std", "-O"))),
    }
    return [
        GeneratedFile(path, env.get_template(f"{template}.j2").render(context))
        for path, template in (
            ("platform.hpp", "platform.hpp"),
            ("platform_sim.cpp", "platform_sim.cpp"),
            ("main.cpp", "main.cpp"),
            ("CMakeLists.txt", "CMakeLists.txt"),
        )
    ]
