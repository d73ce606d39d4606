// Where the nodes of the graph stand: the draft's `layout` for the nodes it names, and for the
// others a place next to their neighbours, or, when nothing is placed yet, a layered layout:
// sensors left, then sensor filters, higher and elementary activations, targets, actuators right.
// A pure pass over nodes (as xyflow's Layouting example): nodes in, the same nodes placed out.
// With the visible area given, a node that has no stored place is put where the user looks.
import type { Node, Rect, XYPosition } from "@xyflow/react";
import { PROCESSOR_KINDS } from "./edits";

/** What placing needs of a node: a processor's kind, a state's class. */
export type Placeable = Node<{ name: string; kind?: string; cls?: string }>;
/** What placing needs of an edge. */
export interface Link {
  source: string;
  target: string;
}
type NodeKind = "processor" | "state";
type Positions = Record<string, XYPosition>;

const KIND_ORDER: readonly string[] = PROCESSOR_KINDS;
const COLUMN = 190; // px between layers
const ROW: Record<NodeKind, number> = { processor: 70, state: 44 };
export const SIZE: Record<NodeKind, { w: number; h: number }> = { processor: { w: 140, h: 48 }, state: { w: 120, h: 30 } };

const nodeKind = (type: string | undefined): NodeKind => (type === "processor" ? "processor" : "state");

const kindRank = (kind: string | undefined): number => {
  const i = kind === undefined ? -1 : KIND_ORDER.indexOf(kind);
  return i < 0 ? KIND_ORDER.length : i;
};

/**
 * `nodes` placed: joined by `edges`, given the draft's `layout` ({name: [x, y]}) and the
 * schedule's order of processors (names; the document's order where it is empty). With `view`
 * (the visible part of the drawing), a node without a stored place goes inside it.
 */
export function placeNodes<N extends Placeable>(
  nodes: N[],
  edges: Link[],
  layout: Record<string, unknown>,
  schedule: string[],
  view: Rect | null = null,
): N[] {
  const known: Positions = {};
  for (const n of nodes) {
    const at = layout[n.data.name];
    if (Array.isArray(at) && Number.isFinite(Number(at[0])) && Number.isFinite(Number(at[1]))) {
      known[n.id] = { x: Number(at[0]), y: Number(at[1]) };
    }
  }
  const layered = layeredLayout(nodes, edges, schedule);
  const positions = Object.keys(known).length ? besideNeighbours(nodes, edges, known, layered, view) : layered;
  return nodes.map((n) => ({ ...n, position: positions[n.id] ?? { x: 0, y: 0 } }));
}

interface Neighbours {
  into: (id: string) => string[];
  out: (id: string) => string[];
}

function neighbours(edges: Link[]): Neighbours {
  const into = new Map<string, string[]>();
  const out = new Map<string, string[]>();
  const push = (map: Map<string, string[]>, key: string, value: string) => {
    const list = map.get(key);
    if (list) list.push(value);
    else map.set(key, [value]);
  };
  for (const e of edges) {
    push(into, e.target, e.source);
    push(out, e.source, e.target);
  }
  return { into: (id) => into.get(id) ?? [], out: (id) => out.get(id) ?? [] };
}

const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / values.length;

/** Layers by kind and data dependency (reads against the schedule do not count), rows by barycentre. */
function layeredLayout(nodes: Placeable[], edges: Link[], schedule: string[]): Positions {
  const byId = new Map(nodes.map((n) => [n.id, n]));
  const { into, out } = neighbours(edges);
  const order = new Map(schedule.map((name, i) => [name, i]));
  const processors = nodes
    .map((n, i) => ({ n, i }))
    .filter(({ n }) => n.type === "processor")
    .sort(
      (a, b) =>
        kindRank(a.n.data.kind) - kindRank(b.n.data.kind) ||
        (order.get(a.n.data.name) ?? 1e9) - (order.get(b.n.data.name) ?? 1e9) ||
        a.i - b.i,
    )
    .map(({ n }) => n);
  const writer = new Map<string, string>();
  for (const p of processors) for (const s of out(p.id)) if (!writer.has(s)) writer.set(s, p.id);

  const rank = new Map<string, number>();
  for (const n of nodes) {
    if (n.type === "state" && n.data.cls !== "actuator" && !writer.has(n.id)) rank.set(n.id, 0);
  }
  let floor = 1;
  let group: number | null = null;
  let groupTop = 0;
  for (const p of processors) {
    if (kindRank(p.data.kind) !== group) {
      if (group !== null) floor = groupTop + 2;
      group = kindRank(p.data.kind);
    }
    let r = floor;
    for (const s of into(p.id)) {
      const before = rank.get(s);
      if (before !== undefined && byId.get(s)?.data.cls !== "actuator") r = Math.max(r, before + 1);
    }
    if (r % 2 === 0) r += 1; // processors on odd layers, their states on the even ones after
    rank.set(p.id, r);
    groupTop = Math.max(groupTop, r);
    for (const s of out(p.id)) if (writer.get(s) === p.id) rank.set(s, r + 1);
  }
  const last = Math.max(0, ...rank.values());
  for (const n of nodes) if (!rank.has(n.id)) rank.set(n.id, n.data.cls === "actuator" ? last + 2 : last + 1);

  const columns = new Map<number, Placeable[]>();
  for (const n of nodes) {
    const r = rank.get(n.id) ?? 0;
    const column = columns.get(r);
    if (column) column.push(n);
    else columns.set(r, [n]);
  }
  const row = new Map<string, number>();
  const positions: Positions = {};
  const heights: [Placeable[], number][] = [];
  for (const [r, column] of [...columns].sort(([a], [b]) => a - b)) {
    const centre = (n: Placeable) => {
      const rows = [...into(n.id), ...out(n.id)].flatMap((m) => row.get(m) ?? []);
      return rows.length ? mean(rows) : Infinity;
    };
    const sorted = column.map((n, i) => ({ n, i, c: centre(n) })).sort((a, b) => a.c - b.c || a.i - b.i);
    let y = 0;
    for (const { n } of sorted) {
      positions[n.id] = { x: r * COLUMN, y };
      row.set(n.id, y);
      y += ROW[nodeKind(n.type)];
    }
    heights.push([column, y]);
  }
  const tallest = Math.max(0, ...heights.map(([, h]) => h));
  for (const [column, h] of heights) for (const n of column) positions[n.id].y += (tallest - h) / 2;
  return positions;
}

/** The placed nodes stay; every other one goes beside its writer, before its readers, or below. */
function besideNeighbours(nodes: Placeable[], edges: Link[], known: Positions, layered: Positions, view: Rect | null): Positions {
  const { into, out } = neighbours(edges);
  const placed = new Map(Object.entries(known));
  const free = new Set(nodes.map((n) => n.id).filter((id) => !(id in known)));
  const at = (ids: string[]) => ids.flatMap((id) => placed.get(id) ?? []);
  // Actuators stand right of the states beside the rightmost placed processors.
  const right = Math.max(...Object.values(known).map((p) => p.x)) + 165 + 190;
  const actuators = new Set(nodes.filter((n) => n.data.cls === "actuator").map((n) => n.id));
  const bottom = () => Math.max(0, ...[...placed.values()].map((p) => p.y)) + 90;

  const guess = (n: Placeable): XYPosition | null => {
    if (n.type === "processor") {
      const reads = at(into(n.id));
      return reads.length ? { x: Math.max(...reads.map((p) => p.x)) + 170, y: mean(reads.map((p) => p.y)) } : null;
    }
    if (n.data.cls === "actuator") {
      const targets = at(into(n.id));
      const others = [...placed].filter(([id]) => actuators.has(id)).map(([, p]) => p.y);
      const below = others.length ? Math.max(...others) + 40 : mean(Object.values(known).map((p) => p.y));
      return { x: right, y: targets.length ? mean(targets.map((p) => p.y)) : below };
    }
    const writer = into(n.id).find((id) => placed.has(id));
    const writerAt = writer === undefined ? undefined : placed.get(writer);
    if (writer !== undefined && writerAt) {
      const mine = out(writer);
      const k = mine.indexOf(n.id);
      return { x: writerAt.x + 165, y: writerAt.y + 9 + (k - (mine.length - 1) / 2) * 40 };
    }
    const readers = at(out(n.id));
    if (readers.length && !into(n.id).length) {
      return { x: Math.min(...readers.map((p) => p.x)) - 150, y: mean(readers.map((p) => p.y)) + 9 };
    }
    return null;
  };

  // Actuators last: they go right of everything, beside the targets bound to them.
  const order = nodes.filter((n) => free.has(n.id));
  const lateness = (n: Placeable) => (n.data.cls !== "actuator" ? 0 : into(n.id).length ? 1 : 2); // undriven ones below
  order.sort((a, b) => lateness(a) - lateness(b));
  for (let pass = 0; pass < 3 && free.size; pass++) {
    for (const n of order) {
      if (!free.has(n.id) || (n.data.cls === "actuator" && pass < 1)) continue;
      const spot = guess(n);
      if (spot) {
        placed.set(n.id, view ? inView(spot, nodeKind(n.type), placed, nodes, view) : unoccupied(spot, nodeKind(n.type), placed, nodes));
        free.delete(n.id);
      }
    }
  }
  const base = bottom();
  for (const n of order) {
    if (!free.has(n.id)) continue;
    const p = layered[n.id] ?? { x: 0, y: 0 };
    const spot = { x: p.x, y: base + p.y };
    placed.set(n.id, view ? inView(spot, nodeKind(n.type), placed, nodes, view) : unoccupied(spot, nodeKind(n.type), placed, nodes));
  }
  return Object.fromEntries(placed);
}

/** The node placed at `spot` whose box a node of `kind` there would touch, or undefined. */
function hitAt(spot: XYPosition, kind: NodeKind, placed: Map<string, XYPosition>, kinds: Map<string, NodeKind>) {
  const me = SIZE[kind];
  return [...placed].find(([id, p]) => {
    const other = SIZE[kinds.get(id) ?? "state"];
    return spot.x < p.x + other.w + 6 && p.x < spot.x + me.w + 6 && spot.y < p.y + other.h + 6 && p.y < spot.y + me.h + 6;
  });
}

const kindsOf = (nodes: Placeable[]) => new Map(nodes.map((n) => [n.id, nodeKind(n.type)]));

/** `spot`, moved down until a node of `kind` there overlaps none placed before. */
function unoccupied(spot: XYPosition, kind: NodeKind, placed: Map<string, XYPosition>, nodes: Placeable[]): XYPosition {
  const kinds = kindsOf(nodes);
  let y = spot.y;
  for (let tries = 0; tries < 200; tries++) {
    const hit = hitAt({ x: spot.x, y }, kind, placed, kinds);
    if (!hit) break;
    const [id, p] = hit;
    y = p.y + SIZE[kinds.get(id) ?? "state"].h + 8;
  }
  return { x: spot.x, y };
}

const MARGIN = 16; // px kept free inside the edges of the view
const OPEN_PART = 0.7; // of the view's height: its bottom has the legend and the minimap over it

/**
 * `spot` when it lies in the open part of `view` (the top 70 %), else that part's middle; moved
 * to the first free place there: down the column, then in the next columns to the right. When
 * the view is full, the spot it started from.
 */
function inView(spot: XYPosition, kind: NodeKind, placed: Map<string, XYPosition>, nodes: Placeable[], view: Rect): XYPosition {
  const kinds = kindsOf(nodes);
  const me = SIZE[kind];
  const left = view.x + MARGIN;
  const top = view.y + MARGIN;
  const right = Math.max(left, view.x + view.width - MARGIN - me.w);
  const bottom = Math.max(top, view.y + view.height * OPEN_PART - me.h);
  const inside = spot.x >= left && spot.x <= right && spot.y >= top && spot.y <= bottom;
  const start = inside ? spot : { x: Math.round((left + right) / 2), y: Math.round((top + bottom) / 2) };
  for (let x = start.x, y = start.y; x <= right; ) {
    const hit = hitAt({ x, y }, kind, placed, kinds);
    if (!hit) return { x, y };
    const [id, p] = hit;
    y = p.y + SIZE[kinds.get(id) ?? "state"].h + 8;
    if (y > bottom) {
      x += me.w + 24;
      y = top;
    }
  }
  return start;
}
