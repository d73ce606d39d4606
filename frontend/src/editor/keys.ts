// The editor's keyboard commands. Inside a text field (the code editor, the side panels' inputs)
// the keys keep what the field does with them (CodeMirror's own undo for text, the browser's copy
// of selected text); only Ctrl+S saves from everywhere.
import { useEffect, useRef } from "react";

export type Command = "undo" | "redo" | "save" | "selectAll" | "copy" | "cut" | "paste" | "duplicate";

/** What a key event needs to say which command it is. */
export interface Keystroke {
  key: string;
  ctrlKey: boolean;
  metaKey: boolean;
  shiftKey: boolean;
  altKey: boolean;
}

const PLAIN: Partial<Record<string, Command>> = {
  z: "undo",
  y: "redo",
  a: "selectAll",
  c: "copy",
  x: "cut",
  v: "paste",
  d: "duplicate",
};

/** The command of a keystroke (Ctrl, or ⌘ on a Mac), or null; `inText`: it went to a text field. */
export function commandOf(stroke: Keystroke, inText: boolean): Command | null {
  if (!(stroke.ctrlKey || stroke.metaKey) || stroke.altKey) return null;
  const key = stroke.key.toLowerCase();
  if (key === "s" && !stroke.shiftKey) return "save";
  if (inText) return null;
  if (key === "z" && stroke.shiftKey) return "redo";
  return stroke.shiftKey ? null : (PLAIN[key] ?? null);
}

const NOT_TEXT = new Set(["checkbox", "radio", "button", "submit", "reset", "range", "color", "file"]);

/** Whether an event's target takes text: a text input, a textarea, a select, or editable content (CodeMirror). */
export function isTextTarget(target: EventTarget | null): boolean {
  if (target instanceof HTMLInputElement) return !NOT_TEXT.has(target.type);
  if (!(target instanceof HTMLElement)) return false;
  return target.isContentEditable || target.tagName === "TEXTAREA" || target.tagName === "SELECT";
}

/** Run `run(command)` for the editor's keys pressed anywhere on the page while it is mounted; the
 * browser's own action for the key is kept when `run` answers false (Ctrl+C with nothing selected). */
export function useCommandKeys(run: (command: Command) => boolean) {
  const latest = useRef(run);
  useEffect(() => {
    latest.current = run;
  });
  useEffect(() => {
    const onKey = (event: KeyboardEvent) => {
      const command = commandOf(event, isTextTarget(event.target));
      if (command !== null && latest.current(command)) event.preventDefault();
    };
    window.addEventListener("keydown", onKey);
    return () => {
      window.removeEventListener("keydown", onKey);
    };
  }, []);
}
