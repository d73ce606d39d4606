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

  it("says where the service refused a draft, by the names of the model", () => {
    const draft = { processors: [{ name: "goal_line" }, { name: "goalie" }] };
    const tooLong = "code of 1000000 characters, more than the limit of 65536";
    expect(refusal({ type: "error", seq: 2, error: tooLong, loc: ["document", "processors", 1, "code"] }, draft)).toBe(
      `processor goalie: ${tooLong}`,
    );
    expect(refusal({ type: "error", seq: 2, error: "not a list", loc: ["document", "states"] }, draft)).toBe(
      "the model: states: not a list",
    );
    expect(refusal({ type: "error", seq: 2, error: "code longer than 65536 characters", loc: ["code"] }, draft)).toBe(
      "code longer than 65536 characters",
    );
    expect(refusal({ type: "error", seq: 2, error: "not JSON", loc: [] }, null)).toBe("not JSON");
  });
});
