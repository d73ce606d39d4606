// What the states of a robot are, from the run's monitor description (backend/jobs/simulation.py
// describe: the generated controller's MONITOR table, one entry per trace element).

/**
 * The states of one robot of a description, one per column of its trace vector:
 * [{name, cls, column, range}]. Entries may be per element (the simulator's `laser[3]`, with
 * `offset`) or per state with `size` (monitor.json); a robot without a monitor table gets
 * its columns numbered (`s0`, `s1`, ...).
 */
export function robotStates(robot) {
  const width = robotWidth(robot);
  const entries = Array.isArray(robot?.monitor?.states) ? robot.monitor.states : null;
  if (!entries) return Array.from({ length: width }, (_, i) => state(`s${i}`, null, i, null));
  const states = [];
  let next = 0;
  for (const entry of entries) {
    if (!entry || typeof entry.name !== "string") continue;
    const offset = Number.isInteger(entry.offset) ? entry.offset : next;
    const size = Number.isInteger(entry.size) && entry.size > 0 ? entry.size : 1;
    for (let k = 0; k < size; k++) {
      const name = size === 1 ? entry.name : `${entry.name}[${k}]`;
      if (offset + k < width) states.push(state(name, entry.class ?? null, offset + k, entry.range));
    }
    next = offset + size;
  }
  return states;
}

function state(name, cls, column, range) {
  return { name, cls, column, range: Array.isArray(range) ? range : null };
}

/** The number of values per cycle of a robot: `width`, else the length of its monitor table. */
export function robotWidth(robot) {
  if (Number.isInteger(robot?.width)) return robot.width;
  const entries = robot?.monitor?.states;
  return Array.isArray(entries) ? entries.length : 0;
}

/** The activations of a robot: the states of class activation (0..1, paper section 6). */
export function activations(states) {
  return states.filter((s) => s.cls === "activation");
}

/** What a robot's plot shows before the user picks: the activations and the actuators u and w. */
export function defaultPicks(states) {
  const actuators = states.filter((s) => s.cls === "actuator");
  const uw = actuators.filter((s) => s.name === "u" || s.name === "w");
  const picked = [...activations(states), ...(uw.length ? uw : actuators.slice(0, 2))];
  return picked.length ? picked.map((s) => s.name) : states.slice(0, 3).map((s) => s.name);
}
