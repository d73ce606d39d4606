import { describe, expect, it } from "vitest";
import {
  interval,
  isBenchmarkSummary,
  isBuildSummary,
  isCheckAnswer,
  isCheckSummary,
  isGenerateSummary,
  isMetrics,
} from "./result";

// Results as the service gives them (backend/jobs/kinds.py, simulation.py; sim/engine.py metrics).
const answer = {
  ok: false,
  diagnostics: [{ severity: "error", code: "E-UNKNOWN-STATE", message: "no state x", processor: "goalie", line: 2 }],
  schedule: [{ processor: "ball_filter", kind: "sensor_filter", level: null }],
};
const metrics = {
  seconds: 12,
  cycles: 1200,
  wall_s: 0.8,
  realtime_factor: 15.2,
  score: { red: 1, blue: 0 },
  shots: { total: 4, on_target: 3, saved: 2, saved_on_target: 2, goals: 1, out: 1 },
  shot_results: [{ index: 0, start: [0, 1], to: [4, 0], speed: 6.5, on_target: true, outcome: "save", seconds: 0.9, touched_by: 1 }],
};
const figure = { mean: 0.5, spread: 0.1, ci95: [0.25, 0.75], values: [0.4, 0.6] };
const benchmark = {
  seeds: [0, 1],
  summary: {
    revision: { runs: 2, save_rate: 0.5, goals: { red: 1 }, metrics: { "save rate (saved / on target)": figure } },
    against: { runs: 2, save_rate: null, goals: {}, metrics: { "save rate (saved / on target)": null } },
  },
  difference: { "save rate (saved / on target)": figure },
  runs: { revision: [], against: [] },
};

describe("isCheckAnswer", () => {
  it("takes the checker's answer", () => {
    expect(isCheckAnswer(answer)).toBe(true);
    expect(isCheckAnswer({ ok: true, diagnostics: [], schedule: [] })).toBe(true);
  });
  it("refuses a summary, a diagnostic without a code, and no answer", () => {
    expect(isCheckAnswer({ ok: true, errors: 0, warnings: 0, processors_scheduled: 3 })).toBe(false);
    expect(isCheckAnswer({ ...answer, diagnostics: [{ severity: "error", message: "m" }] })).toBe(false);
    expect(isCheckAnswer(null)).toBe(false);
    expect(isCheckAnswer([answer])).toBe(false);
  });
});

describe("isCheckSummary", () => {
  it("takes a check job's result", () => {
    expect(isCheckSummary({ ok: true, errors: 0, warnings: 1, processors_scheduled: 5, revision_hash: "ab" })).toBe(true);
  });
  it("refuses a verdict that is not a boolean or counts that are not numbers", () => {
    expect(isCheckSummary({ ok: "yes" })).toBe(false);
    expect(isCheckSummary({ ok: true, errors: "0" })).toBe(false);
  });
});

describe("isGenerateSummary and isBuildSummary", () => {
  it("take a generate job's targets and files", () => {
    expect(isGenerateSummary({ targets: ["python"], files: ["python/goalkeeper.py"] })).toBe(true);
    expect(isGenerateSummary({ targets: "python", files: [] })).toBe(false);
    expect(isGenerateSummary({ targets: ["python"] })).toBe(false);
  });
  it("take a build job's compile seconds per file", () => {
    expect(isBuildSummary({ files: ["robot"], compile_s: { "libmodel.so": 2.5, robot: 0 } })).toBe(true);
    expect(isBuildSummary({ files: [] })).toBe(true);
    expect(isBuildSummary({ compile_s: { robot: "fast" } })).toBe(false);
  });
});

describe("isMetrics", () => {
  it("takes a simulation's metrics", () => {
    expect(isMetrics(metrics)).toBe(true);
  });
  it("takes a run that stopped early, without score or shot results", () => {
    expect(isMetrics({ seconds: 0.5, shots: { total: 0, on_target: 0, saved: 0, goals: 0 }, fault: { what: "x" } })).toBe(true);
  });
  it("refuses a result without shots, and shots that are not counts", () => {
    expect(isMetrics({ seconds: 12, score: {} })).toBe(false);
    expect(isMetrics({ ...metrics, shots: { total: "4" } })).toBe(false);
    expect(isMetrics({ ...metrics, shot_results: [{ index: 0 }] })).toBe(false);
  });
});

describe("isBenchmarkSummary", () => {
  it("takes both revisions' figures, a figure of none as null", () => {
    expect(isBenchmarkSummary(benchmark)).toBe(true);
  });
  it("refuses a figure without its interval, and no seeds", () => {
    const broken = { ...benchmark, difference: { "save rate (saved / on target)": { mean: 0.5, values: [0.5] } } };
    expect(isBenchmarkSummary(broken)).toBe(false);
    expect(isBenchmarkSummary({ ...benchmark, seeds: undefined })).toBe(false);
    expect(isBenchmarkSummary({ ...benchmark, summary: { revision: { save_rate: 0.5 } } })).toBe(false);
  });
});

describe("interval", () => {
  it("writes the mean and its 95 % interval", () => {
    expect(interval({ mean: 2 / 3, ci95: [0.421, 0.912], values: [0.5, 0.75, 0.75] })).toBe("0.667 [0.421, 0.912]");
  });
  it("writes the mean alone from one seed, and a dash for none", () => {
    expect(interval({ mean: 0.5, ci95: [0.5, 0.5], values: [0.5] })).toBe("0.500");
    expect(interval(null)).toBe("–");
    expect(interval(undefined)).toBe("–");
  });
});
