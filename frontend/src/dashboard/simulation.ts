// What the monitor's start form sends: POST /api/models/{id}/jobs with a JobCreate of kind
// simulate whose params are Schemas["SimulateParams"], streamed to the run `job-{id}`.
import type { Schemas } from "../api";

export type Controller = Schemas["Controller"];

/** The form's fields as typed (numbers as text, `model` the id of the model picked). */
export interface SimulationForm {
  model: string;
  scenario: string;
  controller: Controller;
  seconds: string;
  speed: string;
}

export const INITIAL: SimulationForm = { model: "", scenario: "penalty", controller: "python", seconds: "10", speed: "1" };

/** What the form posts: JobCreate of kind simulate, streamed. */
export function simulationJob(form: SimulationForm): Schemas["JobCreate"] {
  const params: Schemas["SimulateParams"] = {
    scenario: form.scenario,
    controller: form.controller,
    seconds: Number(form.seconds),
    speed: Number(form.speed),
    stream: true,
  };
  return { kind: "simulate", params };
}

