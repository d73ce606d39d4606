import { describe, expect, it } from "vitest";
import { CONTROLLERS, INITIAL, KINDS, SCENARIOS, TARGETS, jobBody, refusedField, toggleTarget, type JobForm } from "./params";

const form = (changes: Partial<JobForm>): JobForm => ({ ...INITIAL, ...changes });

describe("the service's lists", () => {
  it("offers every job kind and controller, and the real targets without all", () => {
    expect(KINDS).toEqual(["check", "generate", "build", "simulate", "benchmark"]);
    expect(TARGETS).toEqual(["python", "cpp", "protocol", "docs", "monitor"]);
    expect(CONTROLLERS).toEqual(["python", "cpp"]);
    expect(SCENARIOS).toContain(INITIAL.scenario);
  });
});

describe("jobBody", () => {
  it("sends no revision for the head, and the number of one picked", () => {
    expect(jobBody(form({ kind: "check" }))).toStrictEqual({ kind: "check", params: {} });
    expect(jobBody(form({ kind: "build", revision: "7" }))).toStrictEqual({ kind: "build", revision: 7, params: {} });
  });

  it("sends the targets ticked for generate", () => {
    expect(jobBody(form({ kind: "generate", targets: ["python", "docs"] }))).toStrictEqual({
      kind: "generate",
      params: { targets: ["python", "docs"] },
    });
    expect(jobBody(INITIAL)).toStrictEqual({ kind: "generate", params: { targets: ["all"] } });
  });

  it("leaves empty simulate fields out so that the scenario's own length and seed apply", () => {
    expect(jobBody(form({ kind: "simulate" }))).toStrictEqual({
      kind: "simulate",
      params: { scenario: "penalty", controller: "python", team: 0, speed: 0, stream: true },
    });
  });

  it("sends the simulate fields typed, as numbers", () => {
    const body = jobBody(
      form({
        kind: "simulate",
        revision: "3",
        scenario: "match-4v4",
        seconds: " 12.5 ",
        seed: "3",
        controller: "cpp",
        team: "1",
        speed: "1",
        stream: false,
      }),
    );
    expect(body).toStrictEqual({
      kind: "simulate",
      revision: 3,
      params: { scenario: "match-4v4", seconds: 12.5, seed: 3, controller: "cpp", team: 1, speed: 1, stream: false },
    });
  });

  it("keeps a number the service must refuse (NaN) instead of dropping it", () => {
    const params = jobBody(form({ kind: "simulate", seconds: "1e" })).params;
    expect(params?.seconds).toBeNaN();
  });

  it("sends the revision to compare with and the number of seeds for benchmark", () => {
    expect(jobBody(form({ kind: "benchmark", against: "4", seconds: "10", seeds: "3" }))).toStrictEqual({
      kind: "benchmark",
      params: { against: 4, scenario: "penalty", seconds: 10, seeds: 3, controller: "python", team: 0 },
    });
  });

  it("sends no against when there is no revision to compare with (the service names the field)", () => {
    const params = jobBody(form({ kind: "benchmark", against: "" })).params;
    expect(params).not.toHaveProperty("against");
    expect(params).toStrictEqual({ scenario: "penalty", seeds: 5, controller: "python", team: 0 });
  });

  it("sends none of the simulation fields for the other kinds", () => {
    expect(jobBody(form({ kind: "generate", seconds: "5", seed: "2" })).params).toStrictEqual({ targets: ["all"] });
  });
});

describe("toggleTarget", () => {
  it("lets all stand alone", () => {
    expect(toggleTarget(["python", "cpp"], "all", true)).toEqual(["all"]);
    expect(toggleTarget(["all"], "all", false)).toEqual([]);
  });

  it("drops all when another target is ticked", () => {
    expect(toggleTarget(["all"], "python", true)).toEqual(["python"]);
  });

  it("keeps the targets in the service's order", () => {
    expect(toggleTarget(["docs"], "python", true)).toEqual(["python", "docs"]);
    expect(toggleTarget(["python", "monitor"], "cpp", true)).toEqual(["python", "cpp", "monitor"]);
  });

  it("unticks one target and leaves the others", () => {
    expect(toggleTarget(["python", "cpp"], "python", false)).toEqual(["cpp"]);
    expect(toggleTarget(["cpp"], "cpp", false)).toEqual([]);
  });

  it("does not list a target twice", () => {
    expect(toggleTarget(["python"], "python", true)).toEqual(["python"]);
  });
});

describe("refusedField", () => {
  const refusal = (...loc: (string | number)[]) => ({ detail: [{ loc, msg: "wrong", type: "value_error" }] });

  it("names the parameter a refusal points at", () => {
    expect(refusedField(refusal("body", "params", "seconds"))).toBe("seconds");
    expect(refusedField(refusal("body", "params", "targets", 0))).toBe("targets");
  });

  it("names the revision and the kind", () => {
    expect(refusedField(refusal("body", "revision"))).toBe("revision");
    expect(refusedField(refusal("body", "kind"))).toBe("kind");
  });

  it("names nothing for a refusal without a field", () => {
    expect(refusedField({ detail: "no such revision" })).toBeNull();
    expect(refusedField(refusal("body", "params"))).toBeNull();
    expect(refusedField(refusal("body", "params", 0))).toBeNull();
    expect(refusedField({ detail: [] })).toBeNull();
    expect(refusedField(null)).toBeNull();
    expect(refusedField("Internal Server Error")).toBeNull();
  });
});
