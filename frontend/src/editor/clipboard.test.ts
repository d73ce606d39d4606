import { describe, expect, it } from "vitest";
import { freshName, fragmentOf, fragmentText, paste, placesAround, readFragment, withoutFragment } from "./clipboard";
import type { ModelDocument } from "./document";
import { takenNames } from "./edits";

/** A filter writing `phi`, a behavior of activation and target that reads it (and the mates' one). */
function draft(): ModelDocument {
  return {
    dd: 1,
    name: "keeper",
    platform: "gmd-robot",
    parameters: { GAMMA: 0.5, H: 2, UNUSED: 1 },
    states: [
      { name: "phi", class: "sensor_var", unit: "rad" },
      { name: "a_keep", class: "activation", init: 1 },
      { name: "u_keep", class: "target", actuator: "u", public: true },
    ],
    processors: [
      { name: "bearing", kind: "sensor_filter", reads: ["ir"], writes: ["phi"], code: "phi = ir;" },
      {
        name: "keep_act",
        kind: "elementary_activation",
        behavior: "keep",
        reads: ["phi"],
        writes: ["a_keep"],
        code: "a_keep' = GAMMA * (1 - a_keep); // not H\n",
      },
      {
        name: "keep",
        kind: "elementary_target",
        behavior: "keep",
        reads: ["phi", "mates.u_keep"],
        writes: ["u_keep"],
        code: "u_keep = phi / H + mates.u_keep;",
      },
    ],
    layout: { bearing: [0, 0], keep_act: [300, 0], keep: [300, 100], a_keep: [500, 0], u_keep: [500, 100] },
  };
}

const anyName = (document: ModelDocument) => (name: string) => (takenNames(document).has(name) ? `${name} is taken` : null);

describe("copying a selection as a fragment of the model format", () => {
  it("takes the processors, the states they write, the parameters their code names and their places", () => {
    const fragment = fragmentOf(draft(), { processors: ["keep_act", "keep"], states: [] });
    expect(fragment.processors.map((p) => p.name)).toEqual(["keep_act", "keep"]);
    expect(fragment.states.map((s) => s.name)).toEqual(["a_keep", "u_keep"]);
    expect(fragment.parameters).toEqual({ GAMMA: 0.5, H: 2 }); // H only in a comment of keep_act, but keep's code uses it
    expect(Object.keys(fragment.layout).sort()).toEqual(["a_keep", "keep", "keep_act", "u_keep"]);
  });

  it("round-trips through its YAML text, which reads as the model format", () => {
    const fragment = fragmentOf(draft(), { processors: ["keep"], states: ["phi"] });
    const text = fragmentText(fragment, "keeper");
    expect(text).toMatch(/^# DD-Designer: 1 processor and 2 states of keeper\n/);
    expect(text).toContain("reads: [ phi, mates.u_keep ]");
    expect(text).toContain("dd: 1");
    expect(readFragment(text)).toEqual(fragment);
  });

  it("reads a whole model file too, and nothing from text that holds no processor or state", () => {
    const whole = readFragment(fragmentText(fragmentOf(draft(), { processors: ["bearing", "keep_act", "keep"], states: [] }), "x"));
    expect(whole?.processors).toHaveLength(3);
    expect(readFragment("just some words")).toBeNull();
    expect(readFragment("processors: 3")).toBeNull();
    expect(readFragment("a: [unclosed")).toBeNull();
  });

  it("a cut takes away the states it took along only where nothing left uses them", () => {
    const cut = withoutFragment(draft(), { processors: ["bearing"], states: [] });
    expect(cut.processors).toHaveLength(2);
    expect((cut.states as { name: string }[]).map((s) => s.name)).toContain("phi"); // keep still reads phi
    const whole = withoutFragment(draft(), { processors: ["keep"], states: [] });
    expect((whole.states as { name: string }[]).map((s) => s.name)).toEqual(["phi", "a_keep"]);
  });
});

describe("pasting a fragment", () => {
  it("keeps names that are free in another model, and adds only the parameters it lacks", () => {
    const target: ModelDocument = { dd: 1, name: "other", parameters: { H: 3 }, states: [], processors: [] };
    const fragment = fragmentOf(draft(), { processors: ["keep"], states: [] });
    const { draft: next, names } = paste(target, fragment, anyName(target), [1000, 500]);
    expect(names).toEqual(["keep", "u_keep"]);
    expect(next.parameters).toEqual({ H: 3 }); // keep's H is the model's own
    expect(next.layout).toEqual({ keep: [900, 500], u_keep: [1100, 500] }); // as they were placed, centred on the point
  });

  it("gives taken names fresh ones and every reference follows: reads, writes, code, behavior, places", () => {
    const original = draft();
    const { draft: next, names } = paste(
      original,
      fragmentOf(original, { processors: ["keep_act", "keep"], states: [] }),
      anyName(original),
      [0, 0],
    );
    expect(names).toEqual(["keep_act_2", "keep_2", "a_keep_2", "u_keep_2"]);
    const processors = next.processors as Record<string, unknown>[];
    expect(processors.slice(0, 3)).toEqual(original.processors);
    expect(processors[3]).toMatchObject({
      name: "keep_act_2",
      behavior: "keep_2",
      writes: ["a_keep_2"],
      code: "a_keep_2' = GAMMA * (1 - a_keep_2); // not H\n",
    });
    expect(processors[4]).toMatchObject({
      name: "keep_2",
      behavior: "keep_2",
      reads: ["phi", "mates.u_keep_2"],
      writes: ["u_keep_2"],
      code: "u_keep_2 = phi / H + mates.u_keep_2;",
    });
    expect(next.layout).toMatchObject({ keep_act_2: [-100, -50], keep_2: [-100, 50], a_keep_2: [100, -50], u_keep_2: [100, 50] });
    expect(next.parameters).toEqual(original.parameters);
  });
});

describe("fresh names and places", () => {
  it("counts on from a number the name ends with, and stays a name", () => {
    const taken = new Set(["goalie", "goalie_2", "a_", "x_7"]);
    const free = (n: string) => !taken.has(n);
    expect(freshName("goalie", free)).toBe("goalie_3");
    expect(freshName("keeper", free)).toBe("keeper");
    expect(freshName("a_", free)).toBe("a_2"); // not a__2: __ is the generated code's
    expect(freshName("x_7", free)).toBe("x_2");
    expect(freshName("n".repeat(64), (n) => n.length <= 64 && n !== "n".repeat(64))).toBe(`${"n".repeat(62)}_2`);
  });

  it("puts nodes without places in a grid around the point, next to each other", () => {
    const places = placesAround(["a", "b", "c", "d", "e"], {}, [0, 0]);
    expect(places).toEqual({ a: [-300, -45], b: [-100, -45], c: [100, -45], d: [300, -45], e: [-300, 45] });
  });
});
