// The browsers that keep floats (JSON.rawJSON): a stand-in for it here, where Node 20 lacks it.
import { describe, expect, it, vi } from "vitest";

const raw = vi.hoisted(() => {
  const made = new WeakSet<object>();
  const api = {
    rawJSON: (text: string) => {
      const value = Object.freeze({ rawJSON: text });
      made.add(value);
      return value;
    },
    isRawJSON: (value: unknown) => typeof value === "object" && value !== null && made.has(value),
  };
  Object.assign(JSON, api);
  return api;
});
vi.mock("../api", () => ({ RAW_JSON: true }));

const { parseInit, parseScalar, plain, scalarText, valueText } = await import("./json");

describe("document values with raw JSON", () => {
  it("keeps an integral float as its text", () => {
    const two = parseScalar("2.0");
    expect(raw.isRawJSON(two)).toBe(true);
    expect(scalarText(two)).toBe("2.0");
    expect(plain(two)).toBe(2);
    expect(scalarText(parseScalar("1e3"))).toBe("1000.0");
    expect(parseScalar("2")).toBe(2); // an int stays an int
    expect(parseScalar("2.5")).toBe(2.5); // and a float that is not integral is a number
  });

  it("shows an init list of floats as typed", () => {
    const init = parseInit("[0.0, 1]");
    expect(valueText(init.value)).toBe("[0.0, 1]");
  });
});
