// Start a job on a revision of the model (POST /api/models/{id}/jobs): the kind, the revision
// (default the head of the default branch) and the kind's parameters. The service judges the
// values; a refusal is shown with the field it names, next to that field.
import { useEffect, useState } from "react";
import { api } from "../api";
import { go } from "../router";
import { CONTROLLERS, INITIAL, KINDS, SCENARIOS, TARGETS, jobBody, refusedField, toggleTarget } from "./params";

function revisionLabel(r, head) {
  const message = r.message ? ` ${r.message.split("\n")[0].slice(0, 60)}` : "";
  const verdict = r.ok === false ? " (has errors)" : "";
  return `#${r.id} ${r.branch}${r.id === head ? " (head)" : ""}${message}${verdict}`;
}

export default function StartJob({ modelId }) {
  const [revisions, setRevisions] = useState(null);
  const [head, setHead] = useState(null);
  const [form, setForm] = useState(INITIAL);
  const [refusal, setRefusal] = useState(null); // {message, field}
  const [busy, setBusy] = useState(false);

  useEffect(() => {
    Promise.all([api(`/models/${modelId}`), api(`/models/${modelId}/revisions?limit=200`)])
      .then(([model, listed]) => {
        setHead({ id: model.head, branch: model.default_branch });
        setRevisions(listed);
        // benchmark: compare with the revision before the head, if there is one
        const other = listed.find((r) => r.id !== model.head) || listed[0];
        setForm((f) => ({ ...f, against: other ? String(other.id) : "" }));
      })
      .catch((e) => setRefusal({ message: `the revisions cannot be read: ${e.message}`, field: null }));
  }, [modelId]);

  const set = (name, value) => setForm((f) => ({ ...f, [name]: value }));
  const field = (name) => ({
    name,
    value: form[name],
    onChange: (e) => set(name, e.target.value),
    "aria-invalid": refusal?.field === name ? "true" : undefined,
  });

  const submit = async (event) => {
    event.preventDefault();
    setBusy(true);
    setRefusal(null);
    try {
      const job = await api(`/models/${modelId}/jobs`, { method: "POST", body: jobBody(form) });
      go("models", modelId, "jobs", job.id);
    } catch (e) {
      setRefusal({ message: e.message, field: refusedField(e.body) });
      setBusy(false);
    }
  };

  const kind = form.kind;
  const simulating = kind === "simulate" || kind === "benchmark";
  const revisionOptions = (revisions || []).map((r) => (
    <option key={r.id} value={r.id}>
      {revisionLabel(r, head?.id)}
    </option>
  ));
  return (
    <form className="dd-start-job" onSubmit={submit} noValidate aria-label="start a job">
      <h2>Start a job</h2>
      <div className="dd-job-fields">
        <label>
          Kind
          <select {...field("kind")}>
            {KINDS.map((k) => (
              <option key={k}>{k}</option>
            ))}
          </select>
        </label>
        <label>
          Revision
          <select {...field("revision")} disabled={!revisions}>
            {/* no revision sent: the service takes the head as it is when the job starts */}
            <option value="">{head ? `head of ${head.branch} (now #${head.id})` : "head"}</option>
            {revisionOptions}
          </select>
        </label>
        {kind === "generate" && (
          <fieldset className="dd-targets" aria-invalid={refusal?.field === "targets" ? "true" : undefined}>
            <legend>Targets</legend>
            {[...TARGETS, "all"].map((t) => (
              <label key={t}>
                <input
                  type="checkbox"
                  checked={form.targets.includes(t)}
                  onChange={(e) => set("targets", toggleTarget(form.targets, t, e.target.checked))}
                />
                {t}
              </label>
            ))}
          </fieldset>
        )}
        {kind === "benchmark" && (
          <label>
            Against
            <select {...field("against")} disabled={!revisions}>
              {revisionOptions}
            </select>
          </label>
        )}
        {simulating && (
          <>
            <label>
              Scenario
              <select {...field("scenario")}>
                {SCENARIOS.map((s) => (
                  <option key={s}>{s}</option>
                ))}
              </select>
            </label>
            <label title="empty: the scenario's own length">
              Seconds
              <input type="number" step="any" placeholder="scenario's" {...field("seconds")} />
            </label>
            {kind === "simulate" ? (
              <label title="empty: the scenario's seed">
                Seed
                <input type="number" step="1" placeholder="scenario's" {...field("seed")} />
              </label>
            ) : (
              <label title="runs of each revision, seeds 0, 1, ...">
                Seeds
                <input type="number" step="1" {...field("seeds")} />
              </label>
            )}
            <label>
              Controller
              <select {...field("controller")}>
                {CONTROLLERS.map((c) => (
                  <option key={c}>{c}</option>
                ))}
              </select>
            </label>
            <label title="the scenario team that runs this model">
              Team
              <select {...field("team")}>
                <option value="0">0 (first)</option>
                <option value="1">1 (second)</option>
              </select>
            </label>
          </>
        )}
        {kind === "simulate" && (
          <>
            <label title="1 is real time, 0 as fast as it goes">
              Speed
              <input type="number" step="any" {...field("speed")} />
            </label>
            <label className="dd-inline">
              <input type="checkbox" checked={form.stream} onChange={(e) => set("stream", e.target.checked)} />
              stream (watch it live)
            </label>
          </>
        )}
      </div>
      {refusal && (
        <p className="error" role="alert" data-testid="start-error" data-field={refusal.field || undefined}>
          The job was not started: {refusal.message}
        </p>
      )}
      <button type="submit" className="primary" disabled={busy || !revisions}>
        Start {kind}
      </button>
    </form>
  );
}
