// Names a model may use (codegen/names.py, checked again here so that a refused name changes
// nothing): a letter, then letters, digits or `_`; no keyword, constant or `__`.
import { takenNames } from "./edits";

const IDENTIFIER = /^[A-Za-z][A-Za-z0-9_]{0,63}$/;
const KEYWORDS = new Set([
  ..."if else for while bound break continue static true false float int bool mates".split(" "),
]);
const CONSTANTS = new Set(["PI", "E", "INF", "CYCLE", "TEAM_SIZE"]);
// The built-in functions (codegen/lang/builtins.py). A state of such a name would be legal, but
// it reads like a call, and renaming it could not tell the two apart.
const FUNCTIONS = new Set([
  ..."sin cos tan asin acos atan sinh cosh tanh exp log log10 sqrt floor ceil trunc sinc sign".split(" "),
  ..."atan2 pow fmod abs min max clamp count sum any all".split(" "),
]);
// The generated last step of the schedule (codegen/names.py RESERVED_PROCESSORS).
const RESERVED_PROCESSORS = new Set(["superposition"]);

/** Why `name` cannot name something new in `draft` (a processor with `{processor: true}`), or null. */
export function nameProblem(name, draft, platform, { processor = false } = {}) {
  if (!IDENTIFIER.test(name)) {
    return `${name || "a name"} is not a name: a letter, then letters, digits and _ (at most 64)`;
  }
  if (KEYWORDS.has(name)) return `${name} is a keyword of the equation language`;
  if (CONSTANTS.has(name)) return `${name} is a built-in constant`;
  if (name.includes("__")) return `${name} contains __, which generated code keeps for itself`;
  const platformFunctions = (platform?.functions || []).map((f) => f.name);
  if (FUNCTIONS.has(name) || platformFunctions.includes(name)) return `${name} is a function`;
  if (processor && RESERVED_PROCESSORS.has(name)) return `${name} names the generated last step`;
  const platformNames = [...(platform?.sensors || []), ...(platform?.actuators || [])].map((s) => s.name);
  if (takenNames(draft).has(name) || platformNames.includes(name)) return `${name} is taken`;
  return null;
}
