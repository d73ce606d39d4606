import { describe, expect, it } from "vitest";
import { isTheme, savedTheme } from "./theme";

describe("savedTheme", () => {
  it("is the stored choice when it is a theme", () => {
    expect(savedTheme({ getItem: () => "dark" })).toBe("dark");
    expect(savedTheme({ getItem: () => "light" })).toBe("light");
  });
  it("falls back to the system's theme for nothing, garbage or no storage", () => {
    expect(savedTheme({ getItem: () => null })).toBe("system");
    expect(savedTheme({ getItem: () => "purple" })).toBe("system");
    expect(savedTheme(null)).toBe("system");
  });
});

describe("isTheme", () => {
  it("knows the three themes and nothing else", () => {
    expect(["system", "light", "dark"].every(isTheme)).toBe(true);
    expect(isTheme("Dark")).toBe(false);
    expect(isTheme(undefined)).toBe(false);
  });
});
