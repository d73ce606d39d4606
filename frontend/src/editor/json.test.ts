// Node 20 has no JSON.rawJSON: here the values are plain numbers, as in a browser without it
// (json.raw.test.ts covers the browsers that keep floats).
import { describe, expect, it } from "vitest";
import { RAW_JSON } from "../api";
import { parseInit, parseRange, parseScalar, plain, scalarText, valueText } from "./json";

describe.runIf(!RAW_JSON)("document values without raw JSON", () => {
  it("parseScalar reads booleans and numbers, and nothing else", () => {
    expect(parseScalar(" true ")).toBe(true);
    expect(parseScalar("false")).toBe(false);
    expect(parseScalar("3")).toBe(3);
    expect(parseScalar("-1.5e2")).toBe(-150);
    expect(parseScalar("2.0")).toBe(2);
    expect(parseScalar(".5")).toBe(0.5);
    for (const text of ["", "one", "1,5", "0x10", "1e999", "True", "1.2.3"]) expect(parseScalar(text)).toBeNull();
  });

  it("scalarText and plain show values as they are", () => {
    expect(scalarText(3)).toBe("3");
    expect(scalarText(true)).toBe("true");
    expect(plain(2.5)).toBe(2.5);
    expect(plain("x")).toBe("x");
  });

  it("parseInit reads a value or a list, and says which part is none", () => {
    expect(parseInit("  ")).toEqual({ value: undefined });
    expect(parseInit("1.5")).toEqual({ value: 1.5 });
    expect(parseInit("[0, 1.5, true]")).toEqual({ value: [0, 1.5, true] });
    expect(parseInit("[]")).toEqual({ value: [] });
    expect(parseInit("one")).toEqual({ problem: "one is not a number, true or false" });
    expect(parseInit("[1, , 2]")).toEqual({ problem: "nothing is not a number, true or false" });
  });

  it("parseRange reads two numbers, with or without brackets", () => {
    expect(parseRange("-1.5, 1.5")).toEqual({ value: [-1.5, 1.5] });
    expect(parseRange("[0, 4]")).toEqual({ value: [0, 4] });
    expect(parseRange("")).toEqual({ value: undefined });
    const problem = "is not a range: write the lowest and highest value, as -1.5, 1.5";
    expect(parseRange("1")).toEqual({ problem: `1 ${problem}` });
    expect(parseRange("0, true")).toEqual({ problem: `0, true ${problem}` });
    expect(parseRange("1, 2, 3")).toEqual({ problem: `1, 2, 3 ${problem}` });
  });

  it("valueText shows a list in brackets and nothing for none", () => {
    expect(valueText(undefined)).toBe("");
    expect(valueText(null)).toBe("");
    expect(valueText([0, 1.5])).toBe("[0, 1.5]");
    expect(valueText(false)).toBe("false");
  });
});
