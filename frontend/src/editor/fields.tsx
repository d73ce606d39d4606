// Form fields of the side panels that change the draft when they are left (or Enter is pressed),
// not on every key, so that the checker gets one draft per edit.
import { useState, type KeyboardEvent } from "react";
import styles from "./SidePanel.module.css";

interface Props {
  label: string;
  value: string | undefined;
  /** Answers why the text is refused (then the draft stays as it was and the reason is shown), else null. */
  onCommit: (text: string) => string | null;
  /** A textarea, committed when left (or with Ctrl+Enter). */
  multiline?: boolean;
  type?: "number";
  min?: string;
  maxLength?: number;
  placeholder?: string;
  list?: string;
}

/** A text field whose `onCommit(text)` runs when it is left or Enter is pressed, if the text changed. */
export function LazyField({ label, value, onCommit, multiline = false, ...rest }: Props) {
  const [text, setText] = useState(value ?? "");
  const [problem, setProblem] = useState<string | null>(null);
  const commit = () => {
    setProblem(text === (value ?? "") ? null : onCommit(text));
  };
  const common = {
    "aria-label": label,
    value: text,
    onBlur: commit,
    onKeyDown: (e: KeyboardEvent) => {
      if (e.key !== "Enter" || (multiline && !(e.ctrlKey || e.metaKey))) return;
      e.preventDefault();
      commit();
    },
  };
  return (
    <label className={multiline ? styles.wide : undefined}>
      {label}
      {multiline ? (
        <textarea
          {...common}
          maxLength={rest.maxLength}
          onChange={(e) => {
            setText(e.target.value);
          }}
        />
      ) : (
        <input
          {...common}
          {...rest}
          onChange={(e) => {
            setText(e.target.value);
          }}
        />
      )}
      {problem && (
        <span className="error" role="alert">
          {problem}
        </span>
      )}
    </label>
  );
}
