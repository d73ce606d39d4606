// What the states of a robot are, from the run's monitor description (backend/jobs/simulation.py
// describe: the generated controller's MONITOR table, one entry per trace element).
import type { Schemas } from "../api";

/** One column of a robot's trace vector as the dashboard shows it (made here, not sent). */
export interface TracedState {
  name: string;
  /** The state class (activation, actuator, sensor, ...), null if the table does not say. */
  cls: string | null;
  /** Its column in the robot's rows of the frames. */
  column: number;
  range: readonly number[] | null;
}

function state(name: string, cls: string | null, column: number, range: readonly number[] | null | undefined): TracedState {
  return { name, cls, column, range: Array.isArray(range) ? range : null };
}

/**
 * The states of one robot of a description, one per column of its trace vector. Entries may be
 * per element (the simulator's `laser[3]`, with `offset`) or per state with `size` (monitor.json);
 * a robot without a monitor table gets its columns numbered (`s0`, `s1`, ...). Columns past the
 * robot's width are left out.
 */
export function robotStates(robot: Schemas["RobotDescription"] | null | undefined): TracedState[] {
  const width = robotWidth(robot);
  const entries = robot?.monitor?.states;
  if (!Array.isArray(entries)) return Array.from({ length: width }, (_, i) => state(`s${i}`, null, i, null));
  const states: TracedState[] = [];
  let next = 0;
  for (const entry of entries) {
    const offset = isInteger(entry.offset) ? entry.offset : next;
    const size = isInteger(entry.size) && entry.size > 0 ? entry.size : 1;
    for (let k = 0; k < size; k++) {
      const name = size === 1 ? entry.name : `${entry.name}[${k}]`;
      if (offset + k < width) states.push(state(name, entry.class ?? null, offset + k, entry.range));
    }
    next = offset + size;
  }
  return states;
}

/** The number of values per cycle of a robot: `width`, else the length of its monitor table. */
export function robotWidth(robot: Schemas["RobotDescription"] | null | undefined): number {
  if (isInteger(robot?.width)) return robot.width;
  const entries = robot?.monitor?.states;
  return Array.isArray(entries) ? entries.length : 0;
}

function isInteger(value: unknown): value is number {
  return Number.isInteger(value);
}

/** The activations of a robot: the states of class activation (0..1, paper section 6). */
export function activations(states: readonly TracedState[]): TracedState[] {
  return states.filter((s) => s.cls === "activation");
}

/** What a robot's plot shows before the user picks: the activations and the actuators u and w
 * (else its first two actuators); a robot with neither gets its first three states. */
export function defaultPicks(states: readonly TracedState[]): string[] {
  const actuators = states.filter((s) => s.cls === "actuator");
  const uw = actuators.filter((s) => s.name === "u" || s.name === "w");
  const picked = [...activations(states), ...(uw.length ? uw : actuators.slice(0, 2))];
  return picked.length ? picked.map((s) => s.name) : states.slice(0, 3).map((s) => s.name);
}
