// Start a job on a revision of the model (POST /api/models/{id}/jobs): the kind, the revision
// (default the head of the default branch) and the kind's parameters. The service judges the
// values; a refusal is shown with the field it names, next to that field.
import { useEffect, useState, type SyntheticEvent } from "react";
import { useNavigate } from "react-router";
import { ApiError, client, ok, type Schemas } from "../api";
import { path } from "../routes";
import { errorMessage } from "./format";
import {
  CONTROLLERS,
  INITIAL,
  KINDS,
  SCENARIOS,
  TARGETS,
  jobBody,
  refusedField,
  toggleTarget,
  type JobForm,
  type Target,
} from "./params";
import styles from "./StartJob.module.css";

type Revision = Schemas["RevisionSummary"];

/** The form's fields typed as text (the others are picked from the service's lists). */
type TextField = "revision" | "scenario" | "seconds" | "seed" | "team" | "speed" | "against" | "seeds";

interface Refusal {
  message: string;
  /** the field the service names, if any */
  field: string | null;
}

function revisionLabel(r: Revision, head: number | null | undefined): string {
  const message = r.message ? ` ${r.message.split("\n")[0].slice(0, 60)}` : "";
  const verdict = r.ok === false ? " (has errors)" : "";
  return `#${r.id} ${r.branch}${r.id === head ? " (head)" : ""}${message}${verdict}`;
}

/** The value of a list of the service's if it is one of them (a select's value is a string). */
function picked<T extends string>(values: readonly T[], value: string): T | undefined {
  return values.find((v) => v === value);
}

export default function StartJob({ modelId }: { modelId: number }) {
  const navigate = useNavigate();
  const [revisions, setRevisions] = useState<Revision[] | null>(null);
  const [head, setHead] = useState<{ id: number | null; branch: string } | null>(null);
  const [form, setForm] = useState<JobForm>(INITIAL);
  const [refusal, setRefusal] = useState<Refusal | null>(null);
  const [busy, setBusy] = useState(false);

  useEffect(() => {
    const model_id = modelId;
    Promise.all([
      ok(client.GET("/api/models/{model_id}", { params: { path: { model_id } } })),
      ok(client.GET("/api/models/{model_id}/revisions", { params: { path: { model_id }, query: { limit: 200 } } })),
    ])
      .then(([model, listed]) => {
        setHead({ id: model.head, branch: model.default_branch });
        setRevisions(listed);
        // benchmark: compare with the revision before the head, if there is one
        const other = listed.find((r) => r.id !== model.head) ?? listed.at(0);
        setForm((f) => ({ ...f, against: other ? String(other.id) : "" }));
      })
      .catch((e: unknown) => {
        setRefusal({ message: `the revisions cannot be read: ${errorMessage(e)}`, field: null });
      });
  }, [modelId]);

  const set = <K extends keyof JobForm>(name: K, value: JobForm[K]) => {
    setForm((f) => ({ ...f, [name]: value }));
  };
  const invalid = (name: string) => (refusal?.field === name ? ("true" as const) : undefined);
  const field = (name: TextField) => ({
    name,
    value: form[name],
    onChange: (e: { target: { value: string } }) => {
      set(name, e.target.value);
    },
    "aria-invalid": invalid(name),
  });

  const submit = async (event: SyntheticEvent<HTMLFormElement>) => {
    event.preventDefault();
    setBusy(true);
    setRefusal(null);
    try {
      const job = await ok(
        client.POST("/api/models/{model_id}/jobs", { params: { path: { model_id: modelId } }, body: jobBody(form) }),
      );
      void navigate(path("models", modelId, "jobs", job.id));
    } catch (e) {
      setRefusal({ message: errorMessage(e), field: e instanceof ApiError ? refusedField(e.body) : null });
      setBusy(false);
    }
  };

  const kind = form.kind;
  const simulating = kind === "simulate" || kind === "benchmark";
  const revisionOptions = (revisions ?? []).map((r) => (
    <option key={r.id} value={r.id}>
      {revisionLabel(r, head?.id)}
    </option>
  ));
  const targets: readonly Target[] = [...TARGETS, "all"];
  return (
    <form className={styles.form} onSubmit={(e) => void submit(e)} noValidate aria-label="start a job">
      <h2>Start a job</h2>
      <div className={styles.fields}>
        <label>
          Kind
          <select
            name="kind"
            value={kind}
            onChange={(e) => {
              set("kind", picked(KINDS, e.target.value) ?? kind);
            }}
            aria-invalid={invalid("kind")}
          >
            {KINDS.map((k) => (
              <option key={k}>{k}</option>
            ))}
          </select>
        </label>
        <label>
          Revision
          <select {...field("revision")} className={styles.revision} disabled={!revisions}>
            {/* no revision sent: the service takes the head as it is when the job starts */}
            <option value="">{head ? `head of ${head.branch} (now #${String(head.id)})` : "head"}</option>
            {revisionOptions}
          </select>
        </label>
        {kind === "generate" && (
          <fieldset className={styles.targets} aria-invalid={invalid("targets")}>
            <legend>Targets</legend>
            {targets.map((t) => (
              <label key={t}>
                <input
                  type="checkbox"
                  checked={form.targets.includes(t)}
                  onChange={(e) => {
                    set("targets", toggleTarget(form.targets, t, e.target.checked));
                  }}
                />
                {t}
              </label>
            ))}
          </fieldset>
        )}
        {kind === "benchmark" && (
          <label>
            Against
            <select {...field("against")} className={styles.revision} disabled={!revisions}>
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
              <select
                name="controller"
                value={form.controller}
                onChange={(e) => {
                  set("controller", picked(CONTROLLERS, e.target.value) ?? form.controller);
                }}
                aria-invalid={invalid("controller")}
              >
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
            <label className={styles.inline}>
              <input
                type="checkbox"
                checked={form.stream}
                onChange={(e) => {
                  set("stream", e.target.checked);
                }}
              />
              stream (watch it live)
            </label>
          </>
        )}
      </div>
      {refusal && (
        <p className="error" role="alert" data-testid="start-error" data-field={refusal.field ?? undefined}>
          The job was not started: {refusal.message}
        </p>
      )}
      <button type="submit" className="primary" disabled={busy || !revisions}>
        Start {kind}
      </button>
    </form>
  );
}
