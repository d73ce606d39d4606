// Names a model may use, by the rules of codegen/model/names.py (client/language.gen.ts), checked here
// too so that a refused name changes nothing: a letter, then letters, digits or `_`; no keyword,
// constant, function or `__`.
import { CONSTANTS, FUNCTIONS, IDENTIFIER, KEYWORDS, RESERVED_PROCESSORS } from "../client/language.gen";
import type { ModelDocument, PlatformDocument } from "./document";
import { actuatorsOf, functionsOf, sensorsOf } from "./document";
import { takenNames } from "./edits";

const identifier = new RegExp(IDENTIFIER);
const keywords = new Set(KEYWORDS);
const constants = new Set(CONSTANTS);
// A state named like a built-in function would be legal, but it reads like a call, and renaming
// it could not tell the two apart.
const functions = new Set(FUNCTIONS);
// The generated last step of the schedule.
const reservedProcessors = new Set(RESERVED_PROCESSORS);

/** Why `name` cannot name something new in `draft` (a processor with `{processor: true}`), or null. */
export function nameProblem(
  name: string,
  draft: ModelDocument,
  platform: PlatformDocument | null,
  { processor = false }: { processor?: boolean } = {},
): string | null {
  if (!identifier.test(name)) {
    return `${name || "a name"} is not a name: a letter, then letters, digits and _ (at most 64)`;
  }
  if (keywords.has(name)) return `${name} is a keyword of the equation language`;
  if (constants.has(name)) return `${name} is a built-in constant`;
  if (name.includes("__")) return `${name} contains __, which generated code keeps for itself`;
  if (functions.has(name) || functionsOf(platform).some((f) => f.name === name)) return `${name} is a function`;
  if (processor && reservedProcessors.has(name)) return `${name} names the generated last step`;
  const platformNames = [...sensorsOf(platform), ...actuatorsOf(platform)].map((s) => s.name);
  if (takenNames(draft).has(name) || platformNames.includes(name)) return `${name} is taken`;
  return null;
}
