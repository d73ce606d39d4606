// Edits of a model draft (codegen/document.py's format). Each returns a new document and leaves
// the one it was given as it was, so that React sees every change and a failed save keeps the draft.

export const PROCESSOR_KINDS = [
  "sensor_filter",
  "higher_activation",
  "elementary_activation",
  "elementary_target",
];
export const STATE_CLASSES = ["sensor_var", "activation", "target"];

const processorsOf = (draft) => (Array.isArray(draft.processors) ? draft.processors : []);
const statesOf = (draft) => (Array.isArray(draft.states) ? draft.states : []);
const listOf = (value) => (Array.isArray(value) ? value : []);
export const isMapping = (value) => value !== null && typeof value === "object" && !Array.isArray(value);
/** The draft's editor positions, `{}` where a broken document has something else there. */
export const layoutOf = (draft) => (isMapping(draft.layout) ? draft.layout : {});

/** The processor called `name`, or undefined. */
export function findProcessor(draft, name) {
  return processorsOf(draft).find((p) => p && p.name === name);
}

function mapProcessor(draft, name, change) {
  return {
    ...draft,
    processors: processorsOf(draft).map((p) => (p && p.name === name ? change(p) : p)),
  };
}

export function setCode(draft, name, code) {
  return mapProcessor(draft, name, (p) => ({ ...p, code }));
}

/** Set (or with `undefined`, remove) one field of a processor: kind, behavior, level, doc. */
export function setProcessorField(draft, name, field, value) {
  return mapProcessor(draft, name, (p) => {
    const next = { ...p };
    if (value === undefined) delete next[field];
    else next[field] = value;
    return next;
  });
}

/** `state` (a name, or `mates.NAME`) read by processor `name`; nothing changes if it is read already. */
export function addRead(draft, name, state) {
  return mapProcessor(draft, name, (p) =>
    listOf(p.reads).includes(state) ? p : { ...p, reads: [...listOf(p.reads), state] },
  );
}

export function addWrite(draft, name, state) {
  return mapProcessor(draft, name, (p) =>
    listOf(p.writes).includes(state) ? p : { ...p, writes: [...listOf(p.writes), state] },
  );
}

export function removeRead(draft, name, state) {
  return mapProcessor(draft, name, (p) => ({ ...p, reads: listOf(p.reads).filter((r) => r !== state) }));
}

export function removeWrite(draft, name, state) {
  return mapProcessor(draft, name, (p) => ({ ...p, writes: listOf(p.writes).filter((w) => w !== state) }));
}

function withoutLayout(draft, name) {
  if (!(name in layoutOf(draft))) return draft;
  const { [name]: _gone, ...layout } = draft.layout;
  return { ...draft, layout };
}

export function removeProcessor(draft, name) {
  return withoutLayout({ ...draft, processors: processorsOf(draft).filter((p) => !p || p.name !== name) }, name);
}

/** The state's declaration goes, and so do the reads (also `mates.NAME`) and writes of it. */
export function removeState(draft, name) {
  const gone = (entry) => entry === name || entry === `mates.${name}`;
  return withoutLayout(
    {
      ...draft,
      states: statesOf(draft).filter((s) => !s || s.name !== name),
      processors: processorsOf(draft).map((p) =>
        p && (listOf(p.reads).some(gone) || listOf(p.writes).some(gone))
          ? { ...p, reads: listOf(p.reads).filter((r) => !gone(r)), writes: listOf(p.writes).filter((w) => !gone(w)) }
          : p,
      ),
    },
    name,
  );
}

/** A new processor; elementary kinds belong to a behavior of their own name until the user says otherwise. */
export function addProcessor(draft, name, kind, position) {
  const processor = { name, kind, reads: [], writes: [], code: "" };
  if (kind === "higher_activation") processor.level = 1;
  if (kind.startsWith("elementary_")) processor.behavior = name;
  return setPositions({ ...draft, processors: [...processorsOf(draft), processor] }, position ? { [name]: position } : {});
}

/** A new state; a target is bound to `actuator`. */
export function addState(draft, name, stateClass, actuator, position) {
  const state = { name, class: stateClass };
  if (stateClass === "target" && actuator) state.actuator = actuator;
  return setPositions({ ...draft, states: [...statesOf(draft), state] }, position ? { [name]: position } : {});
}

/** Editor positions `{name: [x, y]}` into the draft's layout, rounded to whole pixels. */
export function setPositions(draft, positions) {
  const entries = Object.entries(positions);
  if (!entries.length) return draft;
  const layout = { ...layoutOf(draft) };
  for (const [name, [x, y]] of entries) layout[name] = [Math.round(x), Math.round(y)];
  return { ...draft, layout };
}

/** Set parameter `name` to `value`; with `previous` given and different, the parameter is renamed in place. */
export function setParameter(draft, name, value, previous = name) {
  const entries = Object.entries(isMapping(draft.parameters) ? draft.parameters : {}).map(([k, v]) => (k === previous ? [name, value] : [k, v]));
  if (!entries.some(([k]) => k === name)) entries.push([name, value]);
  return { ...draft, parameters: Object.fromEntries(entries) };
}

export function removeParameter(draft, name) {
  const { [name]: _gone, ...parameters } = isMapping(draft.parameters) ? draft.parameters : {};
  return { ...draft, parameters };
}

/** Names already taken by a processor, a declared state or a parameter. */
export function takenNames(draft) {
  return new Set([
    ...processorsOf(draft).map((p) => p && p.name),
    ...statesOf(draft).map((s) => s && s.name),
    ...Object.keys(isMapping(draft.parameters) ? draft.parameters : {}),
  ]);
}

/** Set (or with `undefined`, remove) fields of a declared state; only a target keeps an actuator. */
export function setStateFields(draft, name, fields) {
  return {
    ...draft,
    states: statesOf(draft).map((s) => {
      if (s?.name !== name) return s;
      const next = { ...s, ...fields };
      for (const [k, v] of Object.entries(fields)) if (v === undefined) delete next[k];
      if (next.class !== "target") delete next.actuator;
      return next;
    }),
  };
}

const escaped = (text) => text.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");
// Comments of the equation language; the language has no strings, so the rest is code.
const COMMENT = /\/\/[^\n]*|\/\*[\s\S]*?(?:\*\/|$)/g;

/**
 * `code` with every whole identifier `from` (also in `mates.from`) made `to`; comments and calls
 * of a function of that name stay as they are. `renameIdentifier("a' = -a + ab;", "a", "b")` is
 * `"b' = -b + ab;"`.
 */
export function renameIdentifier(code, from, to) {
  if (typeof code !== "string") return code;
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
function renamedLayout(draft, from, to, keep) {
  const layout = layoutOf(draft);
  if (!(from in layout)) return draft;
  const entries = Object.entries(layout).flatMap(([k, v]) => {
    if (k === to) return [];
    if (k !== from) return [[k, v]];
    return keep ? [[k, v], [to, v]] : [[to, v]];
  });
  return { ...draft, layout: Object.fromEntries(entries) };
}

/** Processor `from` called `to`, and its layout position with it (the schedule follows from the check). */
export function renameProcessor(draft, from, to) {
  const renamed = mapProcessor(draft, from, (p) => ({ ...p, name: to }));
  return renamedLayout(renamed, from, to, statesOf(draft).some((s) => s?.name === from));
}

/** State `from` called `to` everywhere: its declaration, reads (`mates.` too), writes, layout, code. */
export function renameState(draft, from, to) {
  const entry = (e) => (e === from ? to : e === `mates.${from}` ? `mates.${to}` : e);
  const renamed = {
    ...draft,
    states: statesOf(draft).map((s) => (s?.name === from ? { ...s, name: to } : s)),
    processors: processorsOf(draft).map((p) =>
      p && typeof p === "object"
        ? {
            ...p,
            ...(Array.isArray(p.reads) ? { reads: p.reads.map(entry) } : {}),
            ...(Array.isArray(p.writes) ? { writes: p.writes.map(entry) } : {}),
            ...(typeof p.code === "string" ? { code: renameIdentifier(p.code, from, to) } : {}),
          }
        : p,
    ),
  };
  return renamedLayout(renamed, from, to, processorsOf(draft).some((p) => p?.name === from));
}
