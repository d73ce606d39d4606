"""Connectivity: each processor against the architecture template, its code against its lists,
and the wiring of the whole graph (one writer per state, complete elementary behaviors).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from codegen.check.rules import ARCHITECTURE, Access, KindRule
from codegen.check.symbols import Symbols
from codegen.diagnostics import Diagnostic, Location, error, info, warning
from codegen.lang.elaborate import Elaboration
from codegen.model.document import ModelDocument, ProcessorDecl, ProcessorKind, StateClass, StateDecl

PARSE_ERRORS = ("E100", "E101", "E102")


def unparsed(elab: Elaboration) -> bool:
    return any(d.code in PARSE_ERRORS for d in elab.diagnostics)


def processor_diagnostics(p: ProcessorDecl, elab: Elaboration, symbols: Symbols) -> list[Diagnostic]:
    """One processor on its own: its kind, its `reads`/`writes`, and its code against those lists."""
    rule = ARCHITECTURE[p.kind]
    out: list[Diagnostic] = []
    where: Location = {"processor": p.name}
    if rule.levelled and (p.level is None or p.level < 1):
        out.append(error("E030", f"{rule.title} {p.name!r} needs a level >= 1", **where))
    if not rule.levelled and p.level not in (None, 0):
        out.append(
            error("E031", f"{rule.title} {p.name!r} has no level (elementary behaviors are level 0)", **where)
        )
    if rule.behavior and p.behavior is None:
        out.append(
            error(
                "E032", f"{rule.title} {p.name!r} needs `behavior:` naming its elementary behavior", **where
            )
        )
    if p.kind is ProcessorKind.SENSOR_FILTER and p.behavior is not None:
        out.append(error("E033", f"sensor filter {p.name!r} belongs to no behavior", **where))
    out += [d for name in p.writes if (d := _declared_write(p, name, rule, symbols))]
    out += [d for name in p.reads if (d := _declared_read(p, name, symbols))]
    out += elab.diagnostics
    if unparsed(elab):
        return out  # the code did not parse: comparing it with the graph would only repeat that

    declared_reads, declared_writes = set(p.reads), set(p.writes)
    for name, (line, column) in elab.reads.items():
        base = name.removeprefix("mates.")
        if name not in declared_reads and name not in declared_writes:
            out.append(
                error(
                    "E045",
                    f"the code reads {name!r}, which is not in `reads`",
                    state=base,
                    line=line,
                    column=column,
                    processor=p.name,
                )
            )
        if base in symbols.states and not name.startswith("mates."):
            out += _read_access(p, base, rule, symbols, line, column)
    for name, (line, column) in elab.writes.items():
        if name not in declared_writes:
            out.append(
                error(
                    "E046",
                    f"the code writes {name!r}, which is not in `writes`",
                    state=name,
                    line=line,
                    column=column,
                    processor=p.name,
                )
            )
    for name in p.reads:
        if name not in elab.reads:
            out.append(
                warning(
                    "W047",
                    f"{name!r} is in `reads` but the code never reads it",
                    state=name.removeprefix("mates."),
                    processor=p.name,
                )
            )
    for name in p.writes:
        if name not in elab.writes and name in symbols.states:
            out.append(
                error(
                    "E048",
                    f"{name!r} is in `writes` but the code never writes it",
                    state=name,
                    processor=p.name,
                )
            )
    return out


def _declared_write(p: ProcessorDecl, name: str, rule: KindRule, symbols: Symbols) -> Diagnostic | None:
    where: Location = {"processor": p.name, "state": name}
    if name not in symbols.states:
        return error("E041", f"`writes` names {name!r}, which is not a state", **where)
    cls = symbols.states[name][0]
    if cls is StateClass.SENSOR:
        return error("E150", f"{name!r} is a sensor; nobody writes a sensor", **where)
    if cls is StateClass.ACTUATOR:
        return error(
            "E151", f"{name!r} is an actuator; actuators are the generated superposition of targets", **where
        )
    if cls not in rule.writes:
        allowed = " or ".join(str(c) for c in sorted(rule.writes))
        return error("E042", f"a {rule.title} writes {allowed} states, {name!r} is {cls}", **where)
    return None


def _declared_read(p: ProcessorDecl, name: str, symbols: Symbols) -> Diagnostic | None:
    base = name.removeprefix("mates.")
    if base not in symbols.states:
        return error(
            "E040", f"`reads` names {base!r}, which is not a state or sensor", processor=p.name, state=base
        )
    if name.startswith("mates.") and base not in symbols.public:
        return error(
            "E140", f"`reads` names {name!r}, but {base!r} is not public", processor=p.name, state=base
        )
    return None


def _read_access(
    p: ProcessorDecl, name: str, rule: KindRule, symbols: Symbols, line: int, column: int
) -> list[Diagnostic]:
    cls = symbols.states[name][0]
    access = rule.reads.get(cls, Access.OK)
    where: Location = {"processor": p.name, "state": name, "line": line, "column": column}
    if access is Access.FORBIDDEN:
        return [error("E043", f"a {rule.title} may not read the {cls} {name!r}", **where)]
    if access is Access.WARN and name not in p.writes:
        return [warning("W044", f"{p.name} reads the {cls} {name!r}: {rule.read_notes[cls]}", **where)]
    return []


@dataclass
class Wiring:
    """Who writes which state, and the processors of each elementary behavior."""

    symbols: Symbols
    writer: dict[str, str] = field(default_factory=dict)
    behaviors: dict[str, dict[ProcessorKind, ProcessorDecl]] = field(default_factory=dict)

    def add(self, p: ProcessorDecl) -> list[Diagnostic]:
        out = []
        rule = ARCHITECTURE[p.kind]
        if rule.behavior and p.behavior is not None:
            slot = self.behaviors.setdefault(p.behavior, {})
            if p.kind in slot:
                out.append(
                    error(
                        "E060",
                        f"behavior {p.behavior!r} has two {rule.title} processors: "
                        f"{slot[p.kind].name} and {p.name}",
                        processor=p.name,
                    )
                )
            else:
                slot[p.kind] = p
        for name in p.writes:
            if name in self.writer and self.writer[name] != p.name:
                out.append(
                    error(
                        "E050",
                        f"state {name!r} has two writers: {self.writer[name]} and {p.name}",
                        processor=p.name,
                        state=name,
                    )
                )
            elif name in self.symbols.states:
                self.writer[name] = p.name
        return out

    def diagnostics(self, doc: ModelDocument) -> list[Diagnostic]:
        """The checks of the whole graph once every processor is added."""
        out = []
        declared = {s.name: s for s in doc.states}
        for s in doc.states:
            if s.name not in self.writer and self.symbols.states.get(s.name, (None,))[0] is s.state_class:
                out.append(
                    error(
                        "E051",
                        f"{s.class_} {s.name!r} has no writer: no processor lists it in `writes`",
                        state=s.name,
                    )
                )
        for name, slot in self.behaviors.items():
            out += _behavior_problems(name, slot, declared)
        used = {s.actuator for s in doc.states if s.class_ == "target"}
        for a in self.symbols.platform.actuators:
            if a.name not in used:
                out.append(info("I090", f"no target drives actuator {a.name!r}; it stays 0", state=a.name))
        return out


def _behavior_problems(
    name: str, slot: dict[ProcessorKind, ProcessorDecl], declared: dict[str, StateDecl]
) -> list[Diagnostic]:
    out = []
    act = slot.get(ProcessorKind.ELEMENTARY_ACTIVATION)
    tgt = slot.get(ProcessorKind.ELEMENTARY_TARGET)
    if tgt is not None and act is None:
        out.append(
            error(
                "E062",
                f"behavior {name!r} has target dynamics but no activation dynamics to weigh them",
                processor=tgt.name,
            )
        )
    if act is not None:
        acts = [w for w in act.writes if w in declared and declared[w].class_ == "activation"]
        if len(acts) != 1:
            out.append(
                error(
                    "E063",
                    f"the activation dynamics of behavior {name!r} write {len(acts)} activations; "
                    "an elementary behavior has exactly one",
                    processor=act.name,
                )
            )
    if tgt is not None:
        bound: dict[str, str] = {}
        for t in tgt.writes:
            a = declared[t].actuator if t in declared else None
            if a is not None and a in bound:
                out.append(
                    error(
                        "E064",
                        f"behavior {name!r} has two targets for actuator {a!r}: {bound[a]} and {t}",
                        processor=tgt.name,
                        state=t,
                    )
                )
            elif a is not None:
                bound[a] = t
    return out
