// How values of a review read: document values as JSON (floats like 2.0 kept), times, check verdicts.

/** A document value for the reader: JSON, `2.0` staying `2.0` (see editor/json.js); "—" if absent. */
export function valueText(value) {
  if (value === undefined) return "—";
  return JSON.stringify(value);
}

export function timeText(iso) {
  const date = new Date(iso);
  return Number.isNaN(date.getTime()) ? String(iso) : date.toLocaleString();
}

export const REVIEW_STATES = { open: "open", approved: "approved", changes_requested: "changes requested" };

export function plural(n, word) {
  return `${n} ${word}${n === 1 ? "" : "s"}`;
}

/** The checker's verdict stored with a revision: from the list (`ok` only) or the detail (`check`). */
export function checkText(ok, check) {
  if (check) {
    const errors = check.diagnostics.filter((d) => d.severity === "error").length;
    const warnings = check.diagnostics.filter((d) => d.severity === "warning").length;
    const text = errors ? plural(errors, "error") : "ok";
    return warnings ? `${text}, ${plural(warnings, "warning")}` : text;
  }
  return ok === true ? "ok" : ok === false ? "errors" : "not checked";
}

/** The item a comment is anchored to, as words: "processor goalie, line 3", "state a_keep". */
export function anchorText(comment) {
  if (comment.processor) return `processor ${comment.processor}${comment.line ? `, line ${comment.line}` : ""}`;
  if (comment.state) return `state ${comment.state}`;
  return "the revision";
}
