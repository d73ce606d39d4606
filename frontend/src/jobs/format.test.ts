import { describe, expect, it } from "vitest";
import { duration, errorMessage, formatNumber, formatSize, isAbort, paramText, parseTime, percent } from "./format";

describe("parseTime", () => {
  it("reads a time without a zone as UTC", () => {
    expect(parseTime("2026-03-01T10:00:00")?.toISOString()).toBe("2026-03-01T10:00:00.000Z");
  });
  it("keeps a zone that is given", () => {
    expect(parseTime("2026-03-01T10:00:00Z")?.toISOString()).toBe("2026-03-01T10:00:00.000Z");
    expect(parseTime("2026-03-01T10:00:00+02:00")?.toISOString()).toBe("2026-03-01T08:00:00.000Z");
  });
  it("is null for no time", () => {
    expect(parseTime(null)).toBeNull();
    expect(parseTime("")).toBeNull();
  });
});

describe("duration", () => {
  it("is the seconds between two times, to a tenth", () => {
    expect(duration("2026-03-01T10:00:00", "2026-03-01T10:00:03.25")).toBe("3.3 s");
    expect(duration("2026-03-01T10:00:00Z", "2026-03-01T10:01:00+00:00")).toBe("60.0 s");
  });
  it("is empty when either is missing", () => {
    expect(duration(null, "2026-03-01T10:00:00")).toBe("");
    expect(duration("2026-03-01T10:00:00", null)).toBe("");
  });
});

describe("formatSize", () => {
  it("writes bytes, kilobytes and megabytes", () => {
    expect(formatSize(0)).toBe("0 B");
    expect(formatSize(1023)).toBe("1023 B");
    expect(formatSize(1536)).toBe("1.5 KB");
    expect(formatSize(200 * 1024)).toBe("200.0 KB");
    expect(formatSize(3 * 1024 * 1024)).toBe("3.0 MB");
  });
});

describe("formatNumber", () => {
  it("writes integers as they are and others to the digits asked", () => {
    expect(formatNumber(3)).toBe("3");
    expect(formatNumber(2 / 3)).toBe("0.67");
    expect(formatNumber(2 / 3, 3)).toBe("0.667");
    expect(formatNumber(12.04, 1)).toBe("12.0");
  });
  it("writes a dash for no value", () => {
    expect(formatNumber(null)).toBe("–");
    expect(formatNumber(undefined)).toBe("–");
    expect(formatNumber(Number.NaN)).toBe("–");
  });
});

describe("percent", () => {
  it("rounds a fraction to a whole percentage; none is 0", () => {
    expect(percent(0.126)).toBe(13);
    expect(percent(1)).toBe(100);
    expect(percent(null)).toBe(0);
  });
});

describe("paramText", () => {
  it("joins lists and writes other values as they are", () => {
    expect(paramText(["python", "cpp"])).toBe("python, cpp");
    expect(paramText(12.5)).toBe("12.5");
    expect(paramText(true)).toBe("true");
    expect(paramText("penalty")).toBe("penalty");
  });
});

describe("errorMessage and isAbort", () => {
  it("shows an error's message, and anything else as text", () => {
    expect(errorMessage(new Error("the service answered 500"))).toBe("the service answered 500");
    expect(errorMessage("offline")).toBe("offline");
  });
  it("knows an aborted request from a failed one", () => {
    expect(isAbort(new DOMException("stopped", "AbortError"))).toBe(true);
    expect(isAbort(new Error("AbortError"))).toBe(false);
  });
});
