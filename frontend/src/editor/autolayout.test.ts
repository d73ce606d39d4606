import { describe, expect, it } from "vitest";
import { autoLayout, ELK_MAX_NODES, stagesOf, type Layable } from "./autolayout";

const node = (id: string, type: "processor" | "state", data: Layable["data"]): Layable => ({
  id,
  type,
  position: { x: 0, y: 0 },
  data,
});

// ir -> bearing -> phi -> (top, L2) -> f_mid -> (mid, L1) -> f_keep -> keep_act -> a_keep
// phi -> keep -> u_keep -> (drive) u; keep also reads mates.phi
const nodes = [
  node("p:keep", "processor", { name: "keep", kind: "elementary_target" }),
  node("p:keep_act", "processor", { name: "keep_act", kind: "elementary_activation" }),
  node("p:mid", "processor", { name: "mid", kind: "higher_activation", level: 1 }),
  node("p:top", "processor", { name: "top", kind: "higher_activation", level: 2 }),
  node("p:bearing", "processor", { name: "bearing", kind: "sensor_filter" }),
  node("s:u", "state", { name: "u", cls: "actuator" }),
  node("s:u_keep", "state", { name: "u_keep", cls: "target" }),
  node("s:a_keep", "state", { name: "a_keep", cls: "activation" }),
  node("s:f_keep", "state", { name: "f_keep", cls: "activation" }),
  node("s:f_mid", "state", { name: "f_mid", cls: "activation" }),
  node("s:phi", "state", { name: "phi", cls: "sensor_var" }),
  node("s:ir", "state", { name: "ir", cls: "sensor" }),
];
const edges = [
  { source: "s:ir", target: "p:bearing" },
  { source: "p:bearing", target: "s:phi" },
  { source: "s:phi", target: "p:top" },
  { source: "p:top", target: "s:f_mid" },
  { source: "s:f_mid", target: "p:mid" },
  { source: "p:mid", target: "s:f_keep" },
  { source: "s:f_keep", target: "p:keep_act" },
  { source: "p:keep_act", target: "s:a_keep" },
  { source: "s:phi", target: "p:keep" },
  { source: "s:phi", target: "p:keep", team: true },
  { source: "p:keep", target: "s:u_keep" },
  { source: "s:u_keep", target: "s:u" },
];

const STAGE_ORDER = [
  ["s:ir"],
  ["p:bearing", "s:phi"],
  ["p:top", "s:f_mid"],
  ["p:mid", "s:f_keep"],
  ["p:keep_act", "s:a_keep"],
  ["p:keep", "s:u_keep"],
  ["s:u"],
];

describe("stagesOf", () => {
  it("orders sensors, filters, higher levels from the highest, activations, targets, actuators", () => {
    const stages = stagesOf(nodes, edges);
    const byStage = [...new Set(stages.values())].sort((a, b) => a - b).map((s) => [...stages].filter(([, v]) => v === s).map(([id]) => id).sort());
    expect(byStage).toEqual(STAGE_ORDER.map((ids) => [...ids].sort()));
  });

  it("puts a state nobody writes by its class", () => {
    const alone = [node("s:x", "state", { name: "x", cls: "target" }), node("p:t", "processor", { name: "t", kind: "elementary_target" })];
    const stages = stagesOf(alone, []);
    expect(stages.get("s:x")).toBe(stages.get("p:t"));
  });
});

describe("autoLayout", () => {
  it("places each stage right of the one before", async () => {
    const places = await autoLayout(nodes, edges, new Set());
    expect(Object.keys(places).sort()).toEqual(nodes.map((n) => n.id).sort());
    for (let i = 1; i < STAGE_ORDER.length; i++) {
      const before = Math.max(...STAGE_ORDER[i - 1].map((id) => places[id].x));
      const after = Math.min(...STAGE_ORDER[i].map((id) => places[id].x));
      expect(after, `${STAGE_ORDER[i].join()} after ${STAGE_ORDER[i - 1].join()}`).toBeGreaterThan(before);
    }
    // a processor's state stands right of it
    expect(places["s:phi"].x).toBeGreaterThan(places["p:bearing"].x);
  });

  it("is deterministic", async () => {
    const first = await autoLayout(nodes, edges, new Set());
    const second = await autoLayout([...nodes], [...edges], new Set());
    expect(second).toEqual(first);
  });

  it("leaves pinned nodes where they are and keeps the others off them", async () => {
    const free = await autoLayout(nodes, edges, new Set());
    const pinnedAt = { x: free["s:phi"].x, y: free["s:phi"].y };
    const moved = nodes.map((n) => (n.id === "p:bearing" ? { ...n, position: pinnedAt } : n));
    const places = await autoLayout(moved, edges, new Set(["p:bearing"]));
    expect(places["p:bearing"]).toBeUndefined();
    const phi = places["s:phi"];
    const apart = phi.y >= pinnedAt.y + 48 || phi.y + 30 <= pinnedAt.y || phi.x >= pinnedAt.x + 140 || phi.x + 120 <= pinnedAt.x;
    expect(apart).toBe(true);
  });

  it("lays out a graph too big for ELK with the quick layered pass, in the same stages", async () => {
    const big: Layable[] = [];
    const links = [];
    for (let i = 0; big.length <= ELK_MAX_NODES; i++) {
      big.push(node(`s:in${i}`, "state", { name: `in${i}`, cls: "sensor" }));
      big.push(node(`p:f${i}`, "processor", { name: `f${i}`, kind: "sensor_filter" }));
      big.push(node(`s:v${i}`, "state", { name: `v${i}`, cls: "sensor_var" }));
      big.push(node(`p:t${i}`, "processor", { name: `t${i}`, kind: "elementary_target" }));
      links.push({ source: `s:in${i}`, target: `p:f${i}` }, { source: `p:f${i}`, target: `s:v${i}` }, { source: `s:v${i}`, target: `p:t${i}` });
    }
    const started = performance.now();
    const places = await autoLayout(big, links, new Set());
    expect(performance.now() - started).toBeLessThan(1000);
    expect(Object.keys(places)).toHaveLength(big.length);
    const xs = (prefix: string) => big.filter((n) => n.id.startsWith(prefix)).map((n) => places[n.id].x);
    expect(Math.max(...xs("s:in"))).toBeLessThan(Math.min(...xs("p:f")));
    expect(Math.max(...xs("p:f"))).toBeLessThan(Math.min(...xs("p:t")));
  });
});
