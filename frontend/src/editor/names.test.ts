import { describe, expect, it } from "vitest";
import type { ModelDocument, PlatformDocument } from "./document";
import { nameProblem } from "./names";

const draft: ModelDocument = {
  processors: [{ name: "goalie", kind: "higher_activation" }],
  states: [{ name: "phi", class: "sensor_var" }],
  parameters: { GAMMA: 0.5 },
};
const platform: PlatformDocument = {
  sensors: [{ name: "ir", unit: "m" }],
  actuators: [{ name: "kick" }],
  functions: [{ name: "wrap_angle" }],
};

describe("nameProblem", () => {
  it("allows a fresh identifier", () => {
    expect(nameProblem("keep_goal2", draft, platform)).toBeNull();
    expect(nameProblem("superposition", draft, platform)).toBeNull(); // a state may be called so
    expect(nameProblem(`a${"b".repeat(63)}`, draft, null)).toBeNull();
  });

  it("refuses what is no identifier", () => {
    const why = "is not a name: a letter, then letters, digits and _ (at most 64)";
    expect(nameProblem("2nd", draft, platform)).toBe(`2nd ${why}`);
    expect(nameProblem("", draft, platform)).toBe(`a name ${why}`);
    expect(nameProblem("_x", draft, platform)).toBe(`_x ${why}`);
    expect(nameProblem(`a${"b".repeat(64)}`, draft, platform)).toBe(`a${"b".repeat(64)} ${why}`);
  });

  it("refuses keywords, constants, __ and functions (built in and the platform's)", () => {
    expect(nameProblem("mates", draft, platform)).toBe("mates is a keyword of the equation language");
    expect(nameProblem("while", draft, platform)).toBe("while is a keyword of the equation language");
    expect(nameProblem("PI", draft, platform)).toBe("PI is a built-in constant");
    expect(nameProblem("a__b", draft, platform)).toBe("a__b contains __, which generated code keeps for itself");
    expect(nameProblem("sin", draft, platform)).toBe("sin is a function");
    expect(nameProblem("wrap_angle", draft, platform)).toBe("wrap_angle is a function");
    expect(nameProblem("wrap_angle", draft, null)).toBeNull();
  });

  it("refuses the generated last step as a processor's name", () => {
    expect(nameProblem("superposition", draft, platform, { processor: true })).toBe(
      "superposition names the generated last step",
    );
  });

  it("refuses names taken by the draft or the platform", () => {
    for (const name of ["goalie", "phi", "GAMMA", "ir", "kick"]) {
      expect(nameProblem(name, draft, platform)).toBe(`${name} is taken`);
    }
  });
});
