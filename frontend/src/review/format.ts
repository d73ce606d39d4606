// How values of a review read: document values as JSON (floats like 2.0 kept), times, check verdicts.
import type { Schemas } from "../api";

export type ReviewState = Schemas["ReviewStatus"]["state"];

/** A document value for the reader: JSON, `2.0` staying `2.0` (okKeepingFloats in api.ts); "—" if absent. */
export function valueText(value: unknown): string {
  if (value === undefined) return "—";
  return JSON.stringify(value);
}

/** A service time (ISO 8601) in the reader's locale; the text itself if it is no time. */
export function timeText(iso: string): string {
  const date = new Date(iso);
  return Number.isNaN(date.getTime()) ? iso : date.toLocaleString();
}

/** The review states as words. */
export const REVIEW_STATES: Readonly<Record<ReviewState, string>> = {
  open: "open",
  approved: "approved",
  changes_requested: "changes requested",
};

/** plural(1, "error") -> "1 error", plural(2, "error") -> "2 errors". */
export function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? "" : "s"}`;
}

/** The checker's verdict stored with a revision: from the list (`ok` only) or the detail (`check`). */
export function checkText(ok: boolean | null, check?: Schemas["CheckResult"] | null): string {
  if (check) {
    const errors = check.diagnostics.filter((d) => d.severity === "error").length;
    const warnings = check.diagnostics.filter((d) => d.severity === "warning").length;
    const text = errors ? plural(errors, "error") : "ok";
    return warnings ? `${text}, ${plural(warnings, "warning")}` : text;
  }
  return ok === true ? "ok" : ok === false ? "errors" : "not checked";
}
