"""The checker: a model document in, diagnostics, the static schedule and the IR out.

`Checker` keeps what it learnt between calls (parses by code text, elaborations by code and
environment), so that the live validation of an edit re-checks only the processor that changed
and then the graph. `check_document` is the one-shot form.
"""

from __future__ import annotations

import gc
import hashlib
import json
from collections import OrderedDict
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar, cast

from codegen import ir
from codegen.check.connectivity import Wiring, processor_diagnostics, unparsed
from codegen.check.lowering import build_program
from codegen.check.schedule import Graph, Node
from codegen.check.schedule import build as build_schedule
from codegen.check.symbols import Symbols, build_symbols
from codegen.diagnostics import Diagnostic, Severity, error, has_errors
from codegen.lang.elaborate import Elaboration, Environment, elaborate
from codegen.lang.parser import parse
from codegen.model.document import ModelDocument, ProcessorDecl
from codegen.model.loading import LoadError, validate
from codegen.model.names import RESERVED_PROCESSORS
from codegen.model.platform import Platform, find_platform_file, load_platform_file


def content_hash(document: Any) -> str:
    """sha256 of the canonical JSON of a document: the revision hash."""
    text = json.dumps(document, sort_keys=True, separators=(",", ":"), ensure_ascii=False, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


K = TypeVar("K")
V = TypeVar("V")
_Scheduled = tuple[list[ir.ScheduleEntry], list[Diagnostic]]  # a schedule and its diagnostics
_ProcessorCheck = tuple[list[Diagnostic], Node]  # one processor's diagnostics and graph node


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

    def to_json(self) -> dict[str, Any]:
        """The contract of `dd-designer check --json` and `POST /api/validate`."""
        return {
            "ok": self.ok,
            "diagnostics": [d.to_json() for d in self.diagnostics],
            "schedule": [e.to_json() for e in self.schedule],
        }


class _LRU(OrderedDict[K, V]):
    def __init__(self, size: int):
        super().__init__()
        self.size = size

    def find(self, key: K) -> V | None:
        """The value of key, now the most recently used, or None."""
        value = self.get(key)
        if value is not None:
            self.move_to_end(key)
        return value

    def store(self, key: K, value: V) -> None:
        self[key] = value
        self.move_to_end(key)
        if len(self) > self.size:
            self.popitem(last=False)


class Checker:
    def __init__(self, cache_size: int = 20000):
        # (code, processor) -> (the environment's key, the elaboration)
        self._elaborations: _LRU[tuple[str, str], tuple[str, Elaboration]] = _LRU(cache_size)
        self._last: _Run | None = None
        self._locals: dict[int, tuple[ProcessorDecl, str, Elaboration, _ProcessorCheck]] = {}
        self._last_graph: tuple[Graph, _Scheduled] | None = None

    def check(self, data: Any, *, source: str = "model", base_dir: Path | None = None) -> CheckResult:
        """Checks a model document (plain data as read from YAML/JSON); never raises for bad input."""
        with _collector_paused():  # validation allocates a model object per state and processor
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
        with _collector_paused():
            run.execute(symbols_from)
        self._last = run

        def build() -> ir.Program:
            with _collector_paused():
                rev = (
                    revision() if revision else content_hash(document.model_dump(by_alias=True, mode="json"))
                )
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

    def schedule(self, graph: Graph) -> _Scheduled:
        """The schedule of a graph; an edit that leaves the graph as it was reuses the last one."""
        if self._last_graph is not None and self._last_graph[0] == graph:
            return self._last_graph[1]
        out = build_schedule(graph)
        self._last_graph = (graph, out)
        return out

    def processor_check(self, p: ProcessorDecl, symbols: Symbols, elab: Elaboration) -> _ProcessorCheck:
        """One processor's own diagnostics and its node of the graph, kept while the same
        declaration is checked again with the same elaboration."""
        entry = self._locals.get(id(p))
        if entry is not None and entry[0] is p and entry[1] == symbols.env_key and entry[2] is elab:
            return entry[3]
        if len(self._locals) > 50000:
            self._locals.clear()
        out = (processor_diagnostics(p, elab, symbols), _graph_node(p, elab))
        self._locals[id(p)] = (p, symbols.env_key, elab, out)
        return out

    @property
    def last_document(self) -> ModelDocument | None:
        return self._last.doc if self._last is not None else None

    def elaboration(self, code: str, env: Environment, env_key: str, processor: str) -> Elaboration:
        """One processor's body elaborated in `env`, reused while the code and what it looks up in
        the environment stay the same (so a new state re-elaborates only the bodies naming it)."""
        key = (code, processor)
        known = self._elaborations.find(key)
        if known is not None:
            known_key, elab = known
            if known_key == env_key:
                return elab
            if elab.holds_in(env):
                self._elaborations.store(key, (env_key, elab))
                return elab
        parsed = parse(code)
        if parsed.program is None:
            located = [d.located(processor=processor) for d in parsed.diagnostics]
            elab = Elaboration(diagnostics=located, questions={})  # a syntax error holds anywhere
        else:
            elab = elaborate(parsed.program, env, processor)
        self._elaborations.store(key, (env_key, elab))
        return elab


@contextmanager
def _collector_paused() -> Iterator[None]:
    """Holds off Python's cyclic garbage collector while a check allocates its trees.

    A check builds hundreds of thousands of small acyclic objects (syntax trees, IR); the
    collector would scan them again and again as they pile up, a third of a cold check's time.
    What outlives the check (the checker's caches, the result) is moved to the oldest generation
    at once, as two young collections would move it, without scanning it: the next full
    collection looks at it. (Freezing then unfreezing moves every object there; it is skipped
    when something else keeps objects frozen, which unfreezing would undo.)
    """
    if not gc.isenabled():  # already paused, perhaps by a check in another thread
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        if gc.get_freeze_count() == 0:
            gc.freeze()
            gc.unfreeze()
        gc.enable()


_default = Checker()


def check_document(data: Any, *, source: str = "model", base_dir: Path | None = None) -> CheckResult:
    """Checks one model document with the shared checker (its caches make re-checks cheap)."""
    return _default.check(data, source=source, base_dir=base_dir)


def resolve_platform(
    spec: str | dict[str, Any], base_dir: Path | None
) -> tuple[Platform | None, list[Diagnostic]]:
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
    """One check of one document: symbols, each processor, the wiring, the schedule."""

    def __init__(self, checker: Checker, document: ModelDocument, base_dir: Path | None):
        self.checker = checker
        self.doc = document
        self.base_dir = base_dir
        self.diagnostics: list[Diagnostic] = []
        self.schedule: list[ir.ScheduleEntry] = []
        self.symbols: Symbols | None = None
        self.wiring: Wiring | None = None
        self.wiring_problems: list[Diagnostic] = []
        self.elaborations: dict[str, Elaboration] = {}
        self.integrated: set[str] = set()

    def execute(self, symbols_from: _Run | None = None) -> None:
        # An edit of code alone (Checker.edit_code) keeps every declaration: the symbols and the
        # wiring are the last run's.
        last = symbols_from if symbols_from is not None and symbols_from.wiring is not None else None
        if last is not None:
            symbols = cast(Symbols, last.symbols)  # a run that has its wiring has its symbols
        else:
            platform, problems = resolve_platform(self.doc.platform, self.base_dir)
            self.diagnostics += problems
            if platform is None:
                return
            symbols = build_symbols(self.doc, platform)
        self.symbols = symbols
        self.diagnostics += symbols.diagnostics
        processors = self._unique_processors()
        if last is not None:
            wiring, self.wiring_problems = cast(Wiring, last.wiring), last.wiring_problems
        else:
            wiring = Wiring(symbols)
            self.wiring_problems = [d for p in processors for d in wiring.add(p)]
            self.wiring_problems += wiring.diagnostics(self.doc)
        self.wiring = wiring
        self.diagnostics += self.wiring_problems
        nodes = {}
        for p in processors:
            elab = self.checker.elaboration(p.code, symbols.env, symbols.env_key, p.name)
            self.elaborations[p.name] = elab
            if not unparsed(elab):
                self.integrated |= set(elab.derivatives)
            diagnostics, nodes[p.name] = self.checker.processor_check(p, symbols, elab)
            self.diagnostics += diagnostics
        graph = Graph(nodes, dict(wiring.writer), frozenset(self.integrated))
        self.schedule, problems = self.checker.schedule(graph)
        # A read the architecture table already flags (W044) need not be flagged again as late.
        flagged = {(d.processor, d.state) for d in self.diagnostics if d.code == "W044"}
        self.diagnostics += [
            d for d in problems if not (d.code == "W070" and (d.processor, d.state) in flagged)
        ]
        self.diagnostics.sort(key=_order)

    def _unique_processors(self) -> list[ProcessorDecl]:
        seen: set[str] = set()
        out = []
        for p in self.doc.processors:
            if p.name in seen:
                self.diagnostics.append(
                    error("E012", f"processor {p.name!r} is declared twice", processor=p.name)
                )
            elif p.name in RESERVED_PROCESSORS:
                self.diagnostics.append(
                    error(
                        "E013",
                        f"{p.name!r} names the generated last step; choose another name",
                        processor=p.name,
                    )
                )
            else:
                seen.add(p.name)
                out.append(p)
        return out

    def program(self, revision: str) -> ir.Program:
        """The IR of a run without errors (which has its symbols and its wiring)."""
        return build_program(
            self.doc,
            cast(Symbols, self.symbols),
            self.schedule,
            self.elaborations,
            cast(Wiring, self.wiring).writer,
            self.integrated,
            revision,
        )


def _graph_node(p: ProcessorDecl, elab: Elaboration) -> Node:
    # What the code reads; the declared list stands in for code that did not parse.
    reads = {r for r in elab.reads if not r.startswith("mates.")} or {
        r for r in p.reads if not r.startswith("mates.")
    }
    return Node(p.name, p.kind, p.effective_level, frozenset(reads))


def _order(d: Diagnostic) -> tuple[int, str, int, int, str]:
    rank = {Severity.ERROR: 0, Severity.WARNING: 1, Severity.INFO: 2}[d.severity]
    return (rank, d.processor or "", d.line or 0, d.column or 0, d.code)
