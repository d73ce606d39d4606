import { describe, expect, it } from "vitest";
import { readAnswer, refusal } from "./live";

describe("the live check's answers", () => {
  it("reads a check and an error frame", () => {
    const check = { type: "check", seq: 3, ok: true, diagnostics: [], schedule: [], elapsed_ms: 4 };
    expect(readAnswer(JSON.stringify(check))).toEqual(check);
    const error = { type: "error", seq: null, error: "no draft yet", loc: [] };
    expect(readAnswer(JSON.stringify(error))).toEqual(error);
  });

  it("drops what is not an answer", () => {
    for (const text of ["not json", "null", "[1]", '{"seq": 1}', '{"type": "frames"}']) expect(readAnswer(text)).toBeNull();
  });

  it("says where the service refused a draft", () => {
    expect(refusal({ type: "error", seq: 2, error: "not a list", loc: ["document", "states"] })).toBe(
      "the service refused the draft at document.states: not a list",
    );
    expect(refusal({ type: "error", seq: 2, error: "not JSON", loc: [] })).toBe("the service refused the draft: not JSON");
  });
});
