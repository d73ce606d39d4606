// Form fields of the side panels that change the draft when they are left (or Enter is pressed),
// not on every key, so that the checker gets one draft per edit.
import { useState } from "react";

/**
 * A text field; `onCommit(text)` may answer why the text is refused (then the draft stays as it
 * was and the reason is shown), else nothing. `multiline` makes it a textarea, committed when left.
 */
export function LazyField({ label, value, onCommit, multiline = false, ...rest }) {
  const [text, setText] = useState(value ?? "");
  const [problem, setProblem] = useState(null);
  const commit = () => {
    if (text === (value ?? "")) {
      setProblem(null);
      return;
    }
    setProblem(onCommit(text) || null);
  };
  const Input = multiline ? "textarea" : "input";
  return (
    <label className={multiline ? "dd-wide" : undefined}>
      {label}
      <Input
        aria-label={label}
        value={text}
        onChange={(e) => setText(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => {
          if (e.key !== "Enter" || (multiline && !(e.ctrlKey || e.metaKey))) return;
          e.preventDefault();
          commit();
        }}
        {...rest}
      />
      {problem && (
        <span className="error" role="alert">
          {problem}
        </span>
      )}
    </label>
  );
}
