"""The checker: a model document in, diagnostics, the static schedule and the IR out.

`Checker` keeps what it learnt between calls (parses by code text, elaborations by code and
environment), so that the live validation of an edit re-checks only the processor that changed
and then the graph. `check_document` is the one-shot form.
"""

from __future__ import annotations

import hashlib
import json
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from codegen import ir
from codegen.diagnostics import Diagnostic, Severity, error, has_errors, info, warning
from codegen.document import ModelDocument, ProcessorDecl, ProcessorKind, StateClass
from codegen.lang.elaborate import Elaboration, Environment, elaborate
from codegen.lang.parser import parse
from codegen.loading import LoadError, validate
from codegen.platform import Platform, find_platform_file, load_platform_file
from codegen.rules import ARCHITECTURE, Access
from codegen.schedule import Graph, Node
from codegen.schedule import build as build_schedule
from codegen.types import FLOAT, Type, parse_type


def content_hash(document: Any) -> str:
    """sha256 of the canonical JSON of a document: the revision hash."""
    text = json.dumps(document, sort_keys=True, separators=(",", ":"), ensure_ascii=False, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


@dataclass
class CheckResult:
    diagnostics: list[Diagnostic]
    schedule: list[ir.ScheduleEntry] = field(default_factory=list)
    document: ModelDocument | None = None
    # The IR is built on first use: live validation needs only the diagnostics and the schedule.
    build: Callable[[], ir.Program] | None = field(default=None, repr=False)
    _program: ir.Program | None = field(default=None, repr=False)

    @property
    def ok(self) -> bool:
        return not has_errors(self.diagnostics)

    @property
    def program(self) -> ir.Program | None:
        """The IR of a model without errors, else None."""
        if self._program is None and self.build is not None and self.ok:
            self._program = self.build()
        return self._program

    def to_json(self) -> dict:
        """The contract of `dd-designer check --json` and `POST /api/validate`."""
        return {
            "ok": self.ok,
            "diagnostics": [d.to_json() for d in self.diagnostics],
            "schedule": [e.to_json() for e in self.schedule],
        }


class _LRU(OrderedDict):
    def __init__(self, size: int):
        super().__init__()
        self.size = size

    def get_or(self, key, make):
        if key in self:
            self.move_to_end(key)
            return self[key]
        value = self[key] = make()
        if len(self) > self.size:
            self.popitem(last=False)
        return value


class Checker:
    def __init__(self, cache_size: int = 20000):
        self._elaborations = _LRU(cache_size)
        self._last: _Run | None = None
        self._locals: dict[int, tuple] = {}
        self._last_graph: tuple[Graph, tuple] | None = None

    def check(self, data: Any, *, source: str = "model", base_dir: Path | None = None) -> CheckResult:
        """Checks a model document (plain data as read from YAML/JSON); never raises for bad input."""
        try:
            document = validate(ModelDocument, data, source)
        except LoadError as exc:
            self._last = None
            return CheckResult(exc.diagnostics)
        return self.check_model(document, base_dir=base_dir, revision=lambda: content_hash(data))

    def check_model(
        self,
        document: ModelDocument,
        *,
        base_dir: Path | None = None,
        revision: Callable[[], str] | None = None,
        symbols_from: _Run | None = None,
    ) -> CheckResult:
        run = _Run(self, document, base_dir)
        run.execute(symbols_from)
        self._last = run

        def build() -> ir.Program:
            rev = revision() if revision else content_hash(document.model_dump(by_alias=True, mode="json"))
            return run.program(rev)

        return CheckResult(run.diagnostics, run.schedule, document, build)

    def edit_code(self, processor: str, code: str) -> CheckResult | None:
        """Re-checks the last document with one processor's code replaced: the editor's keystroke path.

        Only that processor is parsed and elaborated again; the symbol table is reused. None when
        there is no last document or no such processor (then send the whole draft).
        """
        last = self._last
        if last is None or not isinstance(code, str):
            return None
        doc = last.doc
        index = next((i for i, p in enumerate(doc.processors) if p.name == processor), None)
        if index is None:
            return None
        processors = list(doc.processors)
        processors[index] = processors[index].model_copy(update={"code": code})
        document = doc.model_copy(update={"processors": processors})
        return self.check_model(document, base_dir=last.base_dir, symbols_from=last)

    def schedule(self, graph: Graph) -> tuple[list[ir.ScheduleEntry], list[Diagnostic]]:
        """The schedule of a graph; an edit that leaves the graph as it was reuses the last one."""
        if self._last_graph is not None and self._last_graph[0] == graph:
            return self._last_graph[1]
        out = build_schedule(graph)
        self._last_graph = (graph, out)
        return out

    def local_diagnostics(self, p: ProcessorDecl, env_key: str, elab: Elaboration, make) -> list[Diagnostic]:
        """One processor's own diagnostics, kept while the same declaration is checked again."""
        entry = self._locals.get(id(p))
        if entry is not None and entry[0] is p and entry[1] == env_key and entry[2] is elab:
            return entry[3]
        if len(self._locals) > 50000:
            self._locals.clear()
        diagnostics = make()
        self._locals[id(p)] = (p, env_key, elab, diagnostics)
        return diagnostics

    @property
    def last_document(self) -> ModelDocument | None:
        return self._last.doc if self._last is not None else None

    def elaboration(self, code: str, env: Environment, env_key: str, processor: str) -> Elaboration:
        def make() -> Elaboration:
            parsed = parse(code)
            if parsed.program is None:
                return Elaboration(diagnostics=[d.located(processor=processor) for d in parsed.diagnostics])
            return elaborate(parsed.program, env, processor)

        return self._elaborations.get_or((code, env_key, processor), make)


_default = Checker()


def check_document(data: Any, *, source: str = "model", base_dir: Path | None = None) -> CheckResult:
    """Checks one model document with the shared checker (its caches make re-checks cheap)."""
    return _default.check(data, source=source, base_dir=base_dir)


def resolve_platform(spec: str | dict, base_dir: Path | None) -> tuple[Platform | None, list[Diagnostic]]:
    if isinstance(spec, dict):
        try:
            return validate(Platform, spec, "platform"), []
        except LoadError as exc:
            return None, exc.diagnostics
    path = find_platform_file(spec, base_dir)
    if path is None:
        return None, [error("E002", f"platform {spec!r} not found: expected a file platforms/{spec}.yaml")]
    try:
        return load_platform_file(path), []
    except LoadError as exc:
        return None, exc.diagnostics


class _Run:
    """One check of one document: the symbol table, the processors, the graph, the schedule."""

    def __init__(self, checker: Checker, document: ModelDocument, base_dir: Path | None):
        self.checker = checker
        self.doc = document
        self.base_dir = base_dir
        self.diagnostics: list[Diagnostic] = []
        self.schedule: list[ir.ScheduleEntry] = []
        self.platform: Platform | None = None
        self.states: dict[str, tuple[StateClass, Type]] = {}
        self.elaborations: dict[str, Elaboration] = {}
        self.writer: dict[str, str] = {}
        self.behaviors: dict[str, dict[ProcessorKind, ProcessorDecl]] = {}
        self.integrated: set[str] = set()
        self.public: frozenset[str] = frozenset(s.name for s in document.states if s.public)
        self.symbol_problems: list[Diagnostic] | None = None
        self.env: Environment | None = None
        self.env_key = ""

    def error(self, code: str, message: str, **where) -> None:
        self.diagnostics.append(error(code, message, **where))

    def warn(self, code: str, message: str, **where) -> None:
        self.diagnostics.append(warning(code, message, **where))

    def execute(self, symbols_from: _Run | None = None) -> None:
        if (
            symbols_from is not None
            and symbols_from.platform is not None
            and symbols_from.symbol_problems is not None
        ):
            # Same states, parameters and platform: only code changed since that run.
            self.platform = symbols_from.platform
            self.states = symbols_from.states
            self.public = symbols_from.public
            self.symbol_problems = symbols_from.symbol_problems
            self.env, self.env_key = symbols_from.env, symbols_from.env_key
        else:
            self.platform, problems = resolve_platform(self.doc.platform, self.base_dir)
            self.diagnostics += problems
            if self.platform is None:
                return
            before = len(self.diagnostics)
            self.symbols()
            self.symbol_problems = self.diagnostics[before:]
            self.env, self.env_key = self.environment()
            self.diagnostics = self.diagnostics[:before]
        self.diagnostics += self.symbol_problems
        env, env_key = self.env, self.env_key
        for p in self._unique_processors():
            self.processor(p, env, env_key)
        self.graph()
        self.diagnostics.sort(key=_order)

    # --- symbols -----------------------------------------------------------------------------

    def symbols(self) -> None:
        taken: dict[str, str] = {}
        for s in self.platform.sensors:
            self.states[s.name] = (StateClass.SENSOR, s.value_type)
            taken[s.name] = "a sensor"
        for a in self.platform.actuators:
            self.states[a.name] = (StateClass.ACTUATOR, a.value_type)
            taken[a.name] = "an actuator"
            if a.value_type != FLOAT:
                self.error(
                    "E025", f"actuator {a.name!r} must be a float (it is a sum of targets)", state=a.name
                )
        for name in self.doc.parameters:
            if name in taken:
                self.error("E011", f"parameter {name!r} has the name of {taken[name]}")
            taken[name] = "a parameter"
        actuators = {a.name for a in self.platform.actuators}
        for s in self.doc.states:
            if s.name in taken:
                self.error(
                    "E010" if taken[s.name] == "a state" else "E011",
                    f"state {s.name!r} is declared twice"
                    if taken[s.name] == "a state"
                    else f"state {s.name!r} has the name of {taken[s.name]}",
                    state=s.name,
                )
                continue
            taken[s.name] = "a state"
            t = s.value_type
            self.states[s.name] = (s.state_class, t)
            if s.state_class in (StateClass.ACTIVATION, StateClass.TARGET) and t != FLOAT:
                self.error("E022", f"{s.class_} {s.name!r} must be a float, not {t}", state=s.name)
            if s.state_class is StateClass.TARGET:
                if s.actuator is None:
                    self.error(
                        "E020", f"target {s.name!r} names no actuator: add `actuator: NAME`", state=s.name
                    )
                elif s.actuator not in actuators:
                    known = ", ".join(sorted(actuators)) or "none"
                    self.error(
                        "E021",
                        f"target {s.name!r} names actuator {s.actuator!r}, the platform has {known}",
                        state=s.name,
                    )
            if s.public and t.is_array:
                self.error("E023", f"public state {s.name!r} must be a scalar, not {t}", state=s.name)
            if s.init is not None and _init_problem(s.init, t):
                self.error("E024", f"state {s.name!r}: {_init_problem(s.init, t)}", state=s.name)
        for f in self.platform.functions:
            for t in (*f.params, f.returns):
                if parse_type(t).is_array:
                    self.error("E026", f"extension function {f.name!r} takes and returns scalars only")

    def environment(self) -> tuple[Environment, str]:
        params = {n: _value_type(v) for n, v in self.doc.parameters.items()}
        functions = {
            f.name: (tuple(parse_type(t) for t in f.params), parse_type(f.returns))
            for f in self.platform.functions
        }
        public = self.public
        env = Environment(self.states, params, functions, public, self.doc.team_size)
        key = hashlib.sha1(
            repr(
                (
                    sorted((n, str(c), str(t)) for n, (c, t) in self.states.items()),
                    sorted((n, str(t)) for n, t in params.items()),
                    sorted((n, str(v)) for n, v in functions.items()),
                    sorted(public),
                    self.doc.team_size,
                )
            ).encode()
        ).hexdigest()
        return env, key

    def _unique_processors(self) -> list[ProcessorDecl]:
        seen: set[str] = set()
        out = []
        for p in self.doc.processors:
            if p.name in seen:
                self.error("E012", f"processor {p.name!r} is declared twice", processor=p.name)
                continue
            if p.name == "superposition":
                self.error(
                    "E013",
                    "'superposition' names the generated last step; choose another name",
                    processor=p.name,
                )
                continue
            seen.add(p.name)
            out.append(p)
        return out

    # --- one processor -----------------------------------------------------------------------

    def processor(self, p: ProcessorDecl, env: Environment, env_key: str) -> None:
        rule = ARCHITECTURE[p.kind]
        if rule.behavior and p.behavior is not None:
            slot = self.behaviors.setdefault(p.behavior, {})
            if p.kind in slot:
                self.error(
                    "E060",
                    f"behavior {p.behavior!r} has two {rule.title} processors: "
                    f"{slot[p.kind].name} and {p.name}",
                    processor=p.name,
                )
            else:
                slot[p.kind] = p
        for name in p.writes:
            if name in self.writer and self.writer[name] != p.name:
                self.error(
                    "E050",
                    f"state {name!r} has two writers: {self.writer[name]} and {p.name}",
                    processor=p.name,
                    state=name,
                )
            elif name in self.states:
                self.writer[name] = p.name
        elab = self.checker.elaboration(p.code, env, env_key, p.name)
        self.elaborations[p.name] = elab
        if not _unparsed(elab):
            self.integrated |= set(elab.derivatives)
        self.diagnostics += self.checker.local_diagnostics(
            p, env_key, elab, lambda: self._local(p, rule, elab)
        )

    def _local(self, p: ProcessorDecl, rule, elab: Elaboration) -> list[Diagnostic]:
        """The diagnostics of one processor on its own: its kind, its lists, its code against its lists."""
        outer, self.diagnostics = self.diagnostics, []
        try:
            self._local_checks(p, rule, elab)
            return self.diagnostics
        finally:
            self.diagnostics = outer

    def _local_checks(self, p: ProcessorDecl, rule, elab: Elaboration) -> None:
        where = {"processor": p.name}
        if rule.levelled and (p.level is None or p.level < 1):
            self.error("E030", f"{rule.title} {p.name!r} needs a level >= 1", **where)
        if not rule.levelled and p.level not in (None, 0):
            self.error(
                "E031", f"{rule.title} {p.name!r} has no level (elementary behaviors are level 0)", **where
            )
        if rule.behavior and p.behavior is None:
            self.error(
                "E032", f"{rule.title} {p.name!r} needs `behavior:` naming its elementary behavior", **where
            )
        if p.kind is ProcessorKind.SENSOR_FILTER and p.behavior is not None:
            self.error("E033", f"sensor filter {p.name!r} belongs to no behavior", **where)
        for name in p.writes:
            self._declared_write(p, name, rule)
        for name in p.reads:
            self._declared_read(p, name)
        self.diagnostics += elab.diagnostics
        if _unparsed(elab):
            return  # the code did not parse: comparing it with the graph would only repeat that
        declared_reads, declared_writes = set(p.reads), set(p.writes)
        for name, (line, column) in elab.reads.items():
            if name not in declared_reads and name not in declared_writes:
                self.error(
                    "E045",
                    f"the code reads {name!r}, which is not in `reads`",
                    state=name.removeprefix("mates."),
                    line=line,
                    column=column,
                    **where,
                )
            base = name.removeprefix("mates.")
            if base in self.states and not name.startswith("mates."):
                self._read_access(p, base, rule, line, column)
        for name, (line, column) in elab.writes.items():
            if name not in declared_writes:
                self.error(
                    "E046",
                    f"the code writes {name!r}, which is not in `writes`",
                    state=name,
                    line=line,
                    column=column,
                    **where,
                )
        for name in p.reads:
            if name not in elab.reads:
                self.warn(
                    "W047",
                    f"{name!r} is in `reads` but the code never reads it",
                    state=name.removeprefix("mates."),
                    **where,
                )
        for name in p.writes:
            if name not in elab.writes and name in self.states:
                self.error(
                    "E048", f"{name!r} is in `writes` but the code never writes it", state=name, **where
                )

    def _declared_write(self, p: ProcessorDecl, name: str, rule) -> None:
        where = {"processor": p.name, "state": name}
        if name not in self.states:
            self.error("E041", f"`writes` names {name!r}, which is not a state", **where)
            return
        cls = self.states[name][0]
        if cls is StateClass.SENSOR:
            self.error("E150", f"{name!r} is a sensor; nobody writes a sensor", **where)
        elif cls is StateClass.ACTUATOR:
            self.error(
                "E151",
                f"{name!r} is an actuator; actuators are the generated superposition of targets",
                **where,
            )
        elif cls not in rule.writes:
            allowed = " or ".join(str(c) for c in sorted(rule.writes))
            self.error("E042", f"a {rule.title} writes {allowed} states, {name!r} is {cls}", **where)

    def _declared_read(self, p: ProcessorDecl, name: str) -> None:
        base = name.removeprefix("mates.")
        if base not in self.states:
            self.error(
                "E040",
                f"`reads` names {base!r}, which is not a state or sensor",
                processor=p.name,
                state=base,
            )
        elif name.startswith("mates.") and base not in self.public:
            self.error(
                "E140", f"`reads` names {name!r}, but {base!r} is not public", processor=p.name, state=base
            )

    def _read_access(self, p: ProcessorDecl, name: str, rule, line: int, column: int) -> None:
        cls = self.states[name][0]
        access = rule.reads.get(cls, Access.OK)
        where = {"processor": p.name, "state": name, "line": line, "column": column}
        if access is Access.FORBIDDEN:
            self.error("E043", f"a {rule.title} may not read the {cls} {name!r}", **where)
        elif access is Access.WARN and name not in p.writes:
            self.warn("W044", f"{p.name} reads the {cls} {name!r}: {rule.read_notes[cls]}", **where)

    # --- the graph ---------------------------------------------------------------------------

    def graph(self) -> None:
        declared = {s.name: s for s in self.doc.states}
        for s in self.doc.states:
            if s.name not in self.writer and self.states.get(s.name, (None,))[0] is s.state_class:
                self.error(
                    "E051",
                    f"{s.class_} {s.name!r} has no writer: no processor lists it in `writes`",
                    state=s.name,
                )
        for name, slot in self.behaviors.items():
            act = slot.get(ProcessorKind.ELEMENTARY_ACTIVATION)
            tgt = slot.get(ProcessorKind.ELEMENTARY_TARGET)
            if tgt is not None and act is None:
                self.error(
                    "E062",
                    f"behavior {name!r} has target dynamics but no activation dynamics to weigh them",
                    processor=tgt.name,
                )
            if act is not None:
                acts = [w for w in act.writes if w in declared and declared[w].class_ == "activation"]
                if len(acts) != 1:
                    self.error(
                        "E063",
                        f"the activation dynamics of behavior {name!r} write {len(acts)} activations; "
                        "an elementary behavior has exactly one",
                        processor=act.name,
                    )
            if tgt is not None:
                bound: dict[str, str] = {}
                for t in tgt.writes:
                    a = declared[t].actuator if t in declared else None
                    if a is not None and a in bound:
                        self.error(
                            "E064",
                            f"behavior {name!r} has two targets for actuator {a!r}: {bound[a]} and {t}",
                            processor=tgt.name,
                            state=t,
                        )
                    elif a is not None:
                        bound[a] = t
        used = {declared[t].actuator for t in declared if declared[t].class_ == "target"}
        for a in self.platform.actuators:
            if a.name not in used:
                self.diagnostics.append(
                    info("I090", f"no target drives actuator {a.name!r}; it stays 0", state=a.name)
                )

        nodes = {}
        for p in self.doc.processors:
            if p.name not in self.elaborations or p.name in nodes:
                continue
            elab = self.elaborations[p.name]
            reads = {r for r in elab.reads if not r.startswith("mates.")} or {
                r for r in p.reads if not r.startswith("mates.")
            }
            nodes[p.name] = Node(p.name, p.kind, p.effective_level, frozenset(reads))
        graph = Graph(nodes, dict(self.writer), frozenset(self.integrated))
        self.schedule, problems = self.checker.schedule(graph)
        self.diagnostics += problems

    # --- the IR ------------------------------------------------------------------------------

    def program(self, revision: str) -> ir.Program:
        doc, platform = self.doc, self.platform
        activation_of = {}
        behavior_of = {}
        levels = {}
        for p in doc.processors:
            if p.kind is ProcessorKind.ELEMENTARY_ACTIVATION:
                activation_of[p.behavior] = next(
                    w for w in p.writes if self.states[w][0] is StateClass.ACTIVATION
                )
            if p.kind is ProcessorKind.ELEMENTARY_TARGET:
                for w in p.writes:
                    behavior_of[w] = p.behavior
            for w in p.writes:
                levels[w] = p.effective_level
        states = [
            ir.State(s.name, StateClass.SENSOR, s.value_type, s.unit, s.range, None, False, s.doc)
            for s in platform.sensors
        ]
        for cls in (StateClass.SENSOR_VAR, StateClass.ACTIVATION, StateClass.TARGET):
            for s in doc.states:
                if s.state_class is cls:
                    states.append(
                        ir.State(
                            s.name,
                            cls,
                            s.value_type,
                            s.unit,
                            s.range,
                            _init_const(s.init, s.value_type),
                            s.public,
                            s.doc,
                            self.writer.get(s.name),
                            s.actuator,
                            s.name in self.integrated,
                            levels.get(s.name) if cls is StateClass.ACTIVATION else None,
                        )
                    )
        states += [
            ir.State(
                a.name,
                StateClass.ACTUATOR,
                a.value_type,
                a.unit,
                a.range,
                None,
                False,
                a.doc,
                "superposition",
            )
            for a in platform.actuators
        ]
        decls = {p.name: p for p in doc.processors}
        processors = []
        integrations = []
        for entry in self.schedule[:-1]:
            p = decls[entry.processor]
            elab = self.elaborations[p.name]
            processors.append(
                ir.Processor(
                    p.name,
                    p.kind,
                    p.effective_level,
                    p.behavior,
                    tuple(p.reads),
                    tuple(p.writes),
                    elab.body,
                    tuple(elab.statics),
                    p.code,
                    p.doc,
                )
            )
            for name in elab.derivatives:
                integrations.append(ir.Integration(p.name, "state", name, self.states[name][1]))
            for st in elab.statics:
                if st.integrated:
                    integrations.append(ir.Integration(p.name, "static", st.name, st.type))
        superposition = []
        for a in platform.actuators:
            terms = tuple(
                ir.Term(behavior_of[s.name], activation_of[behavior_of[s.name]], s.name)
                for s in doc.states
                if s.class_ == "target"
                and s.actuator == a.name
                and s.name in behavior_of
                and behavior_of[s.name] in activation_of
            )
            superposition.append(ir.Superposition(a.name, terms, a.range))
        parameters = tuple(ir.Parameter(n, _value_type(v), v) for n, v in doc.parameters.items())
        return ir.Program(
            doc.name,
            revision,
            doc.cycle,
            doc.team_size,
            platform,
            parameters,
            tuple(states),
            tuple(processors),
            tuple(integrations),
            tuple(superposition),
            tuple(self.schedule),
            doc.doc,
        )


def _unparsed(elab: Elaboration) -> bool:
    return any(d.code in ("E100", "E101", "E102") for d in elab.diagnostics)


def _value_type(v) -> Type:
    if isinstance(v, bool):
        return Type("bool")
    return Type("int") if isinstance(v, int) else FLOAT


def _init_problem(init, t: Type) -> str | None:
    def scalar_ok(v) -> bool:
        if t.base == "bool":
            return isinstance(v, bool)
        if t.base == "int":
            return isinstance(v, int) and not isinstance(v, bool) and -(2**31) <= v < 2**31
        return isinstance(v, int | float) and not isinstance(v, bool)

    if isinstance(init, list):
        if not t.is_array:
            return f"the initial value of a {t} is a single value, not a list"
        if len(init) != t.size or not all(scalar_ok(v) for v in init):
            return f"the initial value of a {t} is one {t.base} or a flat list of {t.size} of them"
        return None
    return None if scalar_ok(init) else f"the initial value must be a {t.base}, got {init!r}"


def _init_const(init, t: Type):
    if init is None:
        return None
    base = Type(t.base)

    def c(v):
        return ir.Const(base, float(v) if t.base == "float" else v)

    if isinstance(init, list):
        return tuple(c(v) for v in init)
    return tuple(c(init) for _ in range(t.size)) if t.is_array else c(init)


def _order(d: Diagnostic):
    rank = {Severity.ERROR: 0, Severity.WARNING: 1, Severity.INFO: 2}[d.severity]
    return (rank, d.processor or "", d.line or 0, d.column or 0, d.code)
