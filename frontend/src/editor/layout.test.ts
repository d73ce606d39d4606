import { describe, expect, it } from "vitest";
import { placeNodes, SIZE, type Placeable } from "./layout";

const node = (id: string, type: "processor" | "state", data: Placeable["data"]): Placeable => ({
  id,
  type,
  position: { x: 0, y: 0 },
  data,
});

// ir -> bearing -> phi -> keep -> u_keep -> (drive) u
const nodes = [
  node("p:keep", "processor", { name: "keep", kind: "elementary_target" }),
  node("p:bearing", "processor", { name: "bearing", kind: "sensor_filter" }),
  node("s:ir", "state", { name: "ir", cls: "sensor" }),
  node("s:phi", "state", { name: "phi", cls: "sensor_var" }),
  node("s:u_keep", "state", { name: "u_keep", cls: "target" }),
  node("s:u", "state", { name: "u", cls: "actuator" }),
];
const edges = [
  { source: "s:ir", target: "p:bearing" },
  { source: "p:bearing", target: "s:phi" },
  { source: "s:phi", target: "p:keep" },
  { source: "p:keep", target: "s:u_keep" },
  { source: "s:u_keep", target: "s:u" },
];
const at = (placed: Placeable[]) => Object.fromEntries(placed.map((n) => [n.id, n.position]));

describe("placeNodes", () => {
  it("answers the same nodes placed, and leaves the ones it was given", () => {
    const placed = placeNodes(nodes, edges, {}, []);
    expect(placed.map((n) => n.id)).toEqual(nodes.map((n) => n.id));
    expect(placed.map((n) => n.data)).toEqual(nodes.map((n) => n.data));
    expect(nodes.every((n) => n.position.x === 0 && n.position.y === 0)).toBe(true);
  });

  it("lays out in layers when nothing is placed: sensors, filters, their states, targets, actuators", () => {
    const p = at(placeNodes(nodes, edges, {}, []));
    // one node per layer, 190 px apart; a state (44 px a row) centred on a processor's row (70 px)
    expect(p).toEqual({
      "s:ir": { x: 0, y: 13 },
      "p:bearing": { x: 190, y: 0 },
      "s:phi": { x: 380, y: 13 },
      "p:keep": { x: 570, y: 0 },
      "s:u_keep": { x: 760, y: 13 },
      "s:u": { x: 1140, y: 13 },
    });
  });

  it("stacks a layer's nodes and centres the shorter layers", () => {
    const two = [
      node("s:a", "state", { name: "a", cls: "sensor" }),
      node("s:b", "state", { name: "b", cls: "sensor" }),
      node("p:f", "processor", { name: "f", kind: "sensor_filter" }),
    ];
    const p = at(placeNodes(two, [{ source: "s:a", target: "p:f" }, { source: "s:b", target: "p:f" }], {}, []));
    expect(p["s:a"]).toEqual({ x: 0, y: 0 });
    expect(p["s:b"]).toEqual({ x: 0, y: 44 });
    expect(p["p:f"]).toEqual({ x: 190, y: (88 - 70) / 2 });
  });

  it("layers processors of one kind in the schedule's order", () => {
    // a reads x, which b writes: in the schedule's order (b, a) a stands after x
    const pair = [
      node("p:a", "processor", { name: "a", kind: "sensor_filter" }),
      node("p:b", "processor", { name: "b", kind: "sensor_filter" }),
      node("s:x", "state", { name: "x", cls: "sensor_var" }),
    ];
    const links = [
      { source: "s:x", target: "p:a" },
      { source: "p:b", target: "s:x" },
    ];
    const bySchedule = at(placeNodes(pair, links, {}, ["b", "a"]));
    expect([bySchedule["p:b"].x, bySchedule["s:x"].x, bySchedule["p:a"].x]).toEqual([190, 380, 570]);
    const byDocument = at(placeNodes(pair, links, {}, [])); // a first: x has no layer yet
    expect([byDocument["p:a"].x, byDocument["p:b"].x]).toEqual([190, 190]);
  });

  it("keeps stored places and puts the others beside their neighbours", () => {
    const p = at(placeNodes(nodes, edges, { bearing: [100, 50], keep: [500, 50], junk: "x" }, []));
    expect(p["p:bearing"]).toEqual({ x: 100, y: 50 });
    expect(p["p:keep"]).toEqual({ x: 500, y: 50 });
    expect(p["s:phi"]).toEqual({ x: 265, y: 59 }); // right of its writer
    expect(p["s:u_keep"]).toEqual({ x: 665, y: 59 });
    expect(p["s:ir"]).toEqual({ x: -50, y: 59 }); // left of its reader
    expect(p["s:u"]).toEqual({ x: 855, y: 59 }); // right of everything, beside its target
  });

  it("moves a new node down until it overlaps none placed", () => {
    const crowded = [
      node("p:a", "processor", { name: "a", kind: "sensor_filter" }),
      node("s:x", "state", { name: "x", cls: "sensor_var" }),
      node("s:y", "state", { name: "y", cls: "sensor_var" }),
    ];
    const links = [
      { source: "p:a", target: "s:x" },
      { source: "p:a", target: "s:y" },
    ];
    const p = at(placeNodes(crowded, links, { a: [0, 0], x: [165, 0] }, []));
    expect(p["s:x"]).toEqual({ x: 165, y: 0 });
    // beside its writer it would be at y = 0 + 9 + 0.5 * 40 = 29, on top of x: it goes below it
    expect(p["s:y"]).toEqual({ x: 165, y: SIZE.state.h + 8 });
  });

  it("puts what has no placed neighbour below the drawing", () => {
    const lone = [node("p:a", "processor", { name: "a", kind: "sensor_filter" }), node("p:b", "processor", { name: "b" })];
    const p = at(placeNodes(lone, [], { a: [0, 0] }, []));
    expect(p["p:b"].y).toBeGreaterThanOrEqual(90);
  });

  it("puts a node without a stored place inside the visible area", () => {
    const view = { x: 2000, y: 1000, width: 600, height: 400 };
    const lone = [node("p:a", "processor", { name: "a", kind: "sensor_filter" }), node("p:new", "processor", { name: "new" })];
    const p = at(placeNodes(lone, [], { a: [0, 0] }, [], view))["p:new"];
    expect(p.x).toBeGreaterThanOrEqual(view.x);
    expect(p.y).toBeGreaterThanOrEqual(view.y);
    expect(p.x + SIZE.processor.w).toBeLessThanOrEqual(view.x + view.width);
    expect(p.y + SIZE.processor.h).toBeLessThanOrEqual(view.y + 0.7 * view.height); // clear of the minimap
    // without a view it goes below the drawing, wherever that is
    expect(at(placeNodes(lone, [], { a: [0, 0] }, []))["p:new"].y).toBeGreaterThanOrEqual(90);
  });

  it("keeps a new node beside its neighbour when that is in view, and clear of what is there", () => {
    const view = { x: -100, y: -100, width: 1200, height: 800 };
    const p = at(placeNodes(nodes, edges, { bearing: [100, 50], keep: [500, 50] }, [], view));
    expect(p["s:phi"]).toEqual({ x: 265, y: 59 }); // as without a view: right of its writer
    const crowded = [
      node("p:a", "processor", { name: "a", kind: "sensor_filter" }),
      node("p:b", "processor", { name: "b", kind: "sensor_filter" }),
      node("p:c", "processor", { name: "c", kind: "sensor_filter" }),
    ];
    const small = { x: 0, y: 0, width: 700, height: 160 }; // room for one row of processors
    const q = at(placeNodes(crowded, [], { a: [16, 16] }, [], small));
    // one goes down the column until the view's bottom, then into the next column
    expect(q["p:b"].x).toBeGreaterThan(16 + SIZE.processor.w);
    expect(q["p:c"].x).toBeGreaterThanOrEqual(q["p:b"].x + SIZE.processor.w);
    expect([q["p:b"].y, q["p:c"].y].every((y) => y >= 16 && y + SIZE.processor.h <= 0.7 * 160)).toBe(true);
  });
});
