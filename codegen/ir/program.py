"""The checked, scheduled, target-independent program: what every code generator prints.

Nothing downstream parses equation text again: processors arrive here in schedule order, with
derivatives lowered to derivative slots that `integrations` turns into explicit Euler steps.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from codegen.ir.expr import Const
from codegen.ir.stmt import Stmt
from codegen.lang.types import Type
from codegen.model.document import ProcessorKind, StateClass
from codegen.model.platform import Platform


@dataclass(frozen=True, slots=True)
class State:
    name: str
    cls: StateClass
    type: Type
    unit: str | None = None
    range: tuple[float, float] | None = None
    init: Const | tuple[Const, ...] | None = None  # None: zero (false)
    public: bool = False
    doc: str | None = None
    writer: str | None = None  # processor name; None for sensors, "superposition" for actuators
    actuator: str | None = None  # for targets
    integrated: bool = False  # written by a derivative: read as its start-of-cycle value
    level: int | None = None  # for activations: the level of the behavior


@dataclass(frozen=True, slots=True)
class Parameter:
    name: str
    type: Type
    value: int | float | bool


@dataclass(frozen=True, slots=True)
class Static:
    """A persistent processor-local variable, e.g. the mode of a finite state machine."""

    processor: str
    name: str
    type: Type
    init: Const | None
    integrated: bool = False

    @property
    def qualified(self) -> str:
        return f"{self.processor}.{self.name}"


@dataclass(frozen=True, slots=True)
class Integration:
    """After all processors ran: var += cycle * d(var), elementwise for arrays (explicit Euler)."""

    processor: str
    kind: str  # "state" or "static"
    name: str
    type: Type


@dataclass(frozen=True, slots=True)
class ScheduleEntry:
    processor: str
    kind: str  # a ProcessorKind value, or "superposition"
    level: int | None
    reason: str

    def to_json(self) -> dict[str, str | int | None]:
        return {"processor": self.processor, "kind": self.kind, "level": self.level}


@dataclass(frozen=True, slots=True)
class Processor:
    name: str
    kind: ProcessorKind
    level: int
    behavior: str | None
    reads: tuple[str, ...]
    writes: tuple[str, ...]
    body: tuple[Stmt, ...]
    statics: tuple[Static, ...]
    code: str
    doc: str | None = None


@dataclass(frozen=True, slots=True)
class Term:
    behavior: str
    activation: str
    target: str


@dataclass(frozen=True, slots=True)
class Superposition:
    """actuator = sum of activation * target over the behaviors bound to it (paper 6), clamped to range."""

    actuator: str
    terms: tuple[Term, ...]
    range: tuple[float, float] | None


@dataclass(frozen=True, slots=True)
class TraceSlot:
    """One entry of the flat trace vector: a state or a static, `size` doubles from `offset`."""

    name: str
    cls: str  # a StateClass value, or "local" for statics
    type: Type
    offset: int
    processor: str | None


@dataclass(slots=True)
class Program:
    name: str
    revision: str  # content hash of the model document
    cycle: float
    team_size: int
    platform: Platform
    parameters: tuple[Parameter, ...]
    states: tuple[State, ...]  # sensors, sensor variables, activations, targets, actuators
    processors: tuple[Processor, ...]  # in schedule order
    integrations: tuple[Integration, ...]
    superposition: tuple[Superposition, ...]
    schedule: tuple[ScheduleEntry, ...]
    doc: str | None = None
    _by_name: dict[str, State] = field(default_factory=dict, repr=False)

    def state(self, name: str) -> State:
        if not self._by_name:
            self._by_name.update((s.name, s) for s in self.states)
        return self._by_name[name]

    def states_of(self, cls: StateClass) -> list[State]:
        return [s for s in self.states if s.cls is cls]

    @property
    def public(self) -> list[State]:
        return [s for s in self.states if s.public]

    @property
    def statics(self) -> list[Static]:
        return [s for p in self.processors for s in p.statics]

    def trace_layout(self) -> list[TraceSlot]:
        """The flat trace vector: every state in declaration order, then every static, as doubles."""
        slots, offset = [], 0
        for s in self.states:
            slots.append(TraceSlot(s.name, str(s.cls), s.type, offset, s.writer))
            offset += s.type.size
        for st in self.statics:
            slots.append(TraceSlot(st.qualified, "local", st.type, offset, st.processor))
            offset += st.type.size
        return slots
