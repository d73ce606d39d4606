// Copy and paste of processors as a fragment of the model format (docs/language.md) in YAML, so
// that a selection pastes into another model, or into a text editor and back. A fragment holds
// the processors, the states they write and the states selected, the parameters their code
// names and their places; a pasted name that is taken gets a fresh one, and every reference to
// it in the fragment (reads, writes, code, behavior, layout) follows.
import { Document, isScalar, parseDocument, Scalar, visit } from "yaml";
import {
  entriesOf,
  isMapping,
  isNamed,
  layoutOf,
  listOf,
  parametersOf,
  processorsOf,
  statesOf,
  type Mapping,
  type ModelDocument,
  type Named,
} from "./document";
import { removeProcessor, removeState, renameProcessor, renameState, type Point } from "./edits";
import { isRawNumber, parseScalar } from "./json";

/** What is copied: the names of the processors and of the declared states selected. */
export interface Picked {
  processors: readonly string[];
  states: readonly string[];
}

/** A part of a model: what `fragmentOf` copies and `paste` puts into a draft. */
export interface Fragment {
  processors: Named[];
  states: Named[];
  parameters: Mapping;
  layout: Mapping;
}

const COMMENT = /\/\/[^\n]*|\/\*[\s\S]*?(?:\*\/|$)/g;
const WORD = /[A-Za-z_][A-Za-z0-9_]*/g;
const written = (processors: Named[]) => new Set(processors.flatMap((p) => entriesOf(p.writes)));

/** The processors `picked`, the declared states they write or that are picked, the parameters
 * their code names, and the places of all of them in `draft`. */
export function fragmentOf(draft: ModelDocument, picked: Picked): Fragment {
  const processors = processorsOf(draft).filter((p) => picked.processors.includes(p.name));
  const along = written(processors);
  const states = statesOf(draft).filter((s) => picked.states.includes(s.name) || along.has(s.name));
  const words = new Set(
    processors.flatMap((p) => (typeof p.code === "string" ? p.code.replace(COMMENT, " ").match(WORD) ?? [] : [])),
  );
  const parameters = Object.fromEntries(Object.entries(parametersOf(draft)).filter(([name]) => words.has(name)));
  const names = new Set([...processors, ...states].map((n) => n.name));
  const layout = Object.fromEntries(Object.entries(layoutOf(draft)).filter(([name]) => names.has(name)));
  return { processors, states, parameters, layout };
}

/** `draft` without the processors picked, the states picked, and the states they took along that
 * nothing left reads or writes (what a cut removes; the rest stays for the processors that use it). */
export function withoutFragment(draft: ModelDocument, picked: Picked): ModelDocument {
  const { processors, states } = fragmentOf(draft, picked);
  let next = processors.reduce((d, p) => removeProcessor(d, p.name), draft);
  const used = new Set(
    processorsOf(next).flatMap((p) => [...entriesOf(p.reads), ...entriesOf(p.writes)].map((e) => e.replace(/^mates\./, ""))),
  );
  for (const s of states) if (picked.states.includes(s.name) || !used.has(s.name)) next = removeState(next, s.name);
  return next;
}

/** A fragment of the model format as YAML text; a float kept as raw JSON (`2.0`) stays a float. */
export function fragmentText(fragment: Fragment, source: string): string {
  const value: Mapping = { dd: 1 };
  if (Object.keys(fragment.parameters).length) value.parameters = fragment.parameters;
  if (fragment.states.length) value.states = fragment.states;
  value.processors = fragment.processors;
  if (Object.keys(fragment.layout).length) value.layout = fragment.layout;
  const doc = new Document(value, (_key, v: unknown) => (isRawNumber(v) ? floatScalar(v.rawJSON) : v));
  visit(doc, {
    Seq(_key, seq) {
      if (seq.items.every(isScalar)) seq.flow = true; // reads: [phi, dy], layout places: [340, 200]
    },
  });
  doc.commentBefore = ` DD-Designer: ${plural(fragment.processors.length, "processor")} and ${plural(fragment.states.length, "state")} of ${source}`;
  return doc.toString({ lineWidth: 0 });
}

function floatScalar(text: string): Scalar {
  const scalar = new Scalar(Number(text));
  scalar.minFractionDigits = 1;
  return scalar;
}

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? "" : "s"}`;

/** The fragment a text holds (a copied fragment, or a whole model file), or null if it holds none. */
export function readFragment(text: string): Fragment | null {
  const doc = parseDocument(text);
  if (doc.errors.length) return null;
  visit(doc, {
    Scalar(_key, node) {
      // `2.0` is a float in the model format: kept as raw JSON, as the service's documents are.
      if (typeof node.value === "number" && Number.isInteger(node.value) && /[.eE]/.test(node.source ?? "")) {
        node.value = parseScalar(node.source ?? "") ?? node.value;
      }
    },
  });
  const value: unknown = doc.toJS();
  if (!isMapping(value)) return null;
  const processors = listOf(value.processors).filter(isNamed);
  const states = listOf(value.states).filter(isNamed);
  if (!processors.length && !states.length) return null;
  return { processors, states, parameters: parametersOf(value), layout: layoutOf(value) };
}

/** `name`, or if `free` refuses it, the first of `name_2`, `name_3`, … that it takes. */
export function freshName(name: string, free: (candidate: string) => boolean): string {
  if (free(name)) return name;
  const stem = name.replace(/_\d+$/, "").replace(/_+$/, "") || "copy";
  for (let n = 2; n < 10_000; n++) {
    const suffix = `_${n}`;
    const candidate = stem.slice(0, 64 - suffix.length) + suffix;
    if (free(candidate)) return candidate;
  }
  throw new Error(`no free name like ${name}`);
}

/** Why a name cannot be used in the draft pasted into (a processor's with `processor`), or null. */
export type NameCheck = (name: string, processor: boolean) => string | null;

const GRID: Point = [200, 90];
const COLUMNS = 4;

/** Places for `names` around `at`, in whole pixels: the fragment's own arrangement when it has a
 * place for every one, else a grid of COLUMNS, in the order given. */
export function placesAround(names: string[], layout: Mapping, at: Point): Record<string, Point> {
  const known = names.map((n) => layout[n]).filter((p): p is Point => Array.isArray(p) && p.length === 2);
  let offsets: Point[];
  if (known.length === names.length) {
    const xs = known.map((p) => p[0]);
    const ys = known.map((p) => p[1]);
    const middle: Point = [(Math.min(...xs) + Math.max(...xs)) / 2, (Math.min(...ys) + Math.max(...ys)) / 2];
    offsets = known.map((p) => [p[0] - middle[0], p[1] - middle[1]]);
  } else {
    const columns = Math.min(COLUMNS, names.length);
    const rows = Math.ceil(names.length / COLUMNS);
    offsets = names.map((_, i) => [
      (i % COLUMNS - (columns - 1) / 2) * GRID[0],
      (Math.floor(i / COLUMNS) - (rows - 1) / 2) * GRID[1],
    ]);
  }
  return Object.fromEntries(names.map((n, i) => [n, [Math.round(at[0] + offsets[i][0]), Math.round(at[1] + offsets[i][1])]]));
}

function behaviorsOf(document: ModelDocument): Set<string> {
  return new Set(processorsOf(document).flatMap((p) => (typeof p.behavior === "string" ? [p.behavior] : [])));
}

/** The fragment with fresh names where `draft` has them taken: its states, processors and behaviors. */
function renamedFor(draft: ModelDocument, fragment: Fragment, check: NameCheck): ModelDocument {
  const chosen = new Set([...fragment.processors, ...fragment.states].map((n) => n.name));
  const free = (processor: boolean) => (candidate: string) => !chosen.has(candidate) && check(candidate, processor) === null;
  let part: ModelDocument = { processors: fragment.processors, states: fragment.states, layout: fragment.layout };
  const renamed = new Map<string, string>();
  for (const [entries, processor] of [[fragment.states, false], [fragment.processors, true]] as const) {
    for (const { name } of entries) {
      if (check(name, processor) === null) continue;
      const to = freshName(name, free(processor));
      chosen.add(to);
      renamed.set(name, to);
      part = (processor ? renameProcessor : renameState)(part, name, to);
    }
  }
  const taken = behaviorsOf(draft);
  const behaviors = new Map<string, string>();
  for (const b of behaviorsOf(part)) {
    if (!taken.has(b)) continue;
    const to = renamed.get(b) ?? freshName(b, (c) => !taken.has(c) && !chosen.has(c));
    chosen.add(to);
    behaviors.set(b, to);
  }
  return {
    ...part,
    processors: listOf(part.processors).map((p) =>
      isNamed(p) && typeof p.behavior === "string" && behaviors.has(p.behavior) ? { ...p, behavior: behaviors.get(p.behavior) } : p,
    ),
  };
}

/**
 * `fragment` pasted into `draft`, placed around `at`: {draft, names} with the names it got. A
 * parameter the draft has already keeps the draft's value.
 */
export function paste(draft: ModelDocument, fragment: Fragment, check: NameCheck, at: Point): { draft: ModelDocument; names: string[] } {
  const part = renamedFor(draft, fragment, check);
  const processors = processorsOf(part);
  const states = statesOf(part);
  const names = [...processors, ...states].map((n) => n.name);
  const parameters = { ...parametersOf(draft) };
  for (const [name, value] of Object.entries(fragment.parameters)) {
    if (!(name in parameters) && check(name, false) === null) parameters[name] = value;
  }
  const next: ModelDocument = {
    ...draft,
    states: [...listOf(draft.states), ...states],
    processors: [...listOf(draft.processors), ...processors],
    layout: { ...layoutOf(draft), ...placesAround(names, layoutOf(part), at) },
  };
  if (Object.keys(parameters).length) next.parameters = parameters;
  return { draft: next, names };
}
