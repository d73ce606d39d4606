import { describe, expect, it } from "vitest";
import { pickGroups, togglePick } from "./picks";
import type { TracedState } from "./states";

function traced(name: string, cls: string | null): TracedState {
  return { name, cls, column: 0, range: null };
}

const STATES = [
  traced("u", "actuator"),
  traced("ball_angle", "sensor"),
  traced("a_keep", "activation"),
  traced("phi", "local"),
  traced("s9", null),
  traced("odd", "memory"),
  traced("Ball_dist", "sensor_var"),
];

describe("pickGroups", () => {
  it("groups by class, activations first, and the rest as other", () => {
    expect(pickGroups(STATES, "").map((g) => [g.label, g.states.map((s) => s.name)])).toEqual([
      ["activation", ["a_keep"]],
      ["actuator", ["u"]],
      ["sensor_var", ["Ball_dist"]],
      ["sensor", ["ball_angle"]],
      ["local", ["phi"]],
      ["other", ["s9", "odd"]],
    ]);
  });

  it("filters by name, in any case, and leaves out the empty groups", () => {
    expect(pickGroups(STATES, "  BALL ").map((g) => [g.label, g.states.map((s) => s.name)])).toEqual([
      ["sensor_var", ["Ball_dist"]],
      ["sensor", ["ball_angle"]],
    ]);
    expect(pickGroups(STATES, "nothing")).toEqual([]);
  });
});

describe("togglePick", () => {
  it("adds a state last and takes a picked one off", () => {
    expect(togglePick(["a", "b"], "c")).toEqual(["a", "b", "c"]);
    expect(togglePick(["a", "b", "c"], "b")).toEqual(["a", "c"]);
  });

  it("drops the oldest pick past eight", () => {
    const eight = ["1", "2", "3", "4", "5", "6", "7", "8"];
    expect(togglePick(eight, "9")).toEqual(["2", "3", "4", "5", "6", "7", "8", "9"]);
  });
});
