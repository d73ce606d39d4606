// The draft as React Flow nodes and edges: a node per processor and per state (declared, and the
// platform's sensors and actuators), edges state -> processor for reads, processor -> state for
// writes, target -> actuator for the generated superposition; and a drawn connection as an edit.
import { MarkerType, type Connection, type Edge, type Node, type Rect } from "@xyflow/react";
import type { Schemas } from "../api";
import {
  actuatorsOf,
  entriesOf,
  isNamed,
  layoutOf,
  type Named,
  listOf,
  processorsOf,
  sensorsOf,
  textOf,
  type ModelDocument,
  type PlatformDocument,
} from "./document";
import { placeNodes } from "./layout";

/** What the checker said of a node, and whether the side panel shows it. */
export type CheckMarks = {
  errors: number;
  warnings: number;
  current: boolean;
};
export type ProcessorData = CheckMarks & {
  name: string;
  kind: string; // a kind of PROCESSOR_KINDS, or what a broken document says
  step: number | undefined; // its place in the schedule
  level: number | undefined; // a higher activation's level (1 and up)
  pinned: boolean; // kept in place by auto-layout (dragged since opening, or pinned by hand)
};
/** A state's class: a declared one's (STATE_CLASSES, or what a broken document says), a sensor
 * or actuator of the platform, or "unknown" for a name read or written that nothing declares. */
export type StateData = CheckMarks & {
  name: string;
  cls: string;
  unit: string | undefined;
  type: string | undefined;
  public: boolean;
  actuator: string | undefined;
  pinned: boolean;
};
export type ProcessorNode = Node<ProcessorData, "processor">;
export type StateNode = Node<StateData, "state">;
export type EditorNode = ProcessorNode | StateNode;

/** A read (state -> processor) or a write (processor -> state): `entry` as the document has it;
 * `team` for a read of the team mates' values of a public state (`mates.NAME`, the blackboard). */
export type LinkData = { kind: "read" | "write"; processor: string; entry: string; team: boolean };
/** A target bound to its actuator (the superposition writes it; not editable). */
export type DriveData = { kind: "drive" };
export type LinkEdge = Edge<LinkData>;
export type DriveEdge = Edge<DriveData>;
export type EditorEdge = LinkEdge | DriveEdge;

/** A drawn connection as an edit of the draft. */
export type ConnectionEdit = { read: [string, string] } | { write: [string, string] };

export const processorId = (name: string): string => `p:${name}`;
export const stateId = (name: string): string => `s:${name}`;
const mates = /^mates\./;
const PLATFORM_CLASSES = ["sensor", "actuator", "unknown"];
const UNMARKED: CheckMarks = { errors: 0, warnings: 0, current: false };

type StateFacts = Omit<StateData, keyof CheckMarks | "name" | "pinned">;

/** The states the graph shows, name -> facts: declared ones, all actuators, the sensors that are
 * read (or all of them), and names read or written that nothing declares. */
function collectStates(draft: ModelDocument, platform: PlatformDocument | null, allSensors: boolean): Map<string, StateFacts> {
  const states = new Map<string, StateFacts>();
  const bare = { public: false, actuator: undefined };
  const used = new Set(
    processorsOf(draft).flatMap((p) => [...entriesOf(p.reads), ...entriesOf(p.writes)].map((r) => r.replace(mates, ""))),
  );
  for (const s of sensorsOf(platform)) {
    if (allSensors || used.has(s.name)) states.set(s.name, { ...bare, cls: "sensor", unit: s.unit, type: s.type });
  }
  for (const s of listOf(draft.states).filter(isNamed)) {
    states.set(s.name, {
      cls: String(s.class),
      unit: textOf(s, "unit"),
      type: textOf(s, "type"),
      public: Boolean(s.public),
      actuator: textOf(s, "actuator"),
    });
  }
  for (const a of actuatorsOf(platform)) {
    if (!states.has(a.name)) states.set(a.name, { ...bare, cls: "actuator", unit: a.unit, type: a.type });
  }
  for (const name of used) {
    if (!states.has(name)) states.set(name, { ...bare, cls: "unknown", unit: undefined, type: undefined });
  }
  return states;
}

function diagnosticCounts(diagnostics: Schemas["Diagnostic"][]): Map<string, { errors: number; warnings: number }> {
  const counts = new Map<string, { errors: number; warnings: number }>();
  for (const d of diagnostics) {
    const key = d.processor ? processorId(d.processor) : d.state ? stateId(d.state) : null;
    if (!key) continue;
    const c = counts.get(key) ?? { errors: 0, warnings: 0 };
    if (d.severity === "error") c.errors += 1;
    else if (d.severity === "warning") c.warnings += 1;
    counts.set(key, c);
  }
  return counts;
}

/** A higher activation's level (a whole number of 1 or more), else undefined. */
function levelOf(p: Named): number | undefined {
  return p.kind === "higher_activation" && typeof p.level === "number" && p.level >= 1 ? p.level : undefined;
}

/**
 * {nodes, edges} of React Flow for a draft, placed (see layout.ts). `platform` is the platform
 * document ({sensors, actuators}), `schedule` the processors' names in the checker's order;
 * `view`, the visible part of the drawing, is where nodes without a stored place go.
 */
export function draftToFlow(
  draft: ModelDocument,
  platform: PlatformDocument | null,
  schedule: string[],
  { allSensors = false, view = null }: { allSensors?: boolean; view?: Rect | null } = {},
): { nodes: EditorNode[]; edges: EditorEdge[] } {
  const processors = processorsOf(draft);
  const states = collectStates(draft, platform, allSensors);

  const edges: EditorEdge[] = [];
  const seen = new Set<string>();
  const edge = (e: EditorEdge) => {
    if (seen.has(e.id)) return;
    seen.add(e.id);
    edges.push({ markerEnd: { type: MarkerType.ArrowClosed, width: 16, height: 16 }, ...e });
  };
  for (const p of processors) {
    for (const entry of entriesOf(p.reads)) {
      const team = mates.test(entry);
      edge({
        id: `read|${p.name}|${entry}`,
        source: stateId(entry.replace(mates, "")),
        target: processorId(p.name),
        ...(team ? { label: "mates" } : {}),
        ariaLabel: team ? `${p.name} reads the team mates' ${entry.replace(mates, "")}` : `${p.name} reads ${entry}`,
        data: { kind: "read", processor: p.name, entry, team },
      });
    }
    for (const entry of entriesOf(p.writes)) {
      edge({
        id: `write|${p.name}|${entry}`,
        source: processorId(p.name),
        target: stateId(entry),
        ariaLabel: `${p.name} writes ${entry}`,
        data: { kind: "write", processor: p.name, entry, team: false },
      });
    }
  }
  for (const [name, s] of states) {
    if (s.cls === "target" && s.actuator && states.get(s.actuator)?.cls === "actuator") {
      edge({
        id: `drive|${name}|${s.actuator}`,
        source: stateId(name),
        target: stateId(s.actuator),
        deletable: false,
        selectable: false,
        data: { kind: "drive" },
      });
    }
  }

  const origin = { x: 0, y: 0 };
  const nodes: EditorNode[] = [
    ...processors.map(
      (p): ProcessorNode => ({
        id: processorId(p.name),
        type: "processor",
        position: origin,
        data: { ...UNMARKED, name: p.name, kind: String(p.kind), step: undefined, level: levelOf(p), pinned: false },
      }),
    ),
    ...[...states].map(
      ([name, s]): StateNode => ({
        id: stateId(name),
        type: "state",
        position: origin,
        deletable: !PLATFORM_CLASSES.includes(s.cls),
        data: { ...UNMARKED, name, ...s, pinned: false },
      }),
    ),
  ];
  return { nodes: placeNodes(nodes, edges, layoutOf(draft), schedule, view), edges };
}

/** The checker's answer as the graph needs it: its diagnostics and schedule. */
export type CheckAnswer = Pick<Schemas["CheckResult"], "diagnostics" | "schedule">;

/** The nodes with what the checker said (errors and warnings per node, each processor's step),
 * and which one the side panel shows (`current`, a node id). */
export function withCheck(nodes: EditorNode[], check: CheckAnswer | null, current: string | null = null): EditorNode[] {
  const counts = diagnosticCounts(check?.diagnostics ?? []);
  const step = new Map((check?.schedule ?? []).map((entry, i) => [entry.processor, i + 1]));
  return nodes.map((n): EditorNode => {
    const marks = { ...(counts.get(n.id) ?? { errors: 0, warnings: 0 }), current: n.id === current };
    return n.type === "processor"
      ? { ...n, data: { ...n.data, ...marks, step: step.get(n.data.name) } }
      : { ...n, data: { ...n.data, ...marks } };
  });
}

/** What the drawing depends on besides code: a key that changes only when the structure does. */
export function structureKey(draft: ModelDocument): string {
  return JSON.stringify([
    listOf(draft.processors).map((p) => (isNamed(p) ? [p.name, p.kind, p.reads, p.writes] : null)),
    draft.states,
    draft.layout,
  ]);
}

/** What drawing a connection means: {read: [processor, state]} or {write: [processor, state]}, or
 * null. `stateClasses` maps a shown state's name to its class. */
export function connectionEdit(
  connection: Pick<Connection, "source" | "target">,
  stateClasses: Map<string, string>,
): ConnectionEdit | null {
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
