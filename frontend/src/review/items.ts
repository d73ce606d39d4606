// The service's diff of two revisions as the items the review shows (processors and states with
// what changed, code as diff rows), and which comments of the head revision sit under which item.
import type { Schemas } from "../api";
import { diffRows, wholeRows, type DiffRow } from "./unified";

export type Document = Schemas["RevisionPublic"]["document"];
export type Comment = Schemas["CommentPublic"];
export type ItemStatus = "added" | "changed" | "removed";

/** A field of an added or removed entry, shown as it is. */
export interface Field {
  field: string;
  value: unknown;
}

/** A state of the diff: what happened to it, its fields (added or removed), its changes (changed). */
export interface StateItem {
  name: string;
  status: ItemStatus;
  fields: Field[];
  changes: Schemas["FieldChange"][];
}

/** A processor of the diff: a state item with its code as diff rows. */
export interface ProcessorItem extends StateItem {
  rows: DiffRow[];
}

export interface DiffItems {
  processors: ProcessorItem[];
  states: StateItem[];
}

type Entry = Record<string, unknown>;

function isEntry(value: unknown): value is Entry & { name: string } {
  return typeof value === "object" && value !== null && typeof (value as Entry).name === "string";
}

/** The named entries of a document's section ("processors", "states") by name. The service
 * declares a document as any object (its shape is the model format's, checked by codegen), so
 * entries are taken only where they are objects with a name. */
export function byName(document: Document | null | undefined, section: string): Map<string, Entry> {
  const list = document?.[section];
  return new Map(Array.isArray(list) ? list.filter(isEntry).map((entry) => [entry.name, entry]) : []);
}

/** Fields of an added or removed entry, shown as they are (without its name and code). */
function fieldsOf(entry: Entry | undefined): Field[] {
  if (!entry) return [];
  return Object.entries(entry)
    .filter(([key]) => key !== "name" && key !== "code")
    .map(([field, value]) => ({ field, value }));
}

/** Processors and states of the diff, each added, changed or removed (in that order). */
export function diffItems(diff: Schemas["Diff"], baseDoc: Document, headDoc: Document): DiffItems {
  const oldP = byName(baseDoc, "processors");
  const newP = byName(headDoc, "processors");
  const processors: ProcessorItem[] = [
    ...diff.processors.added.map((name) => ({
      name,
      status: "added" as const,
      fields: fieldsOf(newP.get(name)),
      changes: [],
      rows: wholeRows(newP.get(name)?.code, "add"),
    })),
    ...diff.processors.changed.map((p) => ({
      name: p.name,
      status: "changed" as const,
      fields: [],
      changes: p.changes,
      rows: diffRows(p.code_diff),
    })),
    ...diff.processors.removed.map((name) => ({
      name,
      status: "removed" as const,
      fields: fieldsOf(oldP.get(name)),
      changes: [],
      rows: wholeRows(oldP.get(name)?.code, "del"),
    })),
  ];
  const oldS = byName(baseDoc, "states");
  const newS = byName(headDoc, "states");
  const states: StateItem[] = [
    ...diff.states.added.map((name) => ({
      name,
      status: "added" as const,
      fields: fieldsOf(newS.get(name)),
      changes: [],
    })),
    ...diff.states.changed.map((s) => ({ name: s.name, status: "changed" as const, fields: [], changes: s.changes })),
    ...diff.states.removed.map((name) => ({
      name,
      status: "removed" as const,
      fields: fieldsOf(oldS.get(name)),
      changes: [],
    })),
  ];
  return { processors, states };
}

/** Comments by the item that shows them; `rest` are those on no item of the diff (the panel's). */
export interface PlacedComments {
  byProcessor: Map<string, Comment[]>;
  byState: Map<string, Comment[]>;
  rest: Comment[];
}

/** Where each comment of the head revision is shown: under its processor if the diff shows that
 * processor (not removed), under its state likewise, else in the panel (also all, without a diff). */
export function placeComments(items: DiffItems | null, comments: readonly Comment[]): PlacedComments {
  const processors = new Set(items?.processors.filter((p) => p.status !== "removed").map((p) => p.name));
  const states = new Set(items?.states.filter((s) => s.status !== "removed").map((s) => s.name));
  const byProcessor = new Map<string, Comment[]>();
  const byState = new Map<string, Comment[]>();
  const rest: Comment[] = [];
  const put = (map: Map<string, Comment[]>, key: string, comment: Comment) =>
    map.set(key, [...(map.get(key) ?? []), comment]);
  for (const c of comments) {
    if (c.processor && processors.has(c.processor)) put(byProcessor, c.processor, c);
    else if (!c.processor && c.state && states.has(c.state)) put(byState, c.state, c);
    else rest.push(c);
  }
  return { byProcessor, byState, rest };
}

/** A parameter of the diff: its value before (not for an added one) and after (not for a removed one). */
export interface ParameterRow {
  name: string;
  status: ItemStatus;
  old?: unknown;
  new?: unknown;
}

/** The parameters of the diff as rows: added, changed, then removed. */
export function parameterRows(parameters: Schemas["ParametersDiff"]): ParameterRow[] {
  return [
    ...Object.entries(parameters.added).map(([name, value]) => ({ name, status: "added" as const, new: value })),
    ...parameters.changed.map((c) => ({ name: c.field, status: "changed" as const, old: c.old, new: c.new })),
    ...Object.entries(parameters.removed).map(([name, value]) => ({ name, status: "removed" as const, old: value })),
  ];
}

const STATUSES: readonly ItemStatus[] = ["added", "changed", "removed"];

/** The diff in one line, for a diff that changes more than the layout:
 * "processors: 1 changed · states: 1 added · parameters: 1 changed · layout changed too". */
export function diffSummary(diff: Schemas["Diff"], items: DiffItems): string {
  const parts: string[] = [];
  const sections: [string, readonly StateItem[]][] = [
    ["processors", items.processors],
    ["states", items.states],
  ];
  for (const [label, list] of sections) {
    const count = (status: ItemStatus) => list.filter((i) => i.status === status).length;
    const words = STATUSES.filter((s) => count(s)).map((s) => `${count(s)} ${s}`);
    if (words.length) parts.push(`${label}: ${words.join(", ")}`);
  }
  const p = diff.parameters;
  const parameters = Object.keys(p.added).length + p.changed.length + Object.keys(p.removed).length;
  if (parameters) parts.push(`parameters: ${parameters} changed`);
  if (diff.other.length) parts.push(`other fields: ${diff.other.map((o) => o.field).join(", ")}`);
  if (diff.layout_changed) parts.push("layout changed too");
  return parts.join(" · ");
}
