import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { diagnosticInWords, messageInWords, namesIn, parsePlace, placeInWords } from "./wording";

const e001 = (message: string, where: { processor?: string; state?: string } = {}): Schemas["Diagnostic"] => ({
  severity: "error",
  code: "E001",
  message,
  processor: where.processor ?? null,
  state: where.state ?? null,
  line: null,
  column: null,
});

describe("the service's words for a document, in the model's", () => {
  it("names the processor or state and the field, never the JSON path", () => {
    const said = (message: string, where = {}) => diagnosticInWords(e001(message, where)).message;
    expect(said("model: processors[4].level: Input should be greater than or equal to 0", { processor: "goalie" })).toBe(
      "processor goalie: level must be 0 or more",
    );
    expect(said("model: states[0].public: Input should be a valid boolean, unable to interpret input", { state: "phi" })).toBe(
      "state phi: public must be true or false",
    );
    expect(
      said("model: processors[1].kind: Input should be 'sensor_filter', 'higher_activation' or 'elementary_target'", {
        processor: "ball_bearing",
      }),
    ).toBe("processor ball_bearing: kind must be 'sensor_filter', 'higher_activation' or 'elementary_target'");
    expect(said("model: platform: Field required")).toBe("the model: platform is missing");
    expect(said("model: processors[7]: Input should be a valid dictionary or instance of Processor")).toBe(
      "processor number 8 must be a mapping of names to values",
    );
    expect(said("model: processors[2].reads[1]: Input should be a valid string", { processor: "p" })).toBe(
      "processor p: reads entry 2 must be text",
    );
  });

  it("leaves the checker's own messages as they are", () => {
    const d = { ...e001("a_avoid is written by two processors: keep and avoid"), code: "E020" };
    expect(diagnosticInWords(d)).toBe(d);
    const line = e001("model: line 3, column 4: mapping values are not allowed here");
    expect(diagnosticInWords(line)).toBe(line);
  });

  it("reads loading.py's paths back, and says a refusal's place with the draft's names", () => {
    expect(parsePlace("processors[4].level")).toEqual(["processors", 4, "level"]);
    expect(parsePlace("line 3")).toBeNull();
    const draft = { processors: [{ name: "goal_line" }, { name: "goalie" }], states: [] };
    expect(placeInWords(["processors", 1, "code"], namesIn(draft))).toBe("processor goalie: code");
    expect(placeInWords(["parameters", "GAMMA"], namesIn(draft))).toBe("parameter GAMMA");
    expect(placeInWords(["states"], namesIn(draft))).toBe("the model: states");
    expect(placeInWords([], namesIn(null))).toBe("the model");
  });

  it("says what a value must be", () => {
    expect(messageInWords("Input should be less than or equal to 64")).toBe("must be 64 or less");
    expect(messageInWords("Input should be a valid integer, got a number with a fractional part")).toBe("must be a whole number");
    expect(messageInWords("Extra inputs are not permitted")).toBe("is not a field the model format knows");
    expect(messageInWords("something else")).toBe("something else");
  });
});
