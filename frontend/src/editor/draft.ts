// The draft of an open model and its undo history (history.ts). Every change of the draft goes
// through `set`; undo and redo put an earlier snapshot in its place. `draftRef` is the present draft
// at once (before React renders), for the live check and saving, which read it between renders.
import { useCallback, useRef, useState } from "react";
import type { ModelDocument } from "./document";
import * as history from "./history";

/**
 * {draft, draftRef, codeKey, canUndo, canRedo, set, load, undo, redo}. `codeKey` changes whenever
 * the draft is replaced rather than edited (loaded, undone, redone), so that the editors that keep
 * text of their own (the code editor, the side panels' fields) are made anew from the draft.
 */
export function useDraft() {
  const [shown, setShown] = useState<history.History<ModelDocument> | null>(null);
  const current = useRef<history.History<ModelDocument> | null>(null);
  const draftRef = useRef<ModelDocument | null>(null);
  const [codeKey, setCodeKey] = useState(0);

  const apply = useCallback((next: history.History<ModelDocument>, replaced: boolean) => {
    current.current = next;
    draftRef.current = next.present;
    setShown(next);
    if (replaced) setCodeKey((k) => k + 1);
  }, []);

  /** The draft changed by `edit`, one step of the history (joining the step before of the same
   * `group`); false if `edit` left it as it was. */
  const set = useCallback(
    (edit: (draft: ModelDocument) => ModelDocument, group?: string): boolean => {
      const now = current.current;
      if (now === null) return false;
      const next = edit(now.present);
      if (next === now.present) return false;
      apply(history.record(now, next, { group, at: performance.now() }), false);
      return true;
    },
    [apply],
  );
  /** A document as the draft in place of whatever was there, itself undoable (after a load of the head). */
  const replace = useCallback(
    (next: ModelDocument) => {
      apply(current.current ? history.record(current.current, next, { at: performance.now() }) : history.start(next), true);
    },
    [apply],
  );
  /** The model as opened: a history of its own. */
  const load = useCallback(
    (document: ModelDocument) => {
      apply(history.start(document), true);
    },
    [apply],
  );
  /** Undo one step; true if there was one. */
  const undo = useCallback((): boolean => {
    const now = current.current;
    if (now === null || !history.canUndo(now)) return false;
    apply(history.undo(now), true);
    return true;
  }, [apply]);
  /** Redo the step undone last; true if there was one. */
  const redo = useCallback((): boolean => {
    const now = current.current;
    if (now === null || !history.canRedo(now)) return false;
    apply(history.redo(now), true);
    return true;
  }, [apply]);

  return {
    draft: shown?.present ?? null,
    draftRef,
    codeKey,
    canUndo: shown !== null && history.canUndo(shown),
    canRedo: shown !== null && history.canRedo(shown),
    set,
    replace,
    load,
    undo,
    redo,
  };
}
