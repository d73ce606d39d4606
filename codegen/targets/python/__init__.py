"""The Python target: the simulation model, a module with a `Controller` class (see the template).

`render(program)` gives `<model>.py` (and `platform_ext.py`, the platform's wrappers, when the
model calls extension functions); `load_controller(program)` renders into a cache folder, imports
the module and returns its `Controller` class.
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

from codegen import ir
from codegen.comment import comment_lines
from codegen.document import StateClass
from codegen.mangle import static_names
from codegen.targets import GeneratedFile, nest, templates
from codegen.targets.printer import ident, parameter_value
from codegen.targets.python.printer import PythonPrinter, float_literal, literal, zero
from codegen.types import Type

__all__ = ["load_controller", "module_name", "monitor_table", "render"]

_env = templates("codegen.targets.python")
# repr() of str, int, float, bool, None, lists, tuples and dicts of them is a Python literal that
# evaluates to the same value: the one way model text (units, docs) enters code, not comments.
_env.filters["pyrepr"] = repr
_env.filters["indent8"] = lambda line: "        " + line if line else ""

_CONV = {"float": "_as_float", "int": "_as_int", "bool": "_as_bool"}


def module_name(program: ir.Program) -> str:
    return ident(program.name)


def _init_value(s: ir.State) -> str:
    if s.init is None:
        return zero(s.type)
    if isinstance(s.init, tuple):
        flat = [literal(c.value, s.type) for c in s.init]
        return nest(flat, s.type.dims, "[]")
    return literal(s.init.value, s.type)


def _trace_item(attr: str, t: Type) -> str:
    ref = f"self.{attr}"
    if t.dims:
        if len(t.dims) == 1 and t.base == "float":
            return f"*{ref}"
        return f"*_flat({ref})"
    if t.base == "bool":
        return f"(1.0 if {ref} else 0.0)"
    if t.base == "int":
        return f"float({ref})"
    return ref


def _extensions(program: ir.Program) -> list[dict]:
    out = []
    for f in program.platform.functions:
        impl = f.python
        if not impl.isidentifier() or "__" in impl:
            raise ValueError(f"platform function {f.name!r}: {impl!r} is not a Python identifier")
        out.append({"name": ident(f.name), "impl": impl})
    return out


def monitor_table(program: ir.Program) -> list[dict]:
    """Every trace slot: name, class, type, unit, range, processor, offset (JSON-able)."""
    by_name = {s.name: s for s in program.states}
    monitor = []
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


def render(program: ir.Program) -> list[GeneratedFile]:
    from codegen.project import header_lines

    statics = static_names(program.statics)
    printer = PythonPrinter(program, statics)
    attr = {s.name: ident(s.name) for s in program.states}

    step_in = []
    for s in program.states_of(StateClass.SENSOR):
        a, t = attr[s.name], s.type
        conv = _CONV[t.base]
        value = f"_array(_v, {t.dims!r}, {conv})" if t.dims else f"{conv}(_v)"
        step_in += [f"_v = _get({s.name!r})", f"{a} = self.{a} if _v is None else {value}"]
    sensors = {s.name for s in program.states_of(StateClass.SENSOR)}

    mates_in = [
        "if mates is None:",
        *([f"    _m_{attr[s.name]} = []" for s in program.public] or ["    pass"]),
    ]
    if program.public:
        mates_in += ["else:", "    _mget = mates.get"]
        for s in program.public:
            conv = _CONV[s.type.base]
            mates_in += [
                f"    _v = _mget({s.name!r})",
                f"    _m_{attr[s.name]} = [] if _v is None else list(map({conv}, _v))[:{program.team_size}]",
            ]

    loads = [f"{attr[s.name]} = self.{attr[s.name]}" for s in program.states if s.name not in sensors]
    loads += [f"{ident(p.name)} = self._p_{ident(p.name)}" for p in program.parameters]
    loads += [
        f"{statics[(st.processor, st.name)]} = self.{statics[(st.processor, st.name)]}"
        for st in program.statics
    ]

    body: list[str] = []
    deriv_names = {}
    for it in program.integrations:
        name = "_d" + statics[(it.processor, it.name)] if it.kind == "static" else f"_d_{ident(it.name)}"
        deriv_names[(it.processor, it.kind, it.name)] = name
    if program.integrations:
        body.append("# derivative slots, zero at the start of every cycle")
        body += [
            f"{deriv_names[(it.processor, it.kind, it.name)]} = {zero(it.type)}"
            for it in program.integrations
        ]
    for p in program.processors:
        printer.begin(p)
        body.append("")
        body.append(f"# --- {p.name} ({p.kind}{f', level {p.level}' if p.level else ''})")
        body += [f"# {line}".rstrip() for line in comment_lines(p.doc)]
        for s in p.body:
            body.append(f"# line {s.line}")
            body += printer.stmt(s, 0)
    if program.integrations:
        body += ["", "# explicit Euler, after all processors: x = x + CYCLE * x'"]
    for it in program.integrations:
        var = statics[(it.processor, it.name)] if it.kind == "static" else ident(it.name)
        d = deriv_names[(it.processor, it.kind, it.name)]
        c = float_literal(program.cycle)
        body.append(_euler(var, d, c, it.type))
    body += ["", "# the superposition: actuator = sum of activation * target, clamped to the range"]
    actuators = []
    for sp in program.superposition:
        a = ident(sp.actuator)
        terms = [f"{ident(t.activation)} * {ident(t.target)}" for t in sp.terms]
        body.append(f"{a} = {' + '.join(terms) if terms else '0.0'}")
        if sp.range is not None:
            lo, hi = float_literal(sp.range[0]), float_literal(sp.range[1])
            body.append(f"{a} = {lo} if {a} < {lo} else {a}")
            body.append(f"{a} = {hi} if {hi} < {a} else {a}")
        actuators.append({"name": sp.actuator, "local": a})

    stores = [f"self.{attr[s.name]} = {attr[s.name]}" for s in program.states]
    stores += [f"self.{n} = {n}" for n in statics.values()]

    slots = {s.name: (attr[s.name], s.type.base, s.type.dims) for s in program.states}
    slots |= {
        st.qualified: (statics[(st.processor, st.name)], st.type.base, st.type.dims) for st in program.statics
    }
    inits = [{"attr": attr[s.name], "value": _init_value(s)} for s in program.states]
    inits += [
        {
            "attr": statics[(st.processor, st.name)],
            "value": literal(st.init.value, st.type) if st.init is not None else zero(st.type),
        }
        for st in program.statics
    ]
    trace = [_trace_item(attr[s.name], s.type) for s in program.states]
    trace += [_trace_item(statics[(st.processor, st.name)], st.type) for st in program.statics]
    layout = program.trace_layout()
    monitor = monitor_table(program)
    ext = _extensions(program) if printer.extensions else []
    context = {
        "header": header_lines(program),
        "model": program.name,
        "model_ident": ident(program.name),
        "revision": program.revision,
        "doc": comment_lines(program.doc),
        "cycle": program.cycle,
        "cycle_literal": float_literal(program.cycle),
        "team_size": program.team_size,
        "sensor_names": tuple(s.name for s in program.states_of(StateClass.SENSOR)),
        "actuator_names": tuple(sp.actuator for sp in program.superposition),
        "public_names": tuple(s.name for s in program.public),
        "param_defaults": {p.name: parameter_value(p) for p in program.parameters},
        "trace_size": sum(s.type.size for s in layout),
        "monitor": monitor,
        "slots": slots,
        "param_slots": {p.name: (f"_p_{ident(p.name)}", p.type.base) for p in program.parameters},
        "attributes": [
            *attr.values(),
            *statics.values(),
            *(f"_p_{ident(p.name)}" for p in program.parameters),
        ],
        "params": [
            {"attr": f"_p_{ident(p.name)}", "default": literal(parameter_value(p), p.type)}
            for p in program.parameters
        ],
        "inits": inits,
        "public": [{"name": s.name, "attr": attr[s.name]} for s in program.public],
        "trace": trace,
        "step_in": step_in,
        "mates_in": mates_in,
        "loads": loads,
        "body": body,
        "stores": stores,
        "actuators": actuators,
        "ext": ext,
        "runtime": _env.get_template("runtime.py.j2").render(),
    }
    files = [
        GeneratedFile(f"{module_name(program)}.py", _env.get_template("controller.py.j2").render(context))
    ]
    if ext:
        path = program.platform.implementation_path("python")
        if path is None or not path.is_file():
            raise ValueError(
                f"platform {program.platform.name!r} has no Python implementation of its functions"
            )
        lines = [*header_lines(program), f"copied from the platform {program.platform.name}"]
        files.append(
            GeneratedFile("platform_ext.py", "".join(f"# {line}\n" for line in lines) + path.read_text())
        )
    return files


def _euler(var: str, d: str, c: str, t: Type) -> str:
    if not t.dims:
        return f"{var} = {var} + {c} * {d}"
    if len(t.dims) == 1:
        return f"{var} = [x + {c} * dx for x, dx in zip({var}, {d})]"
    return f"{var} = _euler({var}, {d}, {c})"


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
        return importlib.import_module(f"{package}.{module_name(program)}").Controller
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
    pkg = importlib.util.module_from_spec(spec)
    sys.modules[package] = pkg
    spec.loader.exec_module(pkg)
    return importlib.import_module(f"{package}.{module_name(program)}").Controller
