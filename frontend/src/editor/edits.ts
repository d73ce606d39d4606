// Edits of a model draft (codegen/model/document.py's format). Each returns a new document and leaves
// the one it was given as it was, so that React sees every change and a failed save keeps the draft.
// Entries a broken document holds (a processor that is no object, a list that is none) stay as they are.
import {
  isMapping,
  isNamed,
  layoutOf,
  listOf,
  parametersOf,
  processorsOf,
  statesOf,
  type Mapping,
  type ModelDocument,
} from "./document";
import type { Schemas } from "../api";
import { processorKindValues, stateDeclClassValues } from "../client/schema.gen";
import type { Scalar } from "./json";

// The model format's processor kinds and the classes a model may declare (codegen/model/document.py),
// from the service's schema of a well-formed document.
export const PROCESSOR_KINDS = processorKindValues;
export const STATE_CLASSES = stateDeclClassValues;
export type ProcessorKind = Schemas["ProcessorKind"];
export type StateClass = Schemas["StateDecl"]["class"];

/** An editor position of a node, `[x, y]` as the document's `layout` holds it. */
export type Point = [number, number];

/** What a state's or processor's field may be set to; `undefined` removes the field. */
export type FieldValue = string | Scalar | Scalar[] | undefined;

function mapProcessor(draft: ModelDocument, name: string, change: (processor: Mapping) => Mapping): ModelDocument {
  return {
    ...draft,
    processors: listOf(draft.processors).map((p) => (isNamed(p) && p.name === name ? change(p) : p)),
  };
}

/** `fields` set on `entry`; an `undefined` removes the field. */
function withFields(entry: Mapping, fields: Record<string, FieldValue>): Mapping {
  return Object.fromEntries(Object.entries({ ...entry, ...fields }).filter(([, v]) => v !== undefined));
}

export function setCode(draft: ModelDocument, name: string, code: string): ModelDocument {
  return mapProcessor(draft, name, (p) => ({ ...p, code }));
}

/** Set (or with `undefined`, remove) one field of a processor: kind, behavior, level, doc. */
export function setProcessorField(draft: ModelDocument, name: string, field: string, value: FieldValue): ModelDocument {
  return mapProcessor(draft, name, (p) => withFields(p, { [field]: value }));
}

/** `state` (a name, or `mates.NAME`) read by processor `name`; nothing changes if it is read already. */
export function addRead(draft: ModelDocument, name: string, state: string): ModelDocument {
  return mapProcessor(draft, name, (p) =>
    listOf(p.reads).includes(state) ? p : { ...p, reads: [...listOf(p.reads), state] },
  );
}

export function addWrite(draft: ModelDocument, name: string, state: string): ModelDocument {
  return mapProcessor(draft, name, (p) =>
    listOf(p.writes).includes(state) ? p : { ...p, writes: [...listOf(p.writes), state] },
  );
}

export function removeRead(draft: ModelDocument, name: string, state: string): ModelDocument {
  return mapProcessor(draft, name, (p) => ({ ...p, reads: listOf(p.reads).filter((r) => r !== state) }));
}

export function removeWrite(draft: ModelDocument, name: string, state: string): ModelDocument {
  return mapProcessor(draft, name, (p) => ({ ...p, writes: listOf(p.writes).filter((w) => w !== state) }));
}

function withoutLayout(draft: ModelDocument, name: string): ModelDocument {
  const layout = layoutOf(draft);
  if (!(name in layout)) return draft;
  return { ...draft, layout: Object.fromEntries(Object.entries(layout).filter(([k]) => k !== name)) };
}

export function removeProcessor(draft: ModelDocument, name: string): ModelDocument {
  const processors = listOf(draft.processors).filter((p) => !isNamed(p) || p.name !== name);
  return withoutLayout({ ...draft, processors }, name);
}

/** The state's declaration goes, and so do the reads (also `mates.NAME`) and writes of it. */
export function removeState(draft: ModelDocument, name: string): ModelDocument {
  const gone = (entry: unknown) => entry === name || entry === `mates.${name}`;
  return withoutLayout(
    {
      ...draft,
      states: listOf(draft.states).filter((s) => !isNamed(s) || s.name !== name),
      processors: listOf(draft.processors).map((p) =>
        isMapping(p) && (listOf(p.reads).some(gone) || listOf(p.writes).some(gone))
          ? { ...p, reads: listOf(p.reads).filter((r) => !gone(r)), writes: listOf(p.writes).filter((w) => !gone(w)) }
          : p,
      ),
    },
    name,
  );
}

/** A new processor; elementary kinds belong to a behavior of their own name until the user says otherwise. */
export function addProcessor(draft: ModelDocument, name: string, kind: ProcessorKind, position?: Point): ModelDocument {
  const processor: Mapping = { name, kind, reads: [], writes: [], code: "" };
  if (kind === "higher_activation") processor.level = 1;
  if (kind.startsWith("elementary_")) processor.behavior = name;
  return setPositions({ ...draft, processors: [...listOf(draft.processors), processor] }, position ? { [name]: position } : {});
}

/** A new state; a target is bound to `actuator`. */
export function addState(
  draft: ModelDocument,
  name: string,
  stateClass: StateClass,
  actuator?: string,
  position?: Point,
): ModelDocument {
  const state: Mapping = { name, class: stateClass };
  if (stateClass === "target" && actuator) state.actuator = actuator;
  return setPositions({ ...draft, states: [...listOf(draft.states), state] }, position ? { [name]: position } : {});
}

/** Editor positions `{name: [x, y]}` into the draft's layout, rounded to whole pixels. */
export function setPositions(draft: ModelDocument, positions: Record<string, Point>): ModelDocument {
  const entries = Object.entries(positions);
  if (!entries.length) return draft;
  const layout: Mapping = { ...layoutOf(draft) };
  for (const [name, [x, y]] of entries) layout[name] = [Math.round(x), Math.round(y)];
  return { ...draft, layout };
}

/** Set parameter `name` to `value`; with `previous` given and different, the parameter is renamed in place. */
export function setParameter(draft: ModelDocument, name: string, value: Scalar, previous: string = name): ModelDocument {
  const entries = Object.entries(parametersOf(draft)).map(([k, v]): [string, unknown] => (k === previous ? [name, value] : [k, v]));
  if (!entries.some(([k]) => k === name)) entries.push([name, value]);
  return { ...draft, parameters: Object.fromEntries(entries) };
}

export function removeParameter(draft: ModelDocument, name: string): ModelDocument {
  return { ...draft, parameters: Object.fromEntries(Object.entries(parametersOf(draft)).filter(([k]) => k !== name)) };
}

/** Names already taken by a processor, a declared state or a parameter. */
export function takenNames(draft: ModelDocument): Set<string> {
  return new Set([
    ...processorsOf(draft).map((p) => p.name),
    ...statesOf(draft).map((s) => s.name),
    ...Object.keys(parametersOf(draft)),
  ]);
}

/** Set (or with `undefined`, remove) fields of a declared state; only a target keeps an actuator. */
export function setStateFields(draft: ModelDocument, name: string, fields: Record<string, FieldValue>): ModelDocument {
  return {
    ...draft,
    states: listOf(draft.states).map((s) => {
      if (!isNamed(s) || s.name !== name) return s;
      const next = withFields(s, fields);
      if (next.class !== "target") delete next.actuator;
      return next;
    }),
  };
}

const escaped = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");
// Comments of the equation language; the language has no strings, so the rest is code.
const COMMENT = /\/\/[^\n]*|\/\*[\s\S]*?(?:\*\/|$)/g;

/**
 * `code` with every whole identifier `from` (also in `mates.from`) made `to`; comments and calls
 * of a function of that name stay as they are. `renameIdentifier("a' = -a + ab;", "a", "b")` is
 * `"b' = -b + ab;"`.
 */
export function renameIdentifier(code: string, from: string, to: string): string {
  const word = new RegExp(`(?<![A-Za-z0-9_])${escaped(from)}(?![A-Za-z0-9_]|\\s*\\()`, "g");
  let out = "";
  let at = 0;
  for (const comment of code.matchAll(COMMENT)) {
    out += code.slice(at, comment.index).replace(word, to) + comment[0];
    at = comment.index + comment[0].length;
  }
  return out + code.slice(at).replace(word, to);
}

/** The layout with `to` placed where `from` was; `from` keeps its place while `keep` says it is still used. */
function renamedLayout(draft: ModelDocument, from: string, to: string, keep: boolean): ModelDocument {
  const layout = layoutOf(draft);
  if (!(from in layout)) return draft;
  const entries = Object.entries(layout).flatMap(([k, v]): [string, unknown][] => {
    if (k === to) return [];
    if (k !== from) return [[k, v]];
    return keep ? [[k, v], [to, v]] : [[to, v]];
  });
  return { ...draft, layout: Object.fromEntries(entries) };
}

/** Processor `from` called `to`, and its layout position with it (the schedule follows from the check). */
export function renameProcessor(draft: ModelDocument, from: string, to: string): ModelDocument {
  const renamed = mapProcessor(draft, from, (p) => ({ ...p, name: to }));
  return renamedLayout(renamed, from, to, statesOf(draft).some((s) => s.name === from));
}

/** State `from` called `to` everywhere: its declaration, reads (`mates.` too), writes, layout, code. */
export function renameState(draft: ModelDocument, from: string, to: string): ModelDocument {
  const entry = (e: unknown) => (e === from ? to : e === `mates.${from}` ? `mates.${to}` : e);
  const renamed = {
    ...draft,
    states: listOf(draft.states).map((s) => (isNamed(s) && s.name === from ? { ...s, name: to } : s)),
    processors: listOf(draft.processors).map((p) =>
      isMapping(p)
        ? {
            ...p,
            ...(Array.isArray(p.reads) ? { reads: listOf(p.reads).map(entry) } : {}),
            ...(Array.isArray(p.writes) ? { writes: listOf(p.writes).map(entry) } : {}),
            ...(typeof p.code === "string" ? { code: renameIdentifier(p.code, from, to) } : {}),
          }
        : p,
    ),
  };
  return renamedLayout(renamed, from, to, processorsOf(draft).some((p) => p.name === from));
}
