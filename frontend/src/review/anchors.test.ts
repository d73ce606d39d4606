import { describe, expect, it } from "vitest";
import { anchorText, chosenAnchor } from "./anchors";

describe("anchorText", () => {
  it("names a processor, its line, a state or the revision", () => {
    expect(anchorText({ processor: "goalie", line: 3 })).toBe("processor goalie, line 3");
    expect(anchorText({ processor: "goalie" })).toBe("processor goalie");
    expect(anchorText({ processor: "goalie", line: null, state: null })).toBe("processor goalie");
    expect(anchorText({ processor: null, line: null, state: "a_keep" })).toBe("state a_keep");
    expect(anchorText({})).toBe("the revision");
  });
});

describe("chosenAnchor", () => {
  it("reads the panel's choice and line", () => {
    expect(chosenAnchor("", "")).toEqual({});
    expect(chosenAnchor("processor:goalie", "")).toEqual({ processor: "goalie" });
    expect(chosenAnchor("processor:goalie", "12")).toEqual({ processor: "goalie", line: 12 });
    expect(chosenAnchor("processor:goalie", "  ")).toEqual({ processor: "goalie" });
    expect(chosenAnchor("state:a_keep", "")).toEqual({ state: "a_keep" });
  });

  it("takes a line only for a processor", () => {
    expect(chosenAnchor("state:a_keep", "3")).toEqual({ state: "a_keep" });
    expect(chosenAnchor("", "5")).toEqual({});
  });
});
