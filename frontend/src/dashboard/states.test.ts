import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { activations, defaultPicks, robotStates, robotWidth, type TracedState } from "./states";

type Entry = Schemas["MonitorEntry"];

/** A monitor table entry with what it leaves out at its default (null). */
function entry(name: string, cls: string | null, more: Partial<Entry> = {}): Entry {
  return { name, class: cls, offset: null, size: null, range: null, ...more };
}

/** A robot description as the service sends it. */
function robot(states: Entry[] | null, width: number | null = null): Schemas["RobotDescription"] {
  return { name: "keeper", team: "blue", width, monitor: states === null ? null : { states } };
}

/** The keeper of tests/frontend/test_dashboard.py. */
const KEEPER = robot([
  entry("ball_angle", "sensor"),
  entry("a_keep", "activation"),
  entry("a_home", "activation"),
  entry("u", "actuator"),
  entry("w", "actuator"),
]);

function traced(name: string, cls: string | null, column: number, range: number[] | null = null): TracedState {
  return { name, cls, column, range };
}

describe("robotStates", () => {
  it("gives one state per entry, in column order", () => {
    expect(robotStates(KEEPER)).toEqual([
      traced("ball_angle", "sensor", 0),
      traced("a_keep", "activation", 1),
      traced("a_home", "activation", 2),
      traced("u", "actuator", 3),
      traced("w", "actuator", 4),
    ]);
  });

  it("numbers the columns of a robot without a monitor table", () => {
    const striker: Schemas["RobotDescription"] = { name: "striker", team: null, width: 2, monitor: null };
    expect(robotStates(striker)).toEqual([traced("s0", null, 0), traced("s1", null, 1)]);
    expect(robotStates(null)).toEqual([]);
  });

  it("takes an entry's offset, and goes on after it", () => {
    const states = robotStates(robot([entry("a", "sensor", { offset: 2 }), entry("b", "target"), entry("c", null, { offset: 0 })], 4));
    expect(states).toEqual([traced("a", "sensor", 2), traced("b", "target", 3), traced("c", null, 0)]);
  });

  it("spreads an entry with a size over its elements", () => {
    const states = robotStates(robot([entry("laser", "sensor", { size: 3, range: [0, 5] }), entry("u", "actuator")], 4));
    expect(states).toEqual([
      traced("laser[0]", "sensor", 0, [0, 5]),
      traced("laser[1]", "sensor", 1, [0, 5]),
      traced("laser[2]", "sensor", 2, [0, 5]),
      traced("u", "actuator", 3),
    ]);
  });

  it("counts a size that is not a positive whole number as one", () => {
    const states = robotStates(robot([entry("a", null, { size: 0 }), entry("b", null, { size: 1.5 })], 2));
    expect(states.map((s) => [s.name, s.column])).toEqual([
      ["a", 0],
      ["b", 1],
    ]);
  });

  it("leaves out the columns past the robot's width", () => {
    const states = robotStates(robot([entry("x", "sensor", { size: 3 }), entry("u", "actuator")], 2));
    expect(states.map((s) => s.name)).toEqual(["x[0]", "x[1]"]);
  });
});

describe("robotWidth", () => {
  it("is the width the robot says, else its table's length, else 0", () => {
    expect(robotWidth(robot([entry("a", null)], 7))).toBe(7);
    expect(robotWidth(KEEPER)).toBe(5);
    expect(robotWidth(robot(null))).toBe(0);
    expect(robotWidth(undefined)).toBe(0);
  });

  it("takes a width that is not a whole number as not given", () => {
    expect(robotWidth(robot([entry("a", null), entry("b", null)], 2.5))).toBe(2);
  });
});

describe("activations", () => {
  it("are the states of class activation, in order", () => {
    expect(activations(robotStates(KEEPER)).map((s) => s.name)).toEqual(["a_keep", "a_home"]);
    expect(activations([traced("s0", null, 0)])).toEqual([]);
  });
});

describe("defaultPicks", () => {
  it("are the activations and the actuators u and w", () => {
    expect(defaultPicks(robotStates(KEEPER))).toEqual(["a_keep", "a_home", "u", "w"]);
  });

  it("take the first two actuators of a robot without u and w", () => {
    const states = [traced("a", "activation", 0), traced("left", "actuator", 1), traced("right", "actuator", 2), traced("kick", "actuator", 3)];
    expect(defaultPicks(states)).toEqual(["a", "left", "right"]);
  });

  it("take only u or w when just one of them is there", () => {
    const states = [traced("kick", "actuator", 0), traced("w", "actuator", 1)];
    expect(defaultPicks(states)).toEqual(["w"]);
  });

  it("take the first three states of a robot with neither activations nor actuators", () => {
    const states = [0, 1, 2, 3].map((i) => traced(`s${i}`, null, i));
    expect(defaultPicks(states)).toEqual(["s0", "s1", "s2"]);
    expect(defaultPicks([])).toEqual([]);
  });
});
