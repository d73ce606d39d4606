// The undo history of an open model: snapshots of the whole document, so that every kind of edit
// (graph, code, fields, renames, moves, an auto-layout) is undone the same way. A step may carry a
// `group`: steps of the same group that follow each other closely are one (typing in the code
// editor), and the history keeps at most `depth` steps back.

/** Steps back, oldest first; the document shown; steps undone, the next redo first. */
export interface History<T> {
  readonly past: readonly T[];
  readonly present: T;
  readonly future: readonly T[];
  /** The group and time of the present step, which a following step of that group may join. */
  readonly open: { readonly group: string; readonly at: number } | null;
}

/** How a step joins the history: its group (none: a step of its own) and when it happened (ms). */
export interface Step {
  group?: string;
  at: number;
}

export const DEPTH = 200;
/** Edits of the same group within this long of the previous one are one step. */
export const COALESCE_MS = 1500;

export function start<T>(present: T): History<T> {
  return { past: [], present, future: [], open: null };
}

/** `next` as the present document; a step of the open group joins the present step. */
export function record<T>(history: History<T>, next: T, { group, at }: Step, depth: number = DEPTH): History<T> {
  if (next === history.present) return history;
  const open = group === undefined ? null : { group, at };
  const joins = group !== undefined && history.open?.group === group && at - history.open.at <= COALESCE_MS;
  if (joins) return { past: history.past, present: next, future: [], open };
  return { past: [...history.past, history.present].slice(-depth), present: next, future: [], open };
}

export const canUndo = <T>(history: History<T>): boolean => history.past.length > 0;
export const canRedo = <T>(history: History<T>): boolean => history.future.length > 0;

/** The step before; the history as it is when there is none. */
export function undo<T>(history: History<T>): History<T> {
  if (!canUndo(history)) return history;
  return {
    past: history.past.slice(0, -1),
    present: history.past[history.past.length - 1],
    future: [history.present, ...history.future],
    open: null,
  };
}

/** The step undone last, again; the history as it is when there is none. */
export function redo<T>(history: History<T>): History<T> {
  if (!canRedo(history)) return history;
  return {
    past: [...history.past, history.present],
    present: history.future[0],
    future: history.future.slice(1),
    open: null,
  };
}
