import { describe, expect, it } from "vitest";
import type { ModelDocument } from "./document";
import {
  addProcessor,
  addRead,
  addState,
  addWrite,
  removeParameter,
  removeProcessor,
  removeRead,
  removeState,
  removeWrite,
  renameIdentifier,
  renameProcessor,
  renameState,
  setCode,
  setParameter,
  setPositions,
  setProcessorField,
  setStateFields,
  takenNames,
} from "./edits";

/** A small draft: a sensor filter writing `phi`, read by a target dynamics (also from the mates). */
function draft(): ModelDocument {
  return {
    dd: 1,
    name: "keeper",
    platform: "gmd-robot",
    parameters: { GAMMA: 0.5, H: 2 },
    states: [
      { name: "phi", class: "sensor_var", unit: "rad" },
      { name: "u_keep", class: "target", actuator: "u", public: true },
    ],
    processors: [
      { name: "bearing", kind: "sensor_filter", reads: ["ir"], writes: ["phi"], code: "phi = ir;" },
      {
        name: "keep",
        kind: "elementary_target",
        reads: ["phi", "mates.phi"],
        writes: ["u_keep"],
        code: "u_keep = phi + sum(mates.phi); // phi of all",
      },
    ],
    layout: { bearing: [10, 20], phi: [200, 20] },
  };
}

const processor = (d: ModelDocument, name: string) =>
  (d.processors as Record<string, unknown>[]).find((p) => p.name === name);
const state = (d: ModelDocument, name: string) => (d.states as Record<string, unknown>[]).find((s) => s.name === name);

describe("edits leave the draft they were given as it was", () => {
  it("returns new documents", () => {
    const before = draft();
    const frozen = JSON.stringify(before);
    const after = removeState(renameState(setCode(before, "keep", "x"), "phi", "theta"), "u_keep");
    expect(JSON.stringify(before)).toBe(frozen);
    expect(after).not.toBe(before);
  });
});

describe("processors", () => {
  it("setCode replaces one processor's code", () => {
    const next = setCode(draft(), "keep", "u_keep = 0.0;");
    expect(processor(next, "keep")?.code).toBe("u_keep = 0.0;");
    expect(processor(next, "bearing")?.code).toBe("phi = ir;");
  });

  it("setProcessorField sets a field and removes it with undefined", () => {
    const withDoc = setProcessorField(draft(), "keep", "doc", "keeps the goal");
    expect(processor(withDoc, "keep")?.doc).toBe("keeps the goal");
    const without = setProcessorField(withDoc, "keep", "doc", undefined);
    expect(processor(without, "keep")).not.toHaveProperty("doc");
    expect(Object.keys(processor(without, "keep") ?? {})).toEqual(["name", "kind", "reads", "writes", "code"]);
  });

  it("addRead and addWrite append once", () => {
    const once = addRead(draft(), "bearing", "theta");
    expect(processor(once, "bearing")?.reads).toEqual(["ir", "theta"]);
    expect(processor(addRead(once, "bearing", "theta"), "bearing")?.reads).toEqual(["ir", "theta"]);
    const written = addWrite(draft(), "bearing", "ball_seen");
    expect(processor(written, "bearing")?.writes).toEqual(["phi", "ball_seen"]);
    expect(processor(addWrite(written, "bearing", "phi"), "bearing")?.writes).toEqual(["phi", "ball_seen"]);
  });

  it("addRead gives a processor without reads its first", () => {
    const bare = { processors: [{ name: "p" }] };
    expect(addRead(bare, "p", "ir")).toEqual({ processors: [{ name: "p", reads: ["ir"] }] });
  });

  it("removeRead and removeWrite take out one entry", () => {
    expect(processor(removeRead(draft(), "keep", "mates.phi"), "keep")?.reads).toEqual(["phi"]);
    expect(processor(removeWrite(draft(), "keep", "u_keep"), "keep")?.writes).toEqual([]);
  });

  it("removeProcessor removes it and its layout position", () => {
    const next = removeProcessor(draft(), "bearing");
    expect((next.processors as unknown[]).length).toBe(1);
    expect(next.layout).toEqual({ phi: [200, 20] });
    const unplaced = removeProcessor(draft(), "keep");
    expect(unplaced.layout).toEqual({ bearing: [10, 20], phi: [200, 20] });
  });

  it("addProcessor gives a higher activation level 1 and an elementary one its own behavior", () => {
    const higher = addProcessor(draft(), "goalie", "higher_activation");
    expect(processor(higher, "goalie")).toEqual({ name: "goalie", kind: "higher_activation", reads: [], writes: [], code: "", level: 1 });
    const target = addProcessor(draft(), "kicker", "elementary_target", [10.4, 99.6]);
    expect(processor(target, "kicker")?.behavior).toBe("kicker");
    expect((target.layout as Record<string, unknown>).kicker).toEqual([10, 100]);
    const filter = addProcessor({}, "f", "sensor_filter");
    expect(filter).toEqual({ processors: [{ name: "f", kind: "sensor_filter", reads: [], writes: [], code: "" }] });
  });

  it("renameProcessor renames it and moves its layout position", () => {
    const next = renameProcessor(draft(), "bearing", "ball_bearing");
    expect(processor(next, "ball_bearing")?.code).toBe("phi = ir;");
    expect(processor(next, "bearing")).toBeUndefined();
    expect(next.layout).toEqual({ ball_bearing: [10, 20], phi: [200, 20] });
  });

  it("renameProcessor leaves the place of a state of the old name", () => {
    const d = { ...draft(), layout: { keep: [1, 2] }, states: [{ name: "keep", class: "activation" }] };
    expect(renameProcessor(d, "keep", "guard").layout).toEqual({ keep: [1, 2], guard: [1, 2] });
  });
});

describe("states", () => {
  it("removeState removes its declaration, reads (mates too), writes and place", () => {
    const next = removeState(draft(), "phi");
    expect(state(next, "phi")).toBeUndefined();
    expect(processor(next, "keep")?.reads).toEqual([]);
    expect(processor(next, "bearing")?.writes).toEqual([]);
    expect(next.layout).toEqual({ bearing: [10, 20] });
  });

  it("addState binds only a target to an actuator", () => {
    const target = addState(draft(), "u_kick", "target", "kick");
    expect(state(target, "u_kick")).toEqual({ name: "u_kick", class: "target", actuator: "kick" });
    const activation = addState(draft(), "a_kick", "activation", "kick", [5, 5]);
    expect(state(activation, "a_kick")).toEqual({ name: "a_kick", class: "activation" });
    expect((activation.layout as Record<string, unknown>).a_kick).toEqual([5, 5]);
  });

  it("setStateFields sets and removes fields, and only a target keeps its actuator", () => {
    const next = setStateFields(draft(), "u_keep", { unit: "m/s", public: undefined });
    expect(state(next, "u_keep")).toEqual({ name: "u_keep", class: "target", actuator: "u", unit: "m/s" });
    const activation = setStateFields(draft(), "u_keep", { class: "activation" });
    expect(state(activation, "u_keep")).toEqual({ name: "u_keep", class: "activation", public: true });
  });

  it("renameState renames the declaration, reads, writes, uses in code and the place", () => {
    const next = renameState(draft(), "phi", "theta");
    expect(state(next, "theta")).toEqual({ name: "theta", class: "sensor_var", unit: "rad" });
    expect(processor(next, "keep")?.reads).toEqual(["theta", "mates.theta"]);
    expect(processor(next, "bearing")?.writes).toEqual(["theta"]);
    expect(processor(next, "keep")?.code).toBe("u_keep = theta + sum(mates.theta); // phi of all");
    expect(next.layout).toEqual({ bearing: [10, 20], theta: [200, 20] });
  });

  it("renameState leaves the broken entries of a processor list alone (states that are no list become [])", () => {
    const broken = { states: "none", processors: [7, { name: "p", reads: "x", code: 5 }] };
    expect(renameState(broken, "x", "y")).toEqual({ ...broken, states: [] });
  });
});

describe("renameIdentifier", () => {
  it("renames whole identifiers only", () => {
    expect(renameIdentifier("a' = -a + ab;", "a", "b")).toBe("b' = -b + ab;");
  });

  it("leaves comments and calls of a function of that name", () => {
    const code = "x = sin(x) + mates.x; /* x\n stays */ y = x; // x too";
    expect(renameIdentifier(code, "x", "z")).toBe("z = sin(z) + mates.z; /* x\n stays */ y = z; // x too");
    expect(renameIdentifier("sin = sin (sin);", "sin", "s")).toBe("s = sin (s);");
  });

  it("takes the name literally", () => {
    expect(renameIdentifier("a.b = 1; axb = 2;", "a.b", "c")).toBe("c = 1; axb = 2;");
  });
});

describe("layout and parameters", () => {
  it("setPositions rounds to whole pixels and keeps the draft without positions", () => {
    const d = draft();
    expect(setPositions(d, {})).toBe(d);
    expect(setPositions(d, { keep: [1.5, -2.4] }).layout).toEqual({ bearing: [10, 20], phi: [200, 20], keep: [2, -2] });
    expect(setPositions({ layout: "here" }, { p: [0, 0] }).layout).toEqual({ p: [0, 0] });
  });

  it("setParameter adds, changes, and renames in place", () => {
    expect(setParameter(draft(), "K", 3).parameters).toEqual({ GAMMA: 0.5, H: 2, K: 3 });
    expect(setParameter(draft(), "GAMMA", 0.2).parameters).toEqual({ GAMMA: 0.2, H: 2 });
    const renamed = setParameter(draft(), "TAU", 0.5, "GAMMA");
    expect(Object.entries(renamed.parameters as object)).toEqual([["TAU", 0.5], ["H", 2]]);
    expect(setParameter({ parameters: [1, 2] }, "A", true).parameters).toEqual({ A: true });
  });

  it("removeParameter removes one", () => {
    expect(removeParameter(draft(), "H").parameters).toEqual({ GAMMA: 0.5 });
    expect(removeParameter({}, "H").parameters).toEqual({});
  });

  it("takenNames are the processors, declared states and parameters", () => {
    expect([...takenNames(draft())].sort()).toEqual(["GAMMA", "H", "bearing", "keep", "phi", "u_keep"]);
    expect(takenNames({ processors: [7, { kind: "x" }], states: "none", parameters: [1] }).size).toBe(0);
  });
});
