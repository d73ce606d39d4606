// Auto-layout on demand: ELK's layered algorithm, left to right, with the Dual Dynamics stages as
// partitions that ELK keeps in order: sensors, sensor filters, higher levels (the highest first),
// activation dynamics, target dynamics, actuators. A state goes with the processor that writes it.
// ELK runs on the page's thread and is slow on big graphs (seconds at 270 nodes, minutes at 800),
// so past ELK_MAX_NODES the quick layered pass of layout.ts places them instead (the same stages,
// without ELK's crossing reduction).
import type { ElkNode } from "elkjs/lib/elk.bundled.js";
import type { XYPosition } from "@xyflow/react";
import { placeNodes, SIZE, type Placeable } from "./layout";

/** What auto-layout needs of a node: its kind or class, a higher activation's level, its size. */
export type Layable = Placeable & { data: { level?: number } };
/** What auto-layout needs of an edge; team reads (`mates.NAME`) do not order the stages. */
export interface LayoutLink {
  source: string;
  target: string;
  team?: boolean;
}


/** ELK, loaded on the first auto-layout: it is 1.5 MB of the bundle that opening a page never needs. */
let loaded: Promise<{ layout: (graph: ElkNode) => Promise<ElkNode> }> | null = null;
const elk = () => (loaded ??= import("elkjs/lib/elk.bundled.js").then(({ default: ELK }) => new ELK()));

/** The most nodes ELK lays out; a bigger graph gets the quick layered pass. */
export const ELK_MAX_NODES = 300;

// Fixed options (a fixed seed), so that a model lays out the same way every time; one sweep of
// crossing reduction (thoroughness 1) and polyline routing (the edges' routes are not used) keep
// it quick.
const OPTIONS = {
  "elk.algorithm": "layered",
  "elk.direction": "RIGHT",
  "elk.partitioning.activate": "true",
  "elk.randomSeed": "1",
  "elk.layered.thoroughness": "1",
  "elk.edgeRouting": "POLYLINE",
  "elk.layered.spacing.nodeNodeBetweenLayers": "50",
  "elk.spacing.nodeNode": "14",
  "elk.separateConnectedComponents": "false",
};

const isTeam = (e: LayoutLink) => e.team === true;

/**
 * Each node's stage (ELK partition) by id: 0 the sensors and unknown names, 1 the sensor filters
 * and their states, then one stage per level of the higher activations (highest first), the
 * activation dynamics, the target dynamics, other kinds, and the actuators last. A state written
 * by a processor shares its writer's stage; one nobody writes goes by its class.
 */
export function stagesOf(nodes: Layable[], edges: LayoutLink[]): Map<string, number> {
  const levels = [...new Set(nodes.filter((n) => n.data.kind === "higher_activation").map((n) => n.data.level ?? 1))];
  levels.sort((a, b) => b - a);
  const higher = (level: number) => 2 + levels.indexOf(level);
  const activation = 2 + levels.length;
  const processorStage = (n: Layable): number => {
    switch (n.data.kind) {
      case "sensor_filter":
        return 1;
      case "higher_activation":
        return higher(n.data.level ?? 1);
      case "elementary_activation":
        return activation;
      case "elementary_target":
        return activation + 1;
      default:
        return activation + 2;
    }
  };
  const byClass: Record<string, number | undefined> = {
    sensor: 0,
    sensor_var: 1,
    activation,
    target: activation + 1,
    actuator: activation + 3,
  };
  const stages = new Map<string, number>();
  for (const n of nodes) if (n.type === "processor") stages.set(n.id, processorStage(n));
  for (const e of edges) {
    const writer = stages.get(e.source);
    if (writer !== undefined && !isTeam(e) && !stages.has(e.target)) stages.set(e.target, writer);
  }
  for (const n of nodes) {
    const cls = n.data.cls ?? "";
    if (cls === "sensor" || cls === "actuator" || !stages.has(n.id)) stages.set(n.id, byClass[cls] ?? 0);
  }
  return stages;
}

const sizeOf = (n: Layable) => {
  const fallback = SIZE[n.type === "processor" ? "processor" : "state"];
  return { width: n.measured?.width ?? fallback.w, height: n.measured?.height ?? fallback.h };
};

const overlaps = (a: XYPosition & { w: number; h: number }, b: XYPosition & { w: number; h: number }) =>
  a.x < b.x + b.w + 6 && b.x < a.x + a.w + 6 && a.y < b.y + b.h + 6 && b.y < a.y + a.h + 6;

/** Every node's place by ELK, or by layout.ts's layered pass past ELK_MAX_NODES. */
async function laidOut(nodes: Layable[], edges: LayoutLink[]): Promise<Map<string, XYPosition>> {
  if (nodes.length > ELK_MAX_NODES) {
    const placed = placeNodes(nodes, edges.filter((e) => !isTeam(e)), {}, []);
    return new Map(placed.map((n) => [n.id, n.position]));
  }
  const stages = stagesOf(nodes, edges);
  const ids = new Set(nodes.map((n) => n.id));
  const graph: ElkNode = {
    id: "root",
    layoutOptions: OPTIONS,
    children: nodes.map((n) => ({
      id: n.id,
      ...sizeOf(n),
      layoutOptions: { "elk.partitioning.partition": String(stages.get(n.id) ?? 0) },
    })),
    edges: edges
      .filter((e) => !isTeam(e) && ids.has(e.source) && ids.has(e.target) && e.source !== e.target)
      .map((e, i) => ({ id: `e${i}`, sources: [e.source], targets: [e.target] })),
  };
  const laid = await (await elk()).layout(graph);
  return new Map((laid.children ?? []).map((child) => [child.id, { x: Math.round(child.x ?? 0), y: Math.round(child.y ?? 0) }]));
}

/**
 * New places (id -> position) for every node not in `pinned` (ids), laid out in stages (see
 * `stagesOf`). Pinned nodes stay where they are, and a laid-out node that would overlap one
 * moves down until it does not.
 */
export async function autoLayout(nodes: Layable[], edges: LayoutLink[], pinned: Set<string>): Promise<Record<string, XYPosition>> {
  const laid = await laidOut(nodes, edges);
  const fixed = nodes.filter((n) => pinned.has(n.id)).map((n) => ({ ...n.position, w: sizeOf(n).width, h: sizeOf(n).height }));
  const places: Record<string, XYPosition> = {};
  const byId = new Map(nodes.map((n) => [n.id, n]));
  for (const [id, at] of laid) {
    const n = byId.get(id);
    if (!n || pinned.has(n.id)) continue;
    const box = { ...at, w: sizeOf(n).width, h: sizeOf(n).height };
    for (let hit = fixed.find((f) => overlaps(box, f)); hit; hit = fixed.find((f) => overlaps(box, f))) {
      box.y = hit.y + hit.h + 8;
    }
    places[n.id] = { x: box.x, y: box.y };
  }
  return places;
}
