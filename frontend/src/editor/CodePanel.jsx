// A processor's equations in CodeMirror 6, with the checker's diagnostics as lint marks at their
// line and column. Mounted once per processor (the parent keys it), so typing never re-creates it.
import { linter, lintGutter, setDiagnostics } from "@codemirror/lint";
import { EditorState } from "@codemirror/state";
import { EditorView, basicSetup } from "codemirror";
import { useEffect, useRef } from "react";
import { equations } from "./equations";

/** Checker diagnostics (1-based line and column) as CodeMirror's, clamped to the present text. */
function marks(diagnostics, doc) {
  return diagnostics
    .filter((d) => d.line)
    .map((d) => {
      const line = doc.line(Math.min(Math.max(d.line, 1), doc.lines));
      const from = Math.min(line.from + Math.max((d.column || 1) - 1, 0), line.to);
      const to = from < line.to ? from + 1 : from;
      return { from, to, severity: d.severity === "info" ? "info" : d.severity, message: `${d.code} ${d.message}` };
    });
}

export default function CodePanel({ name, code, diagnostics, reveal, onChange }) {
  const host = useRef(null);
  const view = useRef(null);
  const changed = useRef(onChange);
  changed.current = onChange;

  useEffect(() => {
    const editor = new EditorView({
      parent: host.current,
      state: EditorState.create({
        doc: code,
        extensions: [
          basicSetup,
          equations,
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
    return () => editor.destroy();
    // eslint-disable-next-line react-hooks/exhaustive-deps -- created once; later text comes from typing
  }, []);

  useEffect(() => {
    const editor = view.current;
    if (editor) editor.dispatch(setDiagnostics(editor.state, marks(diagnostics, editor.state.doc)));
  }, [diagnostics]);

  // A diagnostic picked from the list: the cursor goes to its place.
  useEffect(() => {
    const editor = view.current;
    if (!editor || !reveal || reveal.processor !== name) return;
    const doc = editor.state.doc;
    const line = doc.line(Math.min(Math.max(reveal.line, 1), doc.lines));
    const at = Math.min(line.from + Math.max((reveal.column || 1) - 1, 0), line.to);
    editor.dispatch({ selection: { anchor: at }, scrollIntoView: true });
    editor.focus();
  }, [reveal, name]);

  return <div className="dd-code" ref={host} data-testid="code-editor" />;
}
