"""Controllers for a scenario: each team's model checked, generated once and instantiated per robot.

`controller_factory(scenario, scenario_file)` gives the `factory(team, robot_index)` that
`sim.engine.Engine` takes. Model paths are relative to the scenario file or to the repository
root; a model that is missing, unreadable or has errors is a `ScenarioError` naming that file
and listing its diagnostics, so that the run never starts with a broken behavior system.
"""

import inspect
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol, TypedDict, cast, runtime_checkable

from codegen import ir
from codegen.check import check_document
from codegen.diagnostics import Diagnostic
from codegen.model.loading import LoadError, read_structured
from codegen.targets.cpp.build import CompileError
from codegen.targets.cpp.controller import load_cpp_controller
from codegen.targets.python import load_controller
from sim.document import ScenarioError
from sim.scenario import Scenario, TeamEntry
from sim.teams import Controller, ControllerFactory

REPOSITORY = Path(__file__).resolve().parent.parent
KINDS = ("python", "cpp")

# One state of a monitor: the name of a trace element ("laser[3]"), its class and its offset.
MonitorState = TypedDict("MonitorState", {"name": str, "class": str | None, "offset": int})


class Monitor(TypedDict):
    """A generated class's monitor: one entry per trace element, and its MONITOR as it is."""

    states: list[MonitorState]
    layout: list[dict[str, Any]]  # Any: codegen's monitor table (name, class, type, unit, ...)


def resolve_model(name: str, scenario_file: str | Path | None) -> Path | None:
    """The model file `name` names: absolute, next to the scenario file, or in the repository."""
    path = Path(name)
    if path.is_absolute():
        return path if path.is_file() else None
    bases = [Path(scenario_file).resolve().parent] if scenario_file else []
    bases += [REPOSITORY, Path.cwd()]
    return next((base / path for base in bases if (base / path).is_file()), None)


def check_model(path: Path) -> ir.Program:
    """The checked program (IR) of a model file, or a `ScenarioError` with its diagnostics."""
    try:
        data = read_structured(path)
    except LoadError as exc:
        raise ScenarioError(path, [_problem(d) for d in exc.diagnostics]) from None
    result = check_document(data, source=str(path), base_dir=path.resolve().parent)
    program = result.program if result.ok else None
    if program is None:
        errors = [d for d in result.diagnostics if str(d.severity) == "error"]
        raise ScenarioError(path, [_problem(d) for d in errors])
    return program


def _problem(d: Diagnostic) -> tuple[str, str]:
    return d.where, f"{d.code}: {d.message}"


class TargetUnavailable(Exception):
    """A controller target that cannot be built here (its compilation failed, or there is no compiler)."""


def python_class(program: ir.Program) -> type:
    """The generated Python controller class of a checked model."""
    return load_controller(program)


def cpp_class(program: ir.Program) -> type:
    """The compiled C++ controller class (ctypes), compiled once per model and cached."""
    try:
        return load_cpp_controller(program)
    except CompileError as error:
        raise TargetUnavailable(f"the generated C++ of {program.name} did not compile: {error}") from None


BUILDERS: dict[str, Callable[[ir.Program], type]] = {"python": python_class, "cpp": cpp_class}


def with_monitor(cls: type) -> type[Controller]:
    """The generated class with the engine's `monitor` attribute, as a subclass so that the
    per-cycle calls stay direct method calls.

    The monitor has one entry per element of the trace vector under "states" (an array state
    `laser` of 181 floats gives "laser[0]" .. "laser[180]"), so that a fault names the state
    by its index, and the generated MONITOR unchanged under "layout"."""
    # The generated classes follow the Controller protocol (tests/codegen run them as such);
    # type() and the targets' loaders cannot say so.
    if hasattr(cls, "monitor"):
        return cast(type[Controller], cls)
    layout = getattr(cls, "MONITOR", None)
    monitor = expand_monitor(layout, cls) if isinstance(layout, list) else layout
    return cast(type[Controller], type(cls.__name__, (cls,), {"__slots__": (), "monitor": monitor}))


def expand_monitor(layout: list[dict[str, Any]], cls: type) -> Monitor:
    """The monitor of a generated class from its MONITOR (one entry per trace state, at its offset)
    and its TRACE_SIZE."""
    ends = [entry["offset"] for entry in layout[1:]] + [getattr(cls, "TRACE_SIZE", len(layout))]
    states: list[MonitorState] = []
    for entry, end in zip(layout, ends, strict=True):
        size = end - entry["offset"]
        names = [entry["name"]] if size == 1 else [f"{entry['name']}[{k}]" for k in range(size)]
        states += [
            {"name": name, "class": entry.get("class"), "offset": entry["offset"] + k}
            for k, name in enumerate(names)
        ]
    return {"states": states, "layout": layout}


@runtime_checkable
class Tunable(Protocol):
    """A controller whose parameters are set one by one after it is made."""

    def set_param(self, name: str, value: float) -> None: ...


def instantiate(cls: type[Controller], parameters: Mapping[str, float]) -> Controller:
    """One controller with parameter overrides: the generated class takes them as its first
    argument (`Controller({"H": 3.0})`); classes without that get `set_param` calls."""
    if not parameters:
        return cls()
    names: Mapping[str, inspect.Parameter]
    try:
        names = inspect.signature(cls).parameters
    except (TypeError, ValueError):
        names = {}
    for keyword in ("params", "parameters"):
        if keyword in names:
            return cls(**{keyword: dict(parameters)})
    ctrl = cls()
    if not isinstance(ctrl, Tunable):
        raise TypeError(f"{cls.__name__} takes no parameters (no params argument, no set_param)")
    for name, value in parameters.items():
        ctrl.set_param(name, value)
    return ctrl


def controller_factory(
    scenario: Scenario, scenario_file: str | Path | None = None, controller: str | None = None
) -> ControllerFactory:
    """`factory(team, robot_index)` for every robot of the scenario; `controller` ("python" or
    "cpp") overrides each team's `controller` entry. Models are checked and generated here, once
    per (model, kind), so that a broken one fails before the first cycle."""
    where = scenario_file or "<scenario>"
    programs: dict[Path, ir.Program] = {}
    models: list[list[Path]] = []  # per team, the model file of each robot
    for t, team in enumerate(scenario.teams):
        kind = controller or team.controller
        if kind not in KINDS:
            raise ScenarioError(
                where, [(f"teams[{t}].controller", f"expected one of {list(KINDS)}, got {kind!r}")]
            )
        paths = []
        for r, robot in enumerate(team.robots):
            field = f"teams[{t}].robots[{r}].model" if robot.model else f"teams[{t}].model"
            path = resolve_model(robot.model or team.model, scenario_file)
            if path is None:
                raise ScenarioError(where, [(field, f"model file {robot.model or team.model!r} not found")])
            path = path.resolve()
            if path not in programs:
                programs[path] = check_model(path)
            paths.append(path)
            if team.revision and robot.model is None:
                _check_revision(where, t, team.revision, path, programs[path])
        _check_overrides(where, t, team, [programs[p] for p in paths])
        models.append(paths)

    classes: dict[tuple[Path, str], type[Controller]] = {}
    plan: dict[str, list[tuple[type[Controller], dict[str, float]]]] = {}
    for t, (team, paths) in enumerate(zip(scenario.teams, models, strict=True)):
        kind = controller or team.controller
        entries = []
        for path in paths:
            if (path, kind) not in classes:
                try:
                    classes[path, kind] = with_monitor(BUILDERS[kind](programs[path]))
                except TargetUnavailable as exc:
                    raise ScenarioError(where, [(f"teams[{t}].controller", str(exc))]) from None
            known = {p.name for p in programs[path].parameters}
            overrides = {k: v for k, v in team.parameters.items() if k in known}
            entries.append((classes[path, kind], overrides))
        plan[team.name] = entries

    def factory(team: TeamEntry, robot_index: int) -> Controller:
        cls, parameters = plan[team.name][robot_index]
        return instantiate(cls, parameters)

    return factory


def _check_revision(where: str | Path, t: int, wanted: str, path: Path, program: ir.Program) -> None:
    """A team pinned to a revision (a prefix of the content hash) must get exactly that model."""
    if not program.revision.startswith(wanted):
        raise ScenarioError(
            where, [(f"teams[{t}].revision", f"{path} is revision {program.revision[:12]}, not {wanted!r}")]
        )


def _check_overrides(where: str | Path, t: int, team: TeamEntry, programs: Sequence[ir.Program]) -> None:
    """Every override must name a parameter of at least one of the team's models."""
    known = {p.name for program in programs for p in program.parameters}
    problems = [
        (f"teams[{t}].parameters.{name}", f"not a parameter of the model, expected one of {sorted(known)}")
        for name in team.parameters
        if name not in known
    ]
    if problems:
        raise ScenarioError(where, problems)
