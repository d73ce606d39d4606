import { describe, expect, it } from "vitest";
import { formatValue, round } from "./format";

describe("round", () => {
  it("keeps three decimals without float noise", () => {
    expect(round(0.1 + 0.2)).toBe(0.3);
    expect(round(0.25)).toBe(0.25);
    expect(round(-0.5)).toBe(-0.5);
    expect(round(1 / 3)).toBe(0.333);
  });
});

describe("formatValue", () => {
  it("writes three decimals, and very large or small values in exponent form", () => {
    expect(formatValue(1.5)).toBe("1.500");
    expect(formatValue(-0.5)).toBe("-0.500");
    expect(formatValue(0)).toBe("0.000");
    expect(formatValue(999.9994)).toBe("999.999");
    expect(formatValue(12345)).toBe("1.23e+4");
    expect(formatValue(-1000)).toBe("-1.00e+3");
    expect(formatValue(0.0001)).toBe("1.00e-4");
  });
});
