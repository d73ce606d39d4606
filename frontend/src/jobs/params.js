// What the start form sends: the body of POST /api/models/{id}/jobs ({kind, revision, params}),
// with the params of each kind as backend/jobs/wire.py takes them (*Params). An empty optional
// field is left out, so that the service's default applies (the scenario's length, its seed).

export const KINDS = ["check", "generate", "build", "simulate", "benchmark"];
export const TARGETS = ["python", "cpp", "protocol", "docs", "monitor"];
export const SCENARIOS = ["penalty", "match-4v4"]; // the shipped ones (sim/scenarios/)
export const CONTROLLERS = ["python", "cpp"];

export const INITIAL = {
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

/** A number field as typed: left out when empty, else the number (NaN stays for the service to refuse). */
function number(text) {
  const trimmed = String(text ?? "").trim();
  return trimmed === "" ? undefined : Number(trimmed);
}

function defined(params) {
  return Object.fromEntries(Object.entries(params).filter(([, value]) => value !== undefined));
}

/** The request body for the form's values, e.g. {kind: "generate", revision: 7, params: {targets: ["python"]}}. */
export function jobBody(form) {
  const body = { kind: form.kind };
  if (form.revision !== "") body.revision = Number(form.revision);
  if (form.kind === "generate") {
    body.params = { targets: form.targets };
  } else if (form.kind === "simulate") {
    body.params = defined({
      scenario: form.scenario,
      seconds: number(form.seconds),
      seed: number(form.seed),
      controller: form.controller,
      team: number(form.team),
      speed: number(form.speed),
      stream: form.stream,
    });
  } else if (form.kind === "benchmark") {
    body.params = defined({
      against: number(form.against),
      scenario: form.scenario,
      seconds: number(form.seconds),
      seeds: number(form.seeds),
      controller: form.controller,
      team: number(form.team),
    });
  } else {
    body.params = {};
  }
  return body;
}

/** Ticking a target: "all" stands alone; ticking another one drops "all". */
export function toggleTarget(targets, target, on) {
  if (target === "all") return on ? ["all"] : [];
  const rest = targets.filter((t) => t !== "all" && t !== target);
  return on ? [...rest, target].sort((a, b) => TARGETS.indexOf(a) - TARGETS.indexOf(b)) : rest;
}

/** The form field a refusal names: ["body", "params", "seconds"] -> "seconds", ["body", "revision"] -> "revision". */
export function refusedField(body) {
  const detail = body && Array.isArray(body.detail) ? body.detail[0] : null;
  const loc = detail?.loc || [];
  if (loc[1] === "params" && typeof loc[2] === "string") return loc[2];
  if (loc[1] === "revision") return "revision";
  if (loc[1] === "kind") return "kind";
  return null;
}
