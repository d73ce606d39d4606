"""Assembling the target-independent program (IR) of a checked model.

States are laid out sensors first, then sensor variables, activations, targets and actuators;
processors in schedule order; every derivative becomes an integration step after the last
processor; every actuator the sum of activation times target over its elementary behaviors.
"""

from __future__ import annotations

from typing import cast

from codegen import ir
from codegen.check.symbols import Symbols, init_const, value_type
from codegen.lang.elaborate import Elaboration
from codegen.model.document import ModelDocument, ProcessorKind, StateClass


def _behaviors(doc: ModelDocument, symbols: Symbols) -> tuple[dict[str, str], dict[str, str], dict[str, int]]:
    """(elementary behavior -> its activation state, target state -> its elementary behavior,
    state -> the level of the processor that writes it)."""
    activation_of: dict[str, str] = {}
    behavior_of: dict[str, str] = {}
    levels: dict[str, int] = {}
    for p in doc.processors:
        behavior = cast(str, p.behavior)  # every elementary processor of a checked model has one
        if p.kind is ProcessorKind.ELEMENTARY_ACTIVATION:
            activation_of[behavior] = next(
                w for w in p.writes if symbols.states[w][0] is StateClass.ACTIVATION
            )
        if p.kind is ProcessorKind.ELEMENTARY_TARGET:
            behavior_of.update(dict.fromkeys(p.writes, behavior))
        levels.update(dict.fromkeys(p.writes, p.effective_level))
    return activation_of, behavior_of, levels


def _states(
    doc: ModelDocument, symbols: Symbols, writer: dict[str, str], integrated: set[str], levels: dict[str, int]
) -> list[ir.State]:
    """Sensors, then sensor variables, activations and targets, then actuators."""
    platform = symbols.platform
    states = [
        ir.State(s.name, StateClass.SENSOR, s.value_type, s.unit, s.range, None, False, s.doc)
        for s in platform.sensors
    ]
    for cls in (StateClass.SENSOR_VAR, StateClass.ACTIVATION, StateClass.TARGET):
        states += [
            ir.State(
                s.name,
                cls,
                s.value_type,
                s.unit,
                s.range,
                init_const(s.init, s.value_type),
                s.public,
                s.doc,
                writer.get(s.name),
                s.actuator,
                s.name in integrated,
                levels.get(s.name) if cls is StateClass.ACTIVATION else None,
            )
            for s in doc.states
            if s.state_class is cls
        ]
    states += [
        ir.State(
            a.name, StateClass.ACTUATOR, a.value_type, a.unit, a.range, None, False, a.doc, "superposition"
        )
        for a in platform.actuators
    ]
    return states


def _processors(
    doc: ModelDocument,
    symbols: Symbols,
    schedule: list[ir.ScheduleEntry],
    elaborations: dict[str, Elaboration],
) -> tuple[list[ir.Processor], list[ir.Integration]]:
    """The processors in schedule order, and the Euler step of every derivative they write."""
    decls = {p.name: p for p in doc.processors}
    processors, integrations = [], []
    for entry in schedule[:-1]:  # the last entry is the superposition
        p = decls[entry.processor]
        elab = elaborations[p.name]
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
        integrations += [ir.Integration(p.name, "state", n, symbols.states[n][1]) for n in elab.derivatives]
        integrations += [
            ir.Integration(p.name, "static", s.name, s.type) for s in elab.statics if s.integrated
        ]
    return processors, integrations


def build_program(
    doc: ModelDocument,
    symbols: Symbols,
    schedule: list[ir.ScheduleEntry],
    elaborations: dict[str, Elaboration],
    writer: dict[str, str],
    integrated: set[str],
    revision: str,
) -> ir.Program:
    platform = symbols.platform
    activation_of, behavior_of, levels = _behaviors(doc, symbols)
    states = _states(doc, symbols, writer, integrated, levels)
    processors, integrations = _processors(doc, symbols, schedule, elaborations)
    superposition = []
    for a in platform.actuators:
        terms = tuple(
            ir.Term(behavior_of[s.name], activation_of[behavior_of[s.name]], s.name)
            for s in doc.states
            if s.class_ == "target" and s.actuator == a.name and behavior_of.get(s.name) in activation_of
        )
        superposition.append(ir.Superposition(a.name, terms, a.range))
    parameters = tuple(ir.Parameter(n, value_type(v), v) for n, v in doc.parameters.items())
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
        tuple(schedule),
        doc.doc,
    )
