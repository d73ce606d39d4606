// The service's diff of two revisions as the items the review shows (processors and states with
// what changed, code as diff rows), and which comments of the head revision sit under which item.
import { diffRows, wholeRows } from "./unified";

function byName(document, section) {
  const list = Array.isArray(document?.[section]) ? document[section] : [];
  return new Map(list.filter((item) => item && typeof item === "object").map((item) => [item.name, item]));
}

/** Fields of an added or removed entry, shown as they are (without its name and code). */
function fieldsOf(entry) {
  if (!entry || typeof entry !== "object") return [];
  return Object.entries(entry)
    .filter(([key]) => key !== "name" && key !== "code")
    .map(([field, value]) => ({ field, value }));
}

/** Processors and states of the diff: {name, status: added|removed|changed, fields, changes, rows}. */
export function diffItems(diff, baseDoc, headDoc) {
  const oldP = byName(baseDoc, "processors");
  const newP = byName(headDoc, "processors");
  const processors = [
    ...diff.processors.added.map((name) => ({
      name,
      status: "added",
      fields: fieldsOf(newP.get(name)),
      changes: [],
      rows: wholeRows(newP.get(name)?.code, "add"),
    })),
    ...diff.processors.changed.map((p) => ({
      name: p.name,
      status: "changed",
      fields: [],
      changes: p.changes,
      rows: diffRows(p.code_diff),
    })),
    ...diff.processors.removed.map((name) => ({
      name,
      status: "removed",
      fields: fieldsOf(oldP.get(name)),
      changes: [],
      rows: wholeRows(oldP.get(name)?.code, "del"),
    })),
  ];
  const oldS = byName(baseDoc, "states");
  const newS = byName(headDoc, "states");
  const states = [
    ...diff.states.added.map((name) => ({ name, status: "added", fields: fieldsOf(newS.get(name)), changes: [] })),
    ...diff.states.changed.map((s) => ({ name: s.name, status: "changed", fields: [], changes: s.changes })),
    ...diff.states.removed.map((name) => ({
      name,
      status: "removed",
      fields: fieldsOf(oldS.get(name)),
      changes: [],
    })),
  ];
  return { processors, states };
}

/** Comments by the item that shows them; `rest` are those on no item of the diff (the panel's). */
export function placeComments(items, comments) {
  const processors = new Map(items.processors.filter((p) => p.status !== "removed").map((p) => [p.name, p]));
  const states = new Set(items.states.filter((s) => s.status !== "removed").map((s) => s.name));
  const byProcessor = new Map();
  const byState = new Map();
  const rest = [];
  const put = (map, key, comment) => map.set(key, [...(map.get(key) || []), comment]);
  for (const c of comments) {
    if (c.processor && processors.has(c.processor)) put(byProcessor, c.processor, c);
    else if (!c.processor && c.state && states.has(c.state)) put(byState, c.state, c);
    else rest.push(c);
  }
  return { byProcessor, byState, rest };
}
