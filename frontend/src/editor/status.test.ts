import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import type { Connection, ShownCheck } from "./live";
import { draftStatus, verdict, type DraftFacts } from "./status";

const live: Connection = { state: "live", detail: null };
const diagnostic = (severity: "error" | "warning"): Schemas["Diagnostic"] => ({
  severity,
  code: "E020",
  message: "…",
  processor: null,
  state: null,
  line: null,
  column: null,
});
const checked = (...severities: ("error" | "warning")[]): ShownCheck => ({
  ok: !severities.includes("error"),
  diagnostics: severities.map(diagnostic),
  schedule: [],
});
const facts = (more: Partial<DraftFacts>): DraftFacts => ({ connection: live, check: checked(), refused: null, dirty: false, ...more });

describe("the status line", () => {
  it("says checked ok only of a saved draft the service took and checked without errors", () => {
    expect(draftStatus(facts({}))).toEqual({ kind: "ok", text: "checked" });
    expect(draftStatus(facts({ dirty: true }))).toEqual({ kind: "unsaved", text: "unsaved, checked" });
    expect(draftStatus(facts({ check: checked("error", "warning"), dirty: true })).kind).toBe("errors");
    expect(draftStatus(facts({ check: null })).kind).toBe("checking");
  });

  it("never says ok of a draft the service refused, or without a connection", () => {
    expect(draftStatus(facts({ refused: "processor goalie: code of 1000000 characters" }))).toEqual({
      kind: "refused",
      text: "refused by the service: processor goalie: code of 1000000 characters",
    });
    const lost = { state: "reconnecting", detail: "attempt 2" } as const;
    expect(draftStatus(facts({ connection: lost, refused: "x" }))).toEqual({ kind: "offline", text: "not connected (reconnecting)" });
    expect(draftStatus(facts({ connection: { state: "connecting", detail: null } })).kind).toBe("offline");
    expect(draftStatus(facts({ connection: { state: "refused", detail: "403: no access" } }))).toEqual({
      kind: "refused",
      text: "refused by the service: 403: no access",
    });
  });

  it("counts errors and warnings", () => {
    expect(verdict(checked())).toBe("ok");
    expect(verdict(checked("error", "error", "warning"))).toBe("2 errors, 1 warning");
    expect(verdict(checked("warning"))).toBe("ok, 1 warning");
  });
});
