import { describe, expect, it } from "vitest";
import { INITIAL, simulationJob } from "./simulation";

describe("simulationJob", () => {
  it("posts a streamed simulate job with the form's numbers", () => {
    expect(simulationJob({ ...INITIAL, model: "3", seconds: "4", speed: "0.5", controller: "cpp", scenario: "match-4v4" })).toEqual({
      kind: "simulate",
      params: { scenario: "match-4v4", controller: "cpp", seconds: 4, speed: 0.5, stream: true },
    });
  });

  it("starts from the penalty scenario with the Python controller, 10 s at real time", () => {
    expect(simulationJob(INITIAL).params).toEqual({ scenario: "penalty", controller: "python", seconds: 10, speed: 1, stream: true });
  });
});
