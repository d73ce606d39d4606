// Start a simulation job that streams its run (POST /api/models/{id}/jobs, kind simulate), then
// open the run: a job's run is `job-{id}` (backend/api/routes/jobs.py), open from the moment the
// job is created and described once the simulation starts.
import { useEffect, useState, type ChangeEvent, type SyntheticEvent } from "react";
import { useNavigate } from "react-router";
import { client, ok, type Schemas } from "../api";
import { controllerValues } from "../client/schema.gen";
// The scenarios are not an enum of the service's schema (a scenario is a name of a shipped file,
// sim/scenarios/): jobs/params keeps the one list of them for both start forms.
import { SCENARIOS } from "../jobs/params";
import { path } from "../routes";
import { INITIAL, simulationJob, type SimulationForm } from "./simulation";
import styles from "./StartSimulation.module.css";

export default function StartSimulation() {
  const navigate = useNavigate();
  const [models, setModels] = useState<Schemas["ModelPublic"][] | null>(null);
  const [form, setForm] = useState<SimulationForm>(INITIAL);
  const [error, setError] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);

  useEffect(() => {
    ok(client.GET("/api/models"))
      .then((listed) => {
        setModels(listed);
        setForm((f) => (f.model || !listed.length ? f : { ...f, model: String(listed[0].id) }));
      })
      .catch((e: unknown) => {
        setError(`the models cannot be read: ${e instanceof Error ? e.message : String(e)}`);
      });
  }, []);

  const field = (name: Exclude<keyof SimulationForm, "controller">) => ({
    name,
    value: form[name],
    onChange: (e: ChangeEvent<HTMLInputElement | HTMLSelectElement>) => {
      const value = e.target.value;
      setForm((f) => ({ ...f, [name]: value }));
    },
  });
  const pickController = (e: ChangeEvent<HTMLSelectElement>) => {
    const controller = controllerValues.find((c) => c === e.target.value);
    if (controller) setForm((f) => ({ ...f, controller }));
  };

  const submit = async (event: SyntheticEvent<HTMLFormElement, SubmitEvent>) => {
    event.preventDefault();
    setBusy(true);
    setError(null);
    try {
      const job = await ok(
        client.POST("/api/models/{model_id}/jobs", {
          params: { path: { model_id: Number(form.model) } },
          body: simulationJob(form),
        }),
      );
      void navigate(path("monitor", job.run || `job-${job.id}`));
    } catch (e) {
      setError(e instanceof Error ? e.message : String(e));
      setBusy(false);
    }
  };

  return (
    <form className={styles.start} onSubmit={(e) => void submit(e)} aria-label="start a simulation">
      <h2>Start a simulation</h2>
      <label>
        Model
        <select {...field("model")} required disabled={!models}>
          {(models ?? []).map((m) => (
            <option key={m.id} value={m.id}>
              {m.name}
            </option>
          ))}
        </select>
      </label>
      <label>
        Scenario
        <select {...field("scenario")}>
          {SCENARIOS.map((s) => (
            <option key={s}>{s}</option>
          ))}
        </select>
      </label>
      <label>
        Controller
        <select name="controller" value={form.controller} onChange={pickController}>
          {controllerValues.map((c) => (
            <option key={c}>{c}</option>
          ))}
        </select>
      </label>
      <label>
        Seconds
        <input type="number" min="0.02" max="3600" step="any" required {...field("seconds")} />
      </label>
      <label title="1 is real time, 0 as fast as it goes">
        Speed
        <input type="number" min="0" max="1000" step="any" required {...field("speed")} />
      </label>
      <span className="muted">speed 1 = real time, 0 = as fast as possible</span>
      {error && (
        <p className={`error ${styles.problem}`} role="alert">
          {error}
        </p>
      )}
      <button type="submit" className="primary" disabled={busy || !form.model}>
        Start simulation
      </button>
    </form>
  );
}
