import { describe, expect, it } from "vitest";
import type { ModelDocument, PlatformDocument } from "./document";
import { connectionEdit, draftToFlow, structureKey, withCheck, type EditorNode } from "./graph";

const platform: PlatformDocument = {
  sensors: [
    { name: "ir", unit: "m", type: "float[8]" },
    { name: "laser", unit: "m" },
  ],
  actuators: [{ name: "u", unit: "m/s" }, { name: "kick" }],
};
const draft: ModelDocument = {
  states: [
    { name: "phi", class: "sensor_var", unit: "rad" },
    { name: "u_keep", class: "target", actuator: "u", public: true },
  ],
  processors: [
    { name: "bearing", kind: "sensor_filter", reads: ["ir"], writes: ["phi"] },
    { name: "keep", kind: "elementary_target", reads: ["phi", "mates.phi", "ghost"], writes: ["u_keep"] },
    7,
  ],
  layout: { bearing: [10, 20] },
};

const byId = (nodes: EditorNode[]) => new Map(nodes.map((n) => [n.id, n]));
const stateData = (node: EditorNode | undefined) => (node?.type === "state" ? node.data : undefined);

describe("draftToFlow", () => {
  it("has a node per processor and per shown state", () => {
    const { nodes } = draftToFlow(draft, platform, []);
    expect(nodes.map((n) => n.id)).toEqual(["p:bearing", "p:keep", "s:ir", "s:phi", "s:u_keep", "s:u", "s:kick", "s:ghost"]);
    const n = byId(nodes);
    expect(n.get("p:keep")?.data).toEqual({
      name: "keep",
      kind: "elementary_target",
      step: undefined,
      level: undefined,
      pinned: false,
      errors: 0,
      warnings: 0,
      current: false,
    });
    expect(stateData(n.get("s:ir"))).toMatchObject({ cls: "sensor", unit: "m", type: "float[8]", public: false });
    expect(stateData(n.get("s:u_keep"))).toMatchObject({ cls: "target", actuator: "u", public: true });
    expect(stateData(n.get("s:ghost"))?.cls).toBe("unknown");
    expect(n.get("s:phi")?.deletable).toBe(true);
    expect(n.get("s:ir")?.deletable).toBe(false);
    expect(n.get("s:ghost")?.deletable).toBe(false);
    expect(n.get("p:bearing")?.position).toEqual({ x: 10, y: 20 });
  });

  it("shows every sensor when asked", () => {
    const { nodes } = draftToFlow(draft, platform, [], { allSensors: true });
    expect(nodes.some((n) => n.id === "s:laser")).toBe(true);
  });

  it("draws reads, writes and the drive of a target", () => {
    const { edges } = draftToFlow(draft, platform, []);
    const summary = edges.map((e) => [e.id, e.source, e.target, e.data?.kind, e.label, e.ariaLabel]);
    expect(summary).toEqual([
      ["read|bearing|ir", "s:ir", "p:bearing", "read", undefined, "bearing reads ir"],
      ["write|bearing|phi", "p:bearing", "s:phi", "write", undefined, "bearing writes phi"],
      ["read|keep|phi", "s:phi", "p:keep", "read", undefined, "keep reads phi"],
      ["read|keep|mates.phi", "s:phi", "p:keep", "read", "mates", "keep reads the team mates' phi"],
      ["read|keep|ghost", "s:ghost", "p:keep", "read", undefined, "keep reads ghost"],
      ["write|keep|u_keep", "p:keep", "s:u_keep", "write", undefined, "keep writes u_keep"],
      ["drive|u_keep|u", "s:u_keep", "s:u", "drive", undefined, undefined],
    ]);
    const drive = edges[edges.length - 1];
    expect([drive.deletable, drive.selectable]).toEqual([false, false]);
    expect(edges[3].data).toEqual({ kind: "read", processor: "keep", entry: "mates.phi", team: true });
    expect(edges[2].data).toMatchObject({ entry: "phi", team: false });
  });

  it("draws a team read as an edge from the public state, once beside the plain read", () => {
    const team: ModelDocument = {
      states: [{ name: "ball_distance", class: "sensor_var", public: true }],
      processors: [
        { name: "dist", kind: "sensor_filter", reads: ["ball_dist"], writes: ["ball_distance"] },
        { name: "striker", kind: "higher_activation", level: 2, reads: ["ball_distance", "mates.ball_distance"], writes: [] },
      ],
    };
    const { nodes, edges } = draftToFlow(team, { sensors: [{ name: "ball_dist" }] }, []);
    const teamEdges = edges.filter((e) => e.data?.kind === "read" && e.data.team);
    expect(teamEdges.map((e) => [e.source, e.target, e.label])).toEqual([["s:ball_distance", "p:striker", "mates"]]);
    expect(nodes.filter((n) => n.id === "s:ball_distance")).toHaveLength(1); // no node of its own
  });

  it("gives a higher activation its level, and no other kind one", () => {
    const levelled: ModelDocument = {
      processors: [
        { name: "top", kind: "higher_activation", level: 2 },
        { name: "bad", kind: "higher_activation", level: -3 },
        { name: "act", kind: "elementary_activation", level: 4 },
      ],
    };
    const levels = draftToFlow(levelled, null, []).nodes.map((n) => (n.type === "processor" ? n.data.level : null));
    expect(levels).toEqual([2, undefined, undefined]);
  });

  it("draws a broken document without failing", () => {
    const broken = { states: "none", processors: [{ name: "p", kind: "weird", reads: ["nosuch", "ir"], code: 5 }, 7], layout: "here" };
    const { nodes, edges } = draftToFlow(broken, platform, []);
    expect(nodes.map((n) => n.id)).toEqual(["p:p", "s:ir", "s:u", "s:kick", "s:nosuch"]);
    expect(edges).toHaveLength(2);
  });
});

describe("withCheck", () => {
  it("counts errors and warnings per node, numbers the schedule and marks the current node", () => {
    const { nodes } = draftToFlow(draft, platform, []);
    const checked = byId(
      withCheck(
        nodes,
        {
          diagnostics: [
            { code: "E100", message: "", severity: "error", processor: "keep" },
            { code: "W1", message: "", severity: "warning", processor: "keep" },
            { code: "W2", message: "", severity: "warning", state: "phi" },
            { code: "I1", message: "", severity: "info", state: "phi" },
            { code: "E2", message: "", severity: "error" },
          ],
          schedule: [
            { processor: "bearing", kind: "sensor_filter" },
            { processor: "keep", kind: "elementary_target" },
          ],
        },
        "s:phi",
      ),
    );
    expect(checked.get("p:keep")?.data).toMatchObject({ errors: 1, warnings: 1, step: 2, current: false });
    expect(checked.get("p:bearing")?.data).toMatchObject({ errors: 0, warnings: 0, step: 1 });
    expect(checked.get("s:phi")?.data).toMatchObject({ errors: 0, warnings: 1, current: true });
    expect(withCheck(nodes, null).every((n) => n.data.errors === 0 && !n.data.current)).toBe(true);
  });
});

describe("structureKey", () => {
  it("changes with the structure, not with code", () => {
    const before = structureKey(draft);
    const coded = { ...draft, processors: [{ name: "bearing", kind: "sensor_filter", reads: ["ir"], writes: ["phi"], code: "x" }, ...(draft.processors as unknown[]).slice(1)] };
    expect(structureKey(coded)).toBe(before);
    expect(structureKey({ ...draft, layout: {} })).not.toBe(before);
  });
});

describe("connectionEdit", () => {
  const classes = new Map([
    ["phi", "sensor_var"],
    ["ir", "sensor"],
    ["u", "actuator"],
  ]);
  it("reads a state into a processor, writes a processor's output to a state", () => {
    expect(connectionEdit({ source: "s:phi", target: "p:keep" }, classes)).toEqual({ read: ["keep", "phi"] });
    expect(connectionEdit({ source: "p:keep", target: "s:phi" }, classes)).toEqual({ write: ["keep", "phi"] });
  });
  it("refuses writes of sensors and actuators, and joins of two of a kind", () => {
    expect(connectionEdit({ source: "p:keep", target: "s:ir" }, classes)).toBeNull();
    expect(connectionEdit({ source: "p:keep", target: "s:u" }, classes)).toBeNull();
    expect(connectionEdit({ source: "p:a", target: "p:b" }, classes)).toBeNull();
    expect(connectionEdit({ source: "s:a", target: "s:b" }, classes)).toBeNull();
  });
});
