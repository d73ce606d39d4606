// What the status line says of the draft: exactly one of checked ok, errors (how many), refused by
// the service (why), not connected (reconnecting), unsaved; and "checking" until the first answer.
// A verdict of the checker is only shown for a draft the service took and checked.
import type { Connection, ShownCheck } from "./live";

export type DraftStatusKind = "ok" | "errors" | "refused" | "offline" | "unsaved" | "checking";

export interface DraftStatus {
  kind: DraftStatusKind;
  /** What the line says; for "ok", "errors" and "unsaved" the checker's verdict follows it. */
  text: string;
}

/** What the draft's state is, the most urgent first. */
export interface DraftFacts {
  connection: Connection;
  check: ShownCheck | null;
  /** Why the service refused the latest draft sent to the checker, or the last save. */
  refused: string | null;
  /** The draft differs from the revision it was saved or loaded as. */
  dirty: boolean;
}

export function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? "" : "s"}`;
}

/** What the checker said: "ok", "2 errors", with its warnings: "ok, 1 warning". */
export function verdict(check: ShownCheck): string {
  const errors = check.diagnostics.filter((d) => d.severity === "error").length;
  const warnings = check.diagnostics.filter((d) => d.severity === "warning").length;
  return `${errors ? plural(errors, "error") : "ok"}${warnings ? `, ${plural(warnings, "warning")}` : ""}`;
}

export function draftStatus({ connection, check, refused, dirty }: DraftFacts): DraftStatus {
  if (connection.state === "refused") return { kind: "refused", text: `refused by the service: ${connection.detail ?? "no reason given"}` };
  if (connection.state !== "live") {
    const how = connection.state === "reconnecting" ? "reconnecting" : connection.state === "connecting" ? "connecting" : "closed";
    return { kind: "offline", text: `not connected (${how})` };
  }
  if (refused) return { kind: "refused", text: `refused by the service: ${refused}` };
  if (!check) return { kind: "checking", text: "checking" };
  if (check.diagnostics.some((d) => d.severity === "error")) return { kind: "errors", text: "checked:" };
  if (dirty) return { kind: "unsaved", text: "unsaved, checked" };
  return { kind: "ok", text: "checked" };
}
