"""The static schedule of the processors, and the dependency cycles that prevent one (paper 3.2).

Sensor filters run in data-dependency order, then higher-level behaviors, highest level first,
then elementary activation dynamics, then elementary target dynamics, then the superposition.
Within a phase, dependencies through states that are not integrated order the processors, and
independent ones go by name. A state written by a derivative is read as its start-of-cycle value,
so a dependency through it needs no order and closes no algebraic loop.
"""

from __future__ import annotations

import heapq
from collections import defaultdict
from dataclasses import dataclass

from codegen.check.rules import ARCHITECTURE, phase_key
from codegen.diagnostics import Diagnostic, error, warning
from codegen.ir import ScheduleEntry
from codegen.model.document import ProcessorKind


@dataclass(frozen=True)
class Node:
    name: str
    kind: ProcessorKind
    level: int
    reads: frozenset[str]  # states this processor's code reads (not mates)


@dataclass(frozen=True)
class Graph:
    nodes: dict[str, Node]
    writer: dict[str, str]  # state -> the processor that writes it
    integrated: frozenset[str]


@dataclass
class Edge:
    source: str
    target: str
    states: list[str]


def _edges(graph: Graph) -> dict[tuple[str, str], list[str]]:
    edges: dict[tuple[str, str], list[str]] = defaultdict(list)
    for node in graph.nodes.values():
        for s in sorted(node.reads):
            w = graph.writer.get(s)
            if w is not None and w != node.name and w in graph.nodes:
                edges[(w, node.name)].append(s)
    return edges


def strongly_connected(nodes: list[str], successors: dict[str, list[str]]) -> list[list[str]]:
    """Tarjan's algorithm without recursion; components of more than one node, members sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    components: list[list[str]] = []
    counter = 0
    for root in nodes:
        if root in index:
            continue
        work = [(root, iter(successors.get(root, ())))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(successors.get(child, ()))))
                elif child in on_stack:
                    low[v] = min(low[v], index[child])
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[v])
            if low[v] == index[v]:
                component = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    component.append(w)
                    if w == v:
                        break
                if len(component) > 1:
                    components.append(sorted(component))
    return components


def _cycle_text(members: list[str], edges: dict[tuple[str, str], list[str]]) -> tuple[str, list[str]]:
    member_set = set(members)
    states = sorted({s for (a, b), ss in edges.items() if a in member_set and b in member_set for s in ss})
    return ", ".join(members), states


def build(graph: Graph) -> tuple[list[ScheduleEntry], list[Diagnostic]]:
    """The schedule, with a reason per entry, and the diagnostics of cycles and late reads."""
    diagnostics: list[Diagnostic] = []
    edges = _edges(graph)
    key = {n.name: phase_key(n.kind, n.level) for n in graph.nodes.values()}

    # Same-cycle dependencies: through non-integrated states, from a writer that runs no later.
    order_edges: dict[str, list[str]] = defaultdict(list)
    preds: dict[str, dict[str, list[str]]] = defaultdict(dict)
    for (w, r), states in edges.items():
        live = [s for s in states if s not in graph.integrated]
        if not live:
            continue
        if key[w] == key[r]:
            order_edges[w].append(r)
            preds[r][w] = live
        elif key[w] > key[r]:
            reader = graph.nodes[r]
            writer = graph.nodes[w]
            for s in live:
                diagnostics.append(
                    warning(
                        "W070",
                        f"{r} ({ARCHITECTURE[reader.kind].title}) reads {s!r} before its writer {w} "
                        f"({ARCHITECTURE[writer.kind].title}) runs: it sees the previous cycle's value",
                        processor=r,
                        state=s,
                    )
                )

    names = sorted(graph.nodes)
    for members in strongly_connected(names, order_edges):
        procs, states = _cycle_text(members, {k: v for k, v in edges.items() if set(v) - graph.integrated})
        states = [s for s in states if s not in graph.integrated]
        for p in members:
            diagnostics.append(
                error(
                    "E071",
                    f"algebraic loop through processors {procs} and states {', '.join(states)}: none of "
                    "these states is integrated, so no order computes them; break the loop with a "
                    "derivative or by removing a dependency",
                    processor=p,
                )
            )

    diagnostics += _level_cycles(graph, edges)

    # Kahn's algorithm per phase; the heap breaks ties by name. Members of a cycle go last, by name.
    by_phase: dict[tuple[int, int], list[str]] = defaultdict(list)
    for n in names:
        by_phase[key[n]].append(n)
    entries: list[ScheduleEntry] = []
    for phase in sorted(by_phase):
        members = by_phase[phase]
        indegree = {n: len(preds[n]) for n in members}
        ready = [n for n in members if indegree[n] == 0]
        heapq.heapify(ready)
        done: list[str] = []
        while ready:
            n = heapq.heappop(ready)
            done.append(n)
            for succ in order_edges.get(n, ()):
                indegree[succ] -= 1
                if indegree[succ] == 0:
                    heapq.heappush(ready, succ)
        done += sorted(set(members) - set(done))
        for n in done:
            entries.append(_entry(graph.nodes[n], preds[n]))
    entries.append(
        ScheduleEntry(
            "superposition",
            "superposition",
            None,
            "actuator superposition u = sum a_i u_i over the elementary behaviors, after all targets",
        )
    )
    return entries, diagnostics


def _entry(node: Node, preds: dict[str, list[str]]) -> ScheduleEntry:
    rule = ARCHITECTURE[node.kind]
    reason = {
        ProcessorKind.SENSOR_FILTER: "sensor filter, first, in data-dependency order",
        ProcessorKind.HIGHER_ACTIVATION: f"higher-level behavior at level {node.level}: higher levels run first",
        ProcessorKind.ELEMENTARY_ACTIVATION: "elementary activation dynamics, after all higher-level behaviors",
        ProcessorKind.ELEMENTARY_TARGET: "elementary target dynamics, after all activations",
    }[node.kind]
    if preds:
        after = "; ".join(f"{p} (writes {', '.join(s)})" for p, s in sorted(preds.items()))
        reason += f"; after {after}"
    else:
        reason += "; no same-phase dependency, placed by name"
    level = node.level if rule.levelled else 0
    return ScheduleEntry(node.name, str(node.kind), level, reason)


def _level_cycles(graph: Graph, edges: dict[tuple[str, str], list[str]]) -> list[Diagnostic]:
    """Dual Dynamics forbids activation cycles from lower-level behaviors to higher ones (paper 3.2)."""
    behavior_kinds = (ProcessorKind.HIGHER_ACTIVATION, ProcessorKind.ELEMENTARY_ACTIVATION)
    act = {n for n, node in graph.nodes.items() if node.kind in behavior_kinds}
    succ: dict[str, list[str]] = defaultdict(list)
    upward: list[tuple[str, str, list[str]]] = []
    for (w, r), states in edges.items():
        if w in act and r in act:
            succ[w].append(r)
            if graph.nodes[w].level < graph.nodes[r].level:
                upward.append((w, r, states))
    diagnostics = []
    cyclic: set[str] = set()
    for members in strongly_connected(sorted(act), succ):
        if len({graph.nodes[m].level for m in members}) > 1:
            procs, states = _cycle_text(members, edges)
            cyclic |= set(members)
            for p in members:
                diagnostics.append(
                    error(
                        "E080",
                        f"activation cycle across levels through processors {procs} and states "
                        f"{', '.join(states)}: Dual Dynamics forbids a lower-level behavior to drive a higher "
                        "level that drives it",
                        processor=p,
                    )
                )
    for w, r, states in upward:
        if w in cyclic and r in cyclic:
            continue
        diagnostics.append(
            warning(
                "W081",
                f"{r} (level {graph.nodes[r].level}) reads the activation {', '.join(states)} of the "
                f"lower level {graph.nodes[w].level}; in Dual Dynamics influence flows from higher to lower levels",
                processor=r,
                state=states[0],
            )
        )
    return diagnostics
