// What the start form sends: the body of POST /api/models/{id}/jobs ({kind, revision, params}),
// with the params of each kind as the service takes them (Schemas["GenerateParams"],
// ["SimulateParams"], ["BenchmarkParams"]). An empty optional field is left out, so that the
// service's default applies (the scenario's length, its seed).
import type { Schemas } from "../api";
import { controllerValues, jobKindValues, targetValues } from "../client/schema.gen";

export type JobKind = Schemas["JobKind"];
export type Target = NonNullable<Schemas["GenerateParams"]["targets"]>[number];
export type Controller = NonNullable<Schemas["SimulateParams"]["controller"]>;

export const KINDS: readonly JobKind[] = jobKindValues;
/** The real targets, one checkbox each; the form adds "all", which stands for every one. */
export const TARGETS: readonly Target[] = targetValues.filter((t) => t !== "all");
export const CONTROLLERS: readonly Controller[] = controllerValues;
// The scenarios are files the service ships (sim/scenarios/NAME.yaml); the schema only says a
// scenario is a name (a pattern), not which ones there are, so the shipped ones are listed here.
export const SCENARIOS: readonly string[] = ["penalty", "match-4v4"];

/** The start form's fields as typed (text fields as text; `revision` "" is the head). */
export interface JobForm {
  kind: JobKind;
  revision: string;
  targets: Target[];
  scenario: string;
  seconds: string;
  seed: string;
  controller: Controller;
  team: string;
  speed: string;
  stream: boolean;
  against: string;
  seeds: string;
}

export const INITIAL: JobForm = {
  kind: "generate",
  revision: "",
  targets: ["all"],
  scenario: "penalty",
  seconds: "",
  seed: "",
  controller: "python",
  team: "0",
  speed: "0",
  stream: true,
  against: "",
  seeds: "5",
};

/** A number field as typed: undefined when empty, else the number (NaN stays for the service to refuse). */
function number(text: string): number | undefined {
  const trimmed = text.trim();
  return trimmed === "" ? undefined : Number(trimmed);
}

/** `params` without the entries that are undefined (left out, so that the service's default applies). */
function defined<P extends object>(params: P): P {
  // The same object minus keys whose value is undefined: every key left keeps its type.
  return Object.fromEntries(Object.entries(params).filter(([, value]) => value !== undefined)) as P;
}

// `against` is required by the service; a model without another revision sends none, and the
// refusal names the field.
type BenchmarkForm = Omit<Schemas["BenchmarkParams"], "against"> & { against?: number };

function simulateParams(form: JobForm): Schemas["SimulateParams"] {
  return defined({
    scenario: form.scenario,
    seconds: number(form.seconds),
    seed: number(form.seed),
    controller: form.controller,
    team: number(form.team),
    speed: number(form.speed),
    stream: form.stream,
  });
}

function benchmarkParams(form: JobForm): BenchmarkForm {
  return defined({
    against: number(form.against),
    scenario: form.scenario,
    seconds: number(form.seconds),
    seeds: number(form.seeds),
    controller: form.controller,
    team: number(form.team),
  });
}

/** The request body for the form's values, e.g. {kind: "generate", revision: 7, params: {targets: ["python"]}}. */
export function jobBody(form: JobForm): Schemas["JobCreate"] {
  const body: Schemas["JobCreate"] = { kind: form.kind };
  if (form.revision !== "") body.revision = Number(form.revision);
  if (form.kind === "generate") {
    const params: Schemas["GenerateParams"] = { targets: form.targets };
    body.params = params;
  } else if (form.kind === "simulate") {
    body.params = simulateParams(form);
  } else if (form.kind === "benchmark") {
    body.params = benchmarkParams(form);
  } else {
    body.params = {};
  }
  return body;
}

/** Ticking a target: "all" stands alone; ticking another one drops "all" and keeps the list's order. */
export function toggleTarget(targets: readonly Target[], target: Target, on: boolean): Target[] {
  if (target === "all") return on ? ["all"] : [];
  const rest = targets.filter((t) => t !== "all" && t !== target);
  return on ? [...rest, target].sort((a, b) => targetValues.indexOf(a) - targetValues.indexOf(b)) : rest;
}

/** The form field a refusal (FastAPI's 422 body) names: ["body", "params", "seconds"] -> "seconds",
 * ["body", "revision"] -> "revision"; null for any other answer. */
export function refusedField(body: unknown): string | null {
  const detail: unknown = body !== null && typeof body === "object" && "detail" in body ? body.detail : null;
  const first: unknown = Array.isArray(detail) ? detail[0] : null;
  const loc: unknown = first !== null && typeof first === "object" && "loc" in first ? first.loc : null;
  if (!Array.isArray(loc)) return null;
  const [, where, name] = loc as unknown[];
  if (where === "params" && typeof name === "string") return name;
  if (where === "revision") return "revision";
  if (where === "kind") return "kind";
  return null;
}
