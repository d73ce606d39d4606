import { describe, expect, it } from "vitest";
import { FINISHED, isFailure, jobOfRun } from "./job";

describe("FINISHED", () => {
  it("is the three ends of a job", () => {
    expect([...FINISHED].sort()).toEqual(["cancelled", "failed", "succeeded"]);
    expect(FINISHED.has("queued")).toBe(false);
    expect(FINISHED.has("running")).toBe(false);
  });
});

describe("jobOfRun", () => {
  it("is the job of a job's run", () => {
    expect(jobOfRun("job-12")).toBe(12);
  });
  it("is null for other runs", () => {
    expect(jobOfRun("robot-lab")).toBeNull();
    expect(jobOfRun("job-12b")).toBeNull();
    expect(jobOfRun(null)).toBeNull();
  });
});

describe("isFailure", () => {
  it("tells a job that cannot be followed from its events", () => {
    expect(isFailure({ id: 3, failure: "no such job" })).toBe(true);
    expect(isFailure({ id: 3, state: "running", progress: 0.5, message: null, error: null })).toBe(false);
  });
});
