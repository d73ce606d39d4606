// The state picker's logic: states grouped by class for the checkboxes, and what a tick does.
import type { TracedState } from "./states";

// paper 3.1: activations, actuators, targets, sensor variables, sensors; then the locals
const CLASSES: readonly string[] = ["activation", "actuator", "target", "sensor_var", "sensor", "local"];
const MAX_PICKS = 8; // more lines than this are unreadable in one small plot

export interface PickGroup {
  /** The class, or "other" for states of no class or one not listed. */
  label: string;
  states: TracedState[];
}

/** The states whose name holds `filter` (any case), grouped by class in CLASSES order, then the
 * rest as "other"; groups without a state are left out. */
export function pickGroups(states: readonly TracedState[], filter: string): PickGroup[] {
  const needle = filter.trim().toLowerCase();
  const shown = needle ? states.filter((s) => s.name.toLowerCase().includes(needle)) : states;
  const groups = CLASSES.map((cls) => ({ label: cls, states: shown.filter((s) => s.cls === cls) }));
  groups.push({ label: "other", states: shown.filter((s) => s.cls === null || !CLASSES.includes(s.cls)) });
  return groups.filter((g) => g.states.length > 0);
}

/** Ticking `name`: off if it was picked, else picked last; the oldest picks go past MAX_PICKS. */
export function togglePick(picked: readonly string[], name: string): string[] {
  return picked.includes(name) ? picked.filter((n) => n !== name) : [...picked, name].slice(-MAX_PICKS);
}
