"""The Python target: the simulation model, a module with a `Controller` class (see the template).

`render(program)` gives `<model>.py` (and `platform_ext.py`, the platform's wrappers, when the
model calls extension functions); `load_controller(program)` renders into a cache folder, imports
the module and returns its `Controller` class.

Each `_name(program, ...)` below gives one part of the template context as data (the printer
gives each statement's text); controller.py.j2 and its macros decide how it is spelled.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import os
import shutil
import sys
import tempfile
from pathlib import Path
from typing import TypedDict

from codegen import ir
from codegen.model.document import StateClass
from codegen.project import header_lines
from codegen.targets import Context, GeneratedFile, nest, templates
from codegen.targets.comment import comment_lines
from codegen.targets.mangle import static_names
from codegen.targets.printer import derivative_name, ident, parameter_value
from codegen.targets.python.printer import PythonPrinter, float_literal, literal, zero

__all__ = ["load_controller", "module_name", "monitor_table", "render"]

_env = templates("codegen.targets.python")
# repr() of str, int, float, bool, None, lists, tuples and dicts of them is a Python literal that
# evaluates to the same value: the one way model text (units, docs) enters code, not comments.
_env.filters["pyrepr"] = repr

_CONV = {"float": "_as_float", "int": "_as_int", "bool": "_as_bool"}
# The runtime is copied from the line that starts its code: its imports are the template's.
_RUNTIME_START = "# --- the arithmetic"


def module_name(program: ir.Program) -> str:
    return ident(program.name)


def runtime() -> str:
    """The code of runtime.py below its imports, as every controller carries it."""
    text = (Path(__file__).parent / "runtime.py").read_text()
    return text[text.index(_RUNTIME_START) :].rstrip("\n")


def _init_value(s: ir.State) -> str:
    if s.init is None:
        return zero(s.type)
    if isinstance(s.init, tuple):
        flat = [literal(c.value, s.type) for c in s.init]
        return nest(flat, s.type.dims, "[]")
    return literal(s.init.value, s.type)


def _extensions(program: ir.Program) -> list[dict[str, str]]:
    out = []
    for f in program.platform.functions:
        impl = f.python
        if not impl.isidentifier() or "__" in impl:
            raise ValueError(f"platform function {f.name!r}: {impl!r} is not a Python identifier")
        out.append({"name": ident(f.name), "impl": impl})
    return out


# One trace slot of a controller's MONITOR table (functional form: "class" is a keyword).
MonitorEntry = TypedDict(
    "MonitorEntry",
    {
        "name": str,
        "class": str,
        "type": str,
        "unit": str | None,
        "range": list[float] | None,
        "processor": str | None,
        "offset": int,
    },
)


def monitor_table(program: ir.Program) -> list[MonitorEntry]:
    """Every trace slot: name, class, type, unit, range, processor, offset (JSON-able)."""
    by_name = {s.name: s for s in program.states}
    monitor: list[MonitorEntry] = []
    for slot in program.trace_layout():
        s = by_name.get(slot.name)
        monitor.append(
            {
                "name": slot.name,
                "class": slot.cls,
                "type": str(slot.type),
                "unit": s.unit if s else None,
                "range": list(s.range) if s and s.range else None,
                "processor": slot.processor,
                "offset": slot.offset,
            }
        )
    return monitor


def _variables(program: ir.Program, statics: dict[tuple[str, str], str]) -> list[Context]:
    """Every state, then every static: attribute name, type and initial value (trace order)."""
    out = [
        {"attr": ident(s.name), "base": s.type.base, "dims": s.type.dims, "init": _init_value(s)}
        for s in program.states
    ]
    for st in program.statics:
        init = literal(st.init.value, st.type) if st.init is not None else zero(st.type)
        out.append(
            {
                "attr": statics[(st.processor, st.name)],
                "base": st.type.base,
                "dims": st.type.dims,
                "init": init,
            }
        )
    return out


def _sensors(program: ir.Program) -> list[Context]:
    return [
        {"name": s.name, "attr": ident(s.name), "conv": _CONV[s.type.base], "dims": s.type.dims}
        for s in program.states_of(StateClass.SENSOR)
    ]


def _mates(program: ir.Program) -> list[dict[str, str]]:
    return [
        {"name": s.name, "attr": ident(s.name), "base": s.type.base, "conv": _CONV[s.type.base]}
        for s in program.public
    ]


def _loads(program: ir.Program, statics: dict[tuple[str, str], str]) -> list[dict[str, str]]:
    """What `step` reads into locals: the states it does not read from the sensors, the parameters
    and the statics."""
    sensors = {s.name for s in program.states_of(StateClass.SENSOR)}
    loads = [{"local": ident(s.name), "attr": ident(s.name)} for s in program.states if s.name not in sensors]
    loads += [{"local": ident(p.name), "attr": f"_p_{ident(p.name)}"} for p in program.parameters]
    loads += [{"local": n, "attr": n} for n in (statics[(st.processor, st.name)] for st in program.statics)]
    return loads


def _processors(program: ir.Program, printer: PythonPrinter) -> list[Context]:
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
            "var": statics[(it.processor, it.name)] if it.kind == "static" else ident(it.name),
            "slot": derivative_name(statics, it.processor, it.kind, it.name),
            "zero": zero(it.type),
            "dims": it.type.dims,
        }
        for it in program.integrations
    ]


def _superposition(program: ir.Program) -> list[Context]:
    return [
        {
            "name": sp.actuator,
            "local": ident(sp.actuator),
            "terms": [f"{ident(t.activation)} * {ident(t.target)}" for t in sp.terms],
            "range": None if sp.range is None else [float_literal(sp.range[0]), float_literal(sp.range[1])],
        }
        for sp in program.superposition
    ]


def _constants(program: ir.Program, statics: dict[tuple[str, str], str]) -> Context:
    """The class constants of `Controller` (MODEL .. MONITOR, the slot tables)."""
    slots = {s.name: (ident(s.name), s.type.base, s.type.dims) for s in program.states}
    slots |= {
        st.qualified: (statics[(st.processor, st.name)], st.type.base, st.type.dims) for st in program.statics
    }
    return {
        "model": program.name,
        "model_ident": ident(program.name),
        "revision": program.revision,
        "cycle": program.cycle,
        "cycle_literal": float_literal(program.cycle),
        "team_size": program.team_size,
        "sensor_names": tuple(s.name for s in program.states_of(StateClass.SENSOR)),
        "actuator_names": tuple(sp.actuator for sp in program.superposition),
        "public_names": tuple(s.name for s in program.public),
        "param_defaults": {p.name: parameter_value(p) for p in program.parameters},
        "trace_size": sum(s.type.size for s in program.trace_layout()),
        "monitor": monitor_table(program),
        "slots": slots,
        "param_slots": {p.name: (f"_p_{ident(p.name)}", p.type.base) for p in program.parameters},
    }


def _platform_file(program: ir.Program) -> GeneratedFile:
    """platform_ext.py: the platform's Python implementation of its functions, copied."""
    path = program.platform.implementation_path("python")
    if path is None or not path.is_file():
        raise ValueError(f"platform {program.platform.name!r} has no Python implementation of its functions")
    lines = [*header_lines(program), f"copied from the platform {program.platform.name}"]
    return GeneratedFile("platform_ext.py", "".join(f"# {line}\n" for line in lines) + path.read_text())


def render(program: ir.Program) -> list[GeneratedFile]:
    statics = static_names(program.statics)
    printer = PythonPrinter(program, statics)
    processors = _processors(program, printer)  # first: it finds the extension functions called
    variables = _variables(program, statics)
    params = [
        {"attr": f"_p_{ident(p.name)}", "default": literal(parameter_value(p), p.type)}
        for p in program.parameters
    ]
    ext = _extensions(program) if printer.extensions else []
    context = {
        **_constants(program, statics),
        "header": header_lines(program),
        "doc": comment_lines(program.doc),
        "attributes": [*(v["attr"] for v in variables), *(p["attr"] for p in params)],
        "params": params,
        "inits": [{"attr": v["attr"], "value": v["init"]} for v in variables],
        "public": [{"name": s.name, "attr": ident(s.name)} for s in program.public],
        "traced": variables,
        "sensors": _sensors(program),
        "mates": _mates(program),
        "loads": _loads(program, statics),
        "integrations": _integrations(program, statics),
        "processors": processors,
        "superposition": _superposition(program),
        "stored": [v["attr"] for v in variables],
        "ext": ext,
        "runtime": runtime(),
    }
    controller = _env.get_template("controller.py.j2").render(context)
    files = [GeneratedFile(f"{module_name(program)}.py", controller)]
    if ext:
        files.append(_platform_file(program))
    return files


def _cache_dir() -> Path:
    base = os.environ.get("DD_CODEGEN_CACHE")
    path = Path(base) if base else Path(tempfile.gettempdir()) / f"dd-designer-{os.getuid()}" / "python"
    path.mkdir(parents=True, exist_ok=True)
    return path


def load_controller(program: ir.Program) -> type:
    """Renders the Python target, imports it (from a cache folder keyed by content) and returns the
    `Controller` class: `load_controller(program)(params)` is a controller ready to `step`."""
    files = render(program)
    digest = hashlib.sha256()
    for f in files:
        digest.update(f.path.encode() + b"\0" + f.content.encode() + b"\0")
    package = f"_dd_{module_name(program).strip('_')}_{digest.hexdigest()[:16]}"
    if package in sys.modules:
        return _controller_class(package, program)
    folder = _cache_dir() / package
    if not folder.is_dir():
        tmp = Path(tempfile.mkdtemp(dir=_cache_dir()))
        for f in files:
            (tmp / f.path).write_text(f.content)
        (tmp / "__init__.py").write_text("")
        try:
            tmp.rename(folder)
        except OSError:  # another process was first; its files are the same
            shutil.rmtree(tmp, ignore_errors=True)
    spec = importlib.util.spec_from_file_location(
        package, folder / "__init__.py", submodule_search_locations=[str(folder)]
    )
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot import the generated package {folder}")
    pkg = importlib.util.module_from_spec(spec)
    sys.modules[package] = pkg
    spec.loader.exec_module(pkg)
    return _controller_class(package, program)


def _controller_class(package: str, program: ir.Program) -> type:
    """The `Controller` class of the generated module of `program` in the imported `package`."""
    controller: type = importlib.import_module(f"{package}.{module_name(program)}").Controller
    return controller
