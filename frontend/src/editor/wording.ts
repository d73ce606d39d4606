// What the service says of a document, in the words of the model: "processor goalie: level must be
// 0 or more" where the service's schema check says "processors[4].level: Input should be greater
// than or equal to 0". The service names the place as a path into the JSON document (the E001
// diagnostics of codegen/model/loading.py, the `loc` of a refused draft or save); the editor knows
// which processor or state that path is in.
import type { Schemas } from "../api";
import { isNamed, listOf, type ModelDocument } from "./document";

type Diagnostic = Schemas["Diagnostic"];
export type Place = readonly (string | number)[];

// Pydantic's messages (https://docs.pydantic.dev/latest/errors/validation_errors/), first match wins.
const MESSAGES: [RegExp, string][] = [
  [/^Input should be greater than or equal to (.+)$/, "must be $1 or more"],
  [/^Input should be greater than (.+)$/, "must be more than $1"],
  [/^Input should be less than or equal to (.+)$/, "must be $1 or less"],
  [/^Input should be less than (.+)$/, "must be less than $1"],
  [/^Field required$/, "is missing"],
  [/^Extra inputs are not permitted$/, "is not a field the model format knows"],
  [/^Input should be a valid integer.*$/, "must be a whole number"],
  [/^Input should be a valid number.*$/, "must be a number"],
  [/^Input should be a valid string$/, "must be text"],
  [/^Input should be a valid boolean.*$/, "must be true or false"],
  [/^Input should be a valid (list|array)$/, "must be a list"],
  [/^Input should be a valid dictionary.*$/, "must be a mapping of names to values"],
  [/^Input should be (.+)$/, "must be $1"],
  [/^String should have at most (\d+) characters?$/, "must be at most $1 characters long"],
  [/^String should have at least (\d+) characters?$/, "must be at least $1 characters long"],
  [/^String should match pattern .*$/, "is not a name: a letter, then letters, digits and _"],
];

/** A message of the schema check in words: "Input should be greater than or equal to 0" -> "must be 0 or more". */
export function messageInWords(message: string): string {
  for (const [pattern, words] of MESSAGES) if (pattern.test(message)) return message.replace(pattern, words);
  return message;
}

const ENTRY = { processors: "processor", states: "state" } as const;

/** Where in a document a path points, in words: ["processors", 4, "level"] -> "processor goalie: level"
 * (`names` gives an entry's name, or undefined when it has none). */
export function placeInWords(place: Place, names: (list: "processors" | "states", index: number) => string | undefined): string {
  const [head, index, ...rest] = place;
  let where: string;
  let field: Place;
  if ((head === "processors" || head === "states") && typeof index === "number") {
    where = `${ENTRY[head]} ${names(head, index) ?? `number ${index + 1}`}`;
    field = rest;
  } else if (head === "parameters" && typeof index === "string") {
    where = `parameter ${index}`;
    field = rest;
  } else {
    where = "the model";
    field = place;
  }
  const words = field.map((part) => (typeof part === "number" ? `entry ${part + 1}` : part)).join(" ");
  return words ? `${where}: ${words}` : where;
}

/** `names` for placeInWords from a document. */
export const namesIn =
  (document: ModelDocument | null) =>
  (list: "processors" | "states", index: number): string | undefined => {
    const entry = listOf(document?.[list])[index];
    return isNamed(entry) ? entry.name : undefined;
  };

/** `processors[4].level` -> ["processors", 4, "level"] (loading.py's `location`, read back). */
export function parsePlace(text: string): Place | null {
  if (!/^[A-Za-z_][\w]*(\[\d+\]|\.[A-Za-z_][\w]*)*$/.test(text)) return null;
  return [...text.matchAll(/[A-Za-z_]\w*|\[(\d+)\]/g)].map((m) => (m[0].startsWith("[") ? Number(m[1]) : m[0]));
}

// loading.py writes "SOURCE: PLACE: MESSAGE", PLACE as `location()` makes it.
const SCHEMA_MESSAGE = /^[^:]*: ([^:\s]+|\(top level\)): (.*)$/s;

/** A diagnostic with its message in words, where it names its place as a JSON path; the processor
 * or state the service names stands for the index. */
export function diagnosticInWords(diagnostic: Diagnostic): Diagnostic {
  const match = SCHEMA_MESSAGE.exec(diagnostic.message);
  if (!match) return diagnostic;
  const place = match[1] === "(top level)" ? [] : parsePlace(match[1]);
  if (!place) return diagnostic;
  const named = (list: "processors" | "states") =>
    (list === "processors" ? diagnostic.processor : diagnostic.state) ?? undefined;
  return { ...diagnostic, message: `${placeInWords(place, named)} ${messageInWords(match[2])}` };
}

/** A refusal of the service ({loc, msg} of a 422, or a refused draft) in words, `loc` taken inside
 * the document: ["processors", 3, "code"] and "code of 70000 characters, more than the limit of
 * 65536" -> "processor goalie: code of 70000 characters, …". */
export function refusalInWords(loc: Place, message: string, names: Parameters<typeof placeInWords>[1]): string {
  const said = messageInWords(message);
  const field = loc[loc.length - 1];
  if (typeof field === "string" && said.startsWith(`${field} `)) return `${placeInWords(loc.slice(0, -1), names)}: ${said}`;
  return `${placeInWords(loc, names)}${/^(must|is) /.test(said) ? " " : ": "}${said}`;
}
