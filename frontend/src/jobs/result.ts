// What a job made, read from its `result`. The service does not declare each kind's result in its
// schema (JobPublic.result is `{[key: string]: unknown}`: backend/jobs/kinds.py and simulation.py
// build them as plain dicts), so the page narrows it here, with small guards, to the fields it
// shows; a result that does not fit is shown as JSON instead.
import type { Schemas } from "../api";

type Json = Record<string, unknown>;

function isRecord(value: unknown): value is Json {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

function isNumber(value: unknown): value is number {
  return typeof value === "number";
}

function isString(value: unknown): value is string {
  return typeof value === "string";
}

function isArrayOf<T>(value: unknown, item: (v: unknown) => v is T): value is T[] {
  return Array.isArray(value) && value.every(item);
}

function isRecordOf<T>(value: unknown, item: (v: unknown) => v is T): value is Record<string, T> {
  return isRecord(value) && Object.values(value).every(item);
}

/** Absent, or of the guard's type. */
function optional<T>(value: unknown, item: (v: unknown) => v is T): value is T | undefined {
  return value === undefined || item(value);
}

// --- check: the checker's answer (check.json, and the result of a job whose model did not pass)

function isDiagnostic(value: unknown): value is Schemas["Diagnostic"] {
  return isRecord(value) && isString(value.code) && isString(value.message) && isString(value.severity);
}

function isScheduleEntry(value: unknown): value is Schemas["ScheduleEntry"] {
  return isRecord(value) && isString(value.processor) && isString(value.kind);
}

/** The checker's answer ({ok, diagnostics, schedule}, what `dd-designer check --json` prints). */
export function isCheckAnswer(value: unknown): value is Schemas["CheckResult"] {
  return (
    isRecord(value) &&
    typeof value.ok === "boolean" &&
    isArrayOf(value.diagnostics, isDiagnostic) &&
    isArrayOf(value.schedule, isScheduleEntry)
  );
}

/** A check job's result: the verdict and counts (the whole answer is its file check.json). */
export interface CheckSummary {
  ok: boolean;
  errors?: number;
  warnings?: number;
  processors_scheduled?: number;
}

export function isCheckSummary(value: unknown): value is CheckSummary {
  return (
    isRecord(value) &&
    typeof value.ok === "boolean" &&
    optional(value.errors, isNumber) &&
    optional(value.warnings, isNumber) &&
    optional(value.processors_scheduled, isNumber)
  );
}

// --- generate and build

/** A generate job's result: the targets asked for and the files written. */
export interface GenerateSummary {
  targets: string[];
  files: string[];
}

export function isGenerateSummary(value: unknown): value is GenerateSummary {
  return isRecord(value) && isArrayOf(value.targets, isString) && isArrayOf(value.files, isString);
}

/** A build job's result: seconds of compiling per file (0: it came from the cache). */
export interface BuildSummary {
  compile_s?: Record<string, number>;
}

export function isBuildSummary(value: unknown): value is BuildSummary {
  return isRecord(value) && optional(value.compile_s, (v) => isRecordOf(v, isNumber));
}

// --- simulate: the metrics of one run (sim/engine.py Engine.metrics)

export interface Shots {
  total?: number;
  on_target?: number;
  saved?: number;
  goals?: number;
}

export interface ShotResult {
  index: number;
  speed: number | null;
  on_target: boolean;
  outcome: string;
  seconds: number | null;
}

/** A simulation's metrics: the score per team, the shots and each shot, the time simulated. */
export interface Metrics {
  shots: Shots;
  score?: Record<string, number>;
  seconds?: number | null;
  realtime_factor?: number | null;
  shot_results?: ShotResult[];
}

function isNumberOrNull(value: unknown): value is number | null {
  return value === null || isNumber(value);
}

function isShots(value: unknown): value is Shots {
  return (
    isRecord(value) &&
    optional(value.total, isNumber) &&
    optional(value.on_target, isNumber) &&
    optional(value.saved, isNumber) &&
    optional(value.goals, isNumber)
  );
}

function isShotResult(value: unknown): value is ShotResult {
  return (
    isRecord(value) &&
    isNumber(value.index) &&
    isNumberOrNull(value.speed) &&
    typeof value.on_target === "boolean" &&
    isString(value.outcome) &&
    isNumberOrNull(value.seconds)
  );
}

/** Whether a result holds a simulation's metrics (a simulate job's, also when the run stopped). */
export function isMetrics(value: unknown): value is Metrics {
  return (
    isRecord(value) &&
    isShots(value.shots) &&
    optional(value.score, (v) => isRecordOf(v, isNumber)) &&
    optional(value.seconds, isNumberOrNull) &&
    optional(value.realtime_factor, isNumberOrNull) &&
    optional(value.shot_results, (v) => isArrayOf(v, isShotResult))
  );
}

// --- benchmark: both revisions over the same seeds (backend/jobs/simulation.py benchmark)

/** A figure over the seeds (sim.benchmark.Summary): mean, 95 % interval and the values. */
export interface Figure {
  mean: number;
  ci95: [number, number];
  values: number[];
}

/** One side of a benchmark (the revision, or the one it is compared with). */
export interface BenchmarkSide {
  save_rate?: number | null;
  metrics: Record<string, Figure | null>;
}

export interface BenchmarkSummary {
  seeds: number[];
  summary: Record<string, BenchmarkSide>;
  difference?: Record<string, Figure | null>;
}

function isFigure(value: unknown): value is Figure {
  return (
    isRecord(value) &&
    isNumber(value.mean) &&
    isArrayOf(value.ci95, isNumber) &&
    value.ci95.length === 2 &&
    isArrayOf(value.values, isNumber)
  );
}

function isFigureOrNull(value: unknown): value is Figure | null {
  return value === null || isFigure(value);
}

function isBenchmarkSide(value: unknown): value is BenchmarkSide {
  return isRecord(value) && optional(value.save_rate, isNumberOrNull) && isRecordOf(value.metrics, isFigureOrNull);
}

export function isBenchmarkSummary(value: unknown): value is BenchmarkSummary {
  return (
    isRecord(value) &&
    isArrayOf(value.seeds, isNumber) &&
    isRecordOf(value.summary, isBenchmarkSide) &&
    optional(value.difference, (v) => isRecordOf(v, isFigureOrNull))
  );
}

/** "0.667 [0.421, 0.912]": the mean and its 95 % interval, or the mean alone from one seed. */
export function interval(figure: Figure | null | undefined): string {
  if (!figure) return "–";
  const { mean, ci95, values } = figure;
  if (values.length < 2) return mean.toFixed(3);
  return `${mean.toFixed(3)} [${ci95[0].toFixed(3)}, ${ci95[1].toFixed(3)}]`;
}
