"""The C++ target: the robot's control program (C++17, standard library only).

`render(program)` gives the model's files (model.py: `<model>.hpp/.cpp`, `<model>_capi.cpp`,
`ddrt.hpp`, `platform_ext.hpp` when the model calls extension functions) and the robot program
around it (robot.py: `platform.hpp`, `platform_sim.cpp`, `main.cpp`, `CMakeLists.txt`).
build.py compiles them with g++; controller.py loads the model's library through ctypes.
"""

from __future__ import annotations

from codegen import ir
from codegen.targets import GeneratedFile
from codegen.targets.cpp.environment import FLAGS, WARNINGS
from codegen.targets.cpp.model import model_files
from codegen.targets.cpp.printer import cpp_type
from codegen.targets.cpp.robot import robot_files

__all__ = ["FLAGS", "WARNINGS", "cpp_type", "model_files", "render"]


def render(program: ir.Program) -> list[GeneratedFile]:
    return model_files(program) + robot_files(program)
