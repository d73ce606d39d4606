import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { reviewStatusStateValues } from "../client/schema.gen";
import { checkText, plural, REVIEW_STATES, timeText, valueText } from "./format";

function diagnostic(severity: Schemas["Diagnostic"]["severity"]): Schemas["Diagnostic"] {
  return { code: "X", message: "m", severity };
}

function check(...severities: Schemas["Diagnostic"]["severity"][]): Schemas["CheckResult"] {
  return { ok: !severities.includes("error"), diagnostics: severities.map(diagnostic), schedule: [] };
}

describe("valueText", () => {
  it("writes a value as JSON and an absent one as a dash", () => {
    expect(valueText(2.5)).toBe("2.5");
    expect(valueText("sensor")).toBe('"sensor"');
    expect(valueText(null)).toBe("null");
    expect(valueText({ range: [0, 1] })).toBe('{"range":[0,1]}');
    expect(valueText(undefined)).toBe("—");
  });
});

describe("timeText", () => {
  it("writes a time in the reader's locale, and text that is no time as it is", () => {
    const iso = "2024-05-06T07:08:09Z";
    expect(timeText(iso)).toBe(new Date(iso).toLocaleString());
    expect(timeText("soon")).toBe("soon");
  });
});

describe("plural", () => {
  it("adds an s but for one", () => {
    expect(plural(0, "error")).toBe("0 errors");
    expect(plural(1, "error")).toBe("1 error");
    expect(plural(2, "warning")).toBe("2 warnings");
  });
});

describe("checkText", () => {
  it("reads the list's verdict", () => {
    expect(checkText(true)).toBe("ok");
    expect(checkText(false)).toBe("errors");
    expect(checkText(null)).toBe("not checked");
  });

  it("counts the errors and warnings of a stored check, not its infos", () => {
    expect(checkText(false, check("error", "error", "warning"))).toBe("2 errors, 1 warning");
    expect(checkText(false, check("error"))).toBe("1 error");
    expect(checkText(true, check("warning", "warning"))).toBe("ok, 2 warnings");
    expect(checkText(true, check("info"))).toBe("ok");
    expect(checkText(true, check())).toBe("ok");
    expect(checkText(null, null)).toBe("not checked");
  });
});

describe("REVIEW_STATES", () => {
  it("has words for every review state of the service", () => {
    expect(Object.keys(REVIEW_STATES).sort()).toEqual([...reviewStatusStateValues].sort());
    expect(REVIEW_STATES.changes_requested).toBe("changes requested");
  });
});
