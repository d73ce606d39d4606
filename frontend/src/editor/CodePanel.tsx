// A processor's equations in CodeMirror 6, with the checker's diagnostics as lint marks at their
// line and column. Mounted once per processor (the parent keys it), so typing never re-creates it.
import { linter, lintGutter, setDiagnostics, type Diagnostic as Mark } from "@codemirror/lint";
import { EditorState, type Text } from "@codemirror/state";
import { EditorView, basicSetup } from "codemirror";
import { useEffect, useRef } from "react";
import type { Schemas } from "../api";
import { equationColours, equations } from "./equations";
import styles from "./CodePanel.module.css";

type Diagnostic = Schemas["Diagnostic"];

/** The offset of a checker place (1-based line and column) in `doc`, clamped to the present text. */
function offset(doc: Text, line: number, column: number | null | undefined): { at: number; end: number } {
  const l = doc.line(Math.min(Math.max(line, 1), doc.lines));
  return { at: Math.min(l.from + Math.max((column ?? 1) - 1, 0), l.to), end: l.to };
}

/** Checker diagnostics as CodeMirror's lint marks, one character wide where the line has one. */
function marks(diagnostics: Diagnostic[], doc: Text): Mark[] {
  return diagnostics.flatMap((d) => {
    if (!d.line) return [];
    const { at, end } = offset(doc, d.line, d.column);
    return [{ from: at, to: at < end ? at + 1 : at, severity: d.severity, message: `${d.code} ${d.message}` }];
  });
}

interface Props {
  name: string;
  code: string;
  diagnostics: Diagnostic[];
  /** A diagnostic picked from the list: the cursor goes to its place. */
  reveal: Diagnostic | null;
  onChange: (code: string) => void;
}

export default function CodePanel({ name, code, diagnostics, reveal, onChange }: Props) {
  const host = useRef<HTMLDivElement>(null);
  const view = useRef<EditorView | null>(null);
  const changed = useRef(onChange);
  useEffect(() => {
    changed.current = onChange;
  });

  useEffect(() => {
    const editor = new EditorView({
      parent: host.current ?? undefined,
      state: EditorState.create({
        doc: code,
        extensions: [
          basicSetup,
          equations,
          equationColours,
          linter(null), // diagnostics come from the service (setDiagnostics), not from a local source
          lintGutter(),
          EditorView.updateListener.of((update) => {
            if (update.docChanged) changed.current(update.state.doc.toString());
          }),
          EditorView.contentAttributes.of({ "aria-label": `code of ${name}` }),
        ],
      }),
    });
    view.current = editor;
    return () => {
      editor.destroy();
    };
    // eslint-disable-next-line react-hooks/exhaustive-deps -- created once; later text comes from typing
  }, []);

  useEffect(() => {
    const editor = view.current;
    if (editor) editor.dispatch(setDiagnostics(editor.state, marks(diagnostics, editor.state.doc)));
  }, [diagnostics]);

  useEffect(() => {
    const editor = view.current;
    if (!editor || !reveal?.line || reveal.processor !== name) return;
    const { at } = offset(editor.state.doc, reveal.line, reveal.column);
    editor.dispatch({ selection: { anchor: at }, scrollIntoView: true });
    editor.focus();
  }, [reveal, name]);

  return <div className={styles.code} ref={host} data-testid="code-editor" />;
}
