// Start a simulation job that streams its run (POST /api/models/{id}/jobs, kind simulate), then
// open the run: a job's run is `job-{id}` (backend/api/routes/jobs.py), open from the moment the
// job is created and described once the simulation starts.
import { useEffect, useState } from "react";
import { api } from "../api";
import { CONTROLLERS, SCENARIOS } from "../jobs/params";
import { go } from "../router";
import "./dashboard.css";

export default function StartSimulation() {
  const [models, setModels] = useState(null);
  const [form, setForm] = useState({
    model: "",
    scenario: "penalty",
    controller: "python",
    seconds: "10",
    speed: "1",
  });
  const [error, setError] = useState(null);
  const [busy, setBusy] = useState(false);

  useEffect(() => {
    api("/models")
      .then((listed) => {
        setModels(listed);
        setForm((f) => (f.model || !listed.length ? f : { ...f, model: String(listed[0].id) }));
      })
      .catch((e) => setError(`the models cannot be read: ${e.message}`));
  }, []);

  const field = (name) => ({
    name,
    value: form[name],
    onChange: (e) => setForm((f) => ({ ...f, [name]: e.target.value })),
  });

  const submit = async (event) => {
    event.preventDefault();
    setBusy(true);
    setError(null);
    const params = {
      scenario: form.scenario,
      controller: form.controller,
      seconds: Number(form.seconds),
      speed: Number(form.speed),
      stream: true,
    };
    try {
      const job = await api(`/models/${form.model}/jobs`, {
        method: "POST",
        body: { kind: "simulate", params },
      });
      go("monitor", job.run || `job-${job.id}`);
    } catch (e) {
      setError(e.message);
      setBusy(false);
    }
  };

  return (
    <form className="dd-start" onSubmit={submit} aria-label="start a simulation">
      <h2>Start a simulation</h2>
      <label>
        Model
        <select {...field("model")} required disabled={!models}>
          {(models || []).map((m) => (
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
        <select {...field("controller")}>
          {CONTROLLERS.map((c) => (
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
        <p className="error" role="alert">
          {error}
        </p>
      )}
      <button type="submit" className="primary" disabled={busy || !form.model}>
        Start simulation
      </button>
    </form>
  );
}
