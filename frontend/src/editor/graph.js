// The draft as React Flow nodes and edges: a node per processor and per state (declared, and the
// platform's sensors and actuators), edges state -> processor for reads, processor -> state for
// writes, target -> actuator for the generated superposition; and a drawn connection as an edit.
import { MarkerType } from "@xyflow/react";
import { layoutOf } from "./edits";
import { placeNodes } from "./layout";

export const processorId = (name) => `p:${name}`;
export const stateId = (name) => `s:${name}`;
const mates = /^mates\./;
const listOf = (value) => (Array.isArray(value) ? value : []);
const named = (item) => item && typeof item === "object" && typeof item.name === "string";

/** The states the graph shows, name -> {cls, unit, public}: declared ones, all actuators, the
 * sensors that are read (or all of them), and names read or written that nothing declares. */
function collectStates(draft, platform, allSensors) {
  const states = new Map();
  const processors = listOf(draft.processors).filter(named);
  const used = new Set(processors.flatMap((p) => [...listOf(p.reads), ...listOf(p.writes)].map((r) => String(r).replace(mates, ""))));
  for (const s of listOf(platform?.sensors)) {
    if (allSensors || used.has(s.name)) states.set(s.name, { cls: "sensor", unit: s.unit, type: s.type });
  }
  for (const s of listOf(draft.states).filter(named)) {
    states.set(s.name, { cls: s.class, unit: s.unit, type: s.type, public: !!s.public, actuator: s.actuator });
  }
  for (const a of listOf(platform?.actuators)) {
    if (!states.has(a.name)) states.set(a.name, { cls: "actuator", unit: a.unit, type: a.type });
  }
  for (const name of used) if (!states.has(name)) states.set(name, { cls: "unknown" });
  return states;
}

function diagnosticCounts(diagnostics) {
  const counts = new Map();
  for (const d of diagnostics || []) {
    const key = d.processor ? processorId(d.processor) : d.state ? stateId(d.state) : null;
    if (!key) continue;
    const c = counts.get(key) || { errors: 0, warnings: 0 };
    if (d.severity === "error") c.errors += 1;
    else if (d.severity === "warning") c.warnings += 1;
    counts.set(key, c);
  }
  return counts;
}

/**
 * {nodes, edges} of React Flow for a draft, placed (see layout.js). `platform` is the platform
 * document ({sensors, actuators}), `schedule` the processors' names in the checker's order.
 */
export function draftToFlow(draft, platform, schedule, { allSensors = false } = {}) {
  const processors = listOf(draft.processors).filter(named);
  const states = collectStates(draft, platform, allSensors);

  const edges = [];
  const seen = new Set();
  const edge = (e) => {
    if (seen.has(e.id)) return;
    seen.add(e.id);
    edges.push({ markerEnd: { type: MarkerType.ArrowClosed, width: 16, height: 16 }, ...e });
  };
  for (const p of processors) {
    for (const entry of listOf(p.reads)) {
      const name = String(entry).replace(mates, "");
      edge({
        id: `read|${p.name}|${entry}`,
        source: stateId(name),
        target: processorId(p.name),
        label: mates.test(entry) ? "mates" : undefined,
        ariaLabel: `${p.name} reads ${entry}`,
        className: mates.test(entry) ? "edge-read edge-mates" : "edge-read",
        data: { kind: "read", processor: p.name, entry: String(entry) },
      });
    }
    for (const entry of listOf(p.writes)) {
      edge({
        id: `write|${p.name}|${entry}`,
        source: processorId(p.name),
        target: stateId(String(entry)),
        className: "edge-write",
        ariaLabel: `${p.name} writes ${entry}`,
        data: { kind: "write", processor: p.name, entry: String(entry) },
      });
    }
  }
  for (const [name, s] of states) {
    if (s.cls === "target" && s.actuator && states.get(s.actuator)?.cls === "actuator") {
      edge({
        id: `drive|${name}|${s.actuator}`,
        source: stateId(name),
        target: stateId(s.actuator),
        className: "edge-drive",
        deletable: false,
        selectable: false,
        data: { kind: "drive" },
      });
    }
  }

  const nodes = [
    ...processors.map((p) => ({
      id: processorId(p.name),
      type: "processor",
      data: { name: p.name, kind: p.kind },
    })),
    ...[...states].map(([name, s]) => ({
      id: stateId(name),
      type: "state",
      deletable: !["sensor", "actuator", "unknown"].includes(s.cls),
      data: { name, ...s },
    })),
  ];
  const positions = placeNodes(
    nodes.map((n) => ({ id: n.id, type: n.type, name: n.data.name, kind: n.data.kind, cls: n.data.cls })),
    edges,
    layoutOf(draft),
    schedule,
  );
  for (const n of nodes) n.position = positions[n.id] || { x: 0, y: 0 };
  return { nodes, edges };
}

/** The nodes with what the checker said (errors and warnings per node, each processor's step),
 * and which one the side panel shows (`current`, a node id). */
export function withCheck(nodes, check, current = null) {
  const counts = diagnosticCounts(check?.diagnostics);
  const step = new Map(listOf(check?.schedule).map((entry, i) => [entry.processor, i + 1]));
  return nodes.map((n) => {
    const c = counts.get(n.id) || { errors: 0, warnings: 0 };
    const s = n.type === "processor" ? step.get(n.data.name) : undefined;
    return { ...n, data: { ...n.data, ...c, step: s, current: n.id === current } };
  });
}

/** What the drawing depends on besides code: a key that changes only when the structure does. */
export function structureKey(draft) {
  return JSON.stringify([
    listOf(draft.processors).map((p) => (named(p) ? [p.name, p.kind, p.reads, p.writes] : null)),
    draft.states,
    draft.layout,
  ]);
}

/** What drawing a connection means: {read: [processor, state]} or {write: [processor, state]}, or null. */
export function connectionEdit(connection, stateClasses) {
  const { source, target } = connection;
  if (!source || !target) return null;
  if (source.startsWith("s:") && target.startsWith("p:")) return { read: [target.slice(2), source.slice(2)] };
  if (source.startsWith("p:") && target.startsWith("s:")) {
    const cls = stateClasses.get(target.slice(2));
    if (cls === "sensor" || cls === "actuator") return null; // the platform and the superposition write these
    return { write: [source.slice(2), target.slice(2)] };
  }
  return null;
}
