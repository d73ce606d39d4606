// Where the nodes of the graph stand: the draft's `layout` for the nodes it names, and for the
// others a place next to their neighbours, or, when nothing is placed yet, a layered layout:
// sensors left, then sensor filters, higher and elementary activations, targets, actuators right.

const KIND_ORDER = ["sensor_filter", "higher_activation", "elementary_activation", "elementary_target"];
const COLUMN = 190; // px between layers
const ROW = { processor: 70, state: 44 };
export const SIZE = { processor: { w: 140, h: 48 }, state: { w: 120, h: 30 } };

const kindRank = (kind) => {
  const i = KIND_ORDER.indexOf(kind);
  return i < 0 ? KIND_ORDER.length : i;
};

/**
 * Positions {id: {x, y}} for `nodes` ([{id, type, name, kind | cls}]) joined by `edges`
 * ([{source, target}]), given the draft's `layout` ({name: [x, y]}) and the schedule's order
 * of processors (names; the document's order where it is empty).
 */
export function placeNodes(nodes, edges, layout, schedule) {
  const known = {};
  for (const n of nodes) {
    const at = layout && layout[n.name];
    if (Array.isArray(at) && Number.isFinite(Number(at[0])) && Number.isFinite(Number(at[1]))) {
      known[n.id] = { x: Number(at[0]), y: Number(at[1]) };
    }
  }
  const layered = layeredLayout(nodes, edges, schedule);
  if (!Object.keys(known).length) return layered;
  return besideNeighbours(nodes, edges, known, layered);
}

function neighbours(edges) {
  const into = new Map();
  const out = new Map();
  for (const e of edges) {
    if (!into.has(e.target)) into.set(e.target, []);
    if (!out.has(e.source)) out.set(e.source, []);
    into.get(e.target).push(e.source);
    out.get(e.source).push(e.target);
  }
  return { into: (id) => into.get(id) || [], out: (id) => out.get(id) || [] };
}

/** Layers by kind and data dependency (reads against the schedule do not count), rows by barycentre. */
function layeredLayout(nodes, edges, schedule) {
  const byId = new Map(nodes.map((n) => [n.id, n]));
  const { into, out } = neighbours(edges);
  const order = new Map((schedule || []).map((name, i) => [name, i]));
  const processors = nodes
    .map((n, i) => ({ n, i }))
    .filter(({ n }) => n.type === "processor")
    .sort(
      (a, b) =>
        kindRank(a.n.kind) - kindRank(b.n.kind) ||
        (order.get(a.n.name) ?? 1e9) - (order.get(b.n.name) ?? 1e9) ||
        a.i - b.i,
    )
    .map(({ n }) => n);
  const writer = new Map();
  for (const p of processors) for (const s of out(p.id)) if (!writer.has(s)) writer.set(s, p.id);

  const rank = new Map();
  for (const n of nodes) {
    if (n.type === "state" && n.cls !== "actuator" && !writer.has(n.id)) rank.set(n.id, 0);
  }
  let floor = 1;
  let group = null;
  let groupTop = 0;
  for (const p of processors) {
    if (kindRank(p.kind) !== group) {
      if (group !== null) floor = groupTop + 2;
      group = kindRank(p.kind);
    }
    let r = floor;
    for (const s of into(p.id)) {
      if (rank.has(s) && byId.get(s)?.cls !== "actuator") r = Math.max(r, rank.get(s) + 1);
    }
    if (r % 2 === 0) r += 1; // processors on odd layers, their states on the even ones after
    rank.set(p.id, r);
    groupTop = Math.max(groupTop, r);
    for (const s of out(p.id)) if (writer.get(s) === p.id) rank.set(s, r + 1);
  }
  const last = Math.max(0, ...rank.values());
  for (const n of nodes) if (!rank.has(n.id)) rank.set(n.id, n.cls === "actuator" ? last + 2 : last + 1);

  const columns = new Map();
  for (const n of nodes) {
    const r = rank.get(n.id);
    if (!columns.has(r)) columns.set(r, []);
    columns.get(r).push(n);
  }
  const row = new Map();
  const positions = {};
  const heights = [];
  for (const r of [...columns.keys()].sort((a, b) => a - b)) {
    const column = columns.get(r);
    const centre = (n) => {
      const rows = [...into(n.id), ...out(n.id)].filter((m) => row.has(m)).map((m) => row.get(m));
      return rows.length ? rows.reduce((a, b) => a + b, 0) / rows.length : Infinity;
    };
    const sorted = column.map((n, i) => ({ n, i, c: centre(n) })).sort((a, b) => a.c - b.c || a.i - b.i);
    let y = 0;
    for (const { n } of sorted) {
      positions[n.id] = { x: r * COLUMN, y };
      row.set(n.id, y);
      y += ROW[n.type] || ROW.state;
    }
    heights.push([r, y]);
  }
  const tallest = Math.max(0, ...heights.map(([, h]) => h));
  for (const [r, h] of heights) for (const n of columns.get(r)) positions[n.id].y += (tallest - h) / 2;
  return positions;
}

/** The placed nodes stay; every other one goes beside its writer, before its readers, or below. */
function besideNeighbours(nodes, edges, known, layered) {
  const { into, out } = neighbours(edges);
  const placed = { ...known };
  const free = new Set(nodes.map((n) => n.id).filter((id) => !(id in known)));
  const mean = (values) => values.reduce((a, b) => a + b, 0) / values.length;
  const at = (ids) => ids.filter((id) => id in placed).map((id) => placed[id]);
  // Actuators stand right of the states beside the rightmost placed processors.
  const right = Math.max(...Object.values(known).map((p) => p.x)) + 165 + 190;
  const actuators = new Set(nodes.filter((n) => n.cls === "actuator").map((n) => n.id));
  const bottom = () => Math.max(0, ...Object.values(placed).map((p) => p.y)) + 90;

  const guess = (n) => {
    if (n.type === "processor") {
      const reads = at(into(n.id));
      return reads.length
        ? { x: Math.max(...reads.map((p) => p.x)) + 170, y: mean(reads.map((p) => p.y)) }
        : null;
    }
    if (n.cls === "actuator") {
      const targets = at(into(n.id));
      const others = Object.entries(placed).filter(([id]) => actuators.has(id)).map(([, p]) => p.y);
      const below = others.length ? Math.max(...others) + 40 : mean(Object.values(known).map((p) => p.y));
      return { x: right, y: targets.length ? mean(targets.map((p) => p.y)) : below };
    }
    const writers = into(n.id).filter((id) => id in placed);
    if (writers.length) {
      const w = writers[0];
      const mine = out(w);
      const k = mine.indexOf(n.id);
      return { x: placed[w].x + 165, y: placed[w].y + 9 + (k - (mine.length - 1) / 2) * 40 };
    }
    const readers = at(out(n.id));
    if (readers.length && !into(n.id).length) {
      return { x: Math.min(...readers.map((p) => p.x)) - 150, y: mean(readers.map((p) => p.y)) + 9 };
    }
    return null;
  };

  // Actuators last: they go right of everything, beside the targets bound to them.
  const order = [...free].map((id) => nodes.find((n) => n.id === id));
  const lateness = (n) => (n.cls !== "actuator" ? 0 : into(n.id).length ? 1 : 2); // undriven ones below
  order.sort((a, b) => lateness(a) - lateness(b));
  for (let pass = 0; pass < 3 && free.size; pass++) {
    for (const n of order) {
      if (!free.has(n.id) || (n.cls === "actuator" && pass < 1)) continue;
      const spot = guess(n);
      if (spot) {
        placed[n.id] = unoccupied(spot, n.type, placed, nodes);
        free.delete(n.id);
      }
    }
  }
  const base = bottom();
  for (const n of order) {
    if (!free.has(n.id)) continue;
    const p = layered[n.id] || { x: 0, y: 0 };
    placed[n.id] = unoccupied({ x: p.x, y: base + p.y }, n.type, placed, nodes);
  }
  return placed;
}

/** `spot`, moved down until a node of `type` there overlaps none placed before. */
function unoccupied(spot, type, placed, nodes) {
  const types = new Map(nodes.map((n) => [n.id, n.type]));
  const me = SIZE[type] || SIZE.state;
  const y = { value: spot.y };
  for (let tries = 0; tries < 200; tries++) {
    const hit = Object.entries(placed).find(([id, p]) => {
      const other = SIZE[types.get(id)] || SIZE.state;
      return spot.x < p.x + other.w + 6 && p.x < spot.x + me.w + 6 && y.value < p.y + other.h + 6 && p.y < y.value + me.h + 6;
    });
    if (!hit) break;
    const [id, p] = hit;
    y.value = p.y + (SIZE[types.get(id)] || SIZE.state).h + 8;
  }
  return { x: spot.x, y: y.value };
}
