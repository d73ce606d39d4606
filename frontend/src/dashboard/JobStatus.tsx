// A simulation job's state, progress and, if it failed or was cancelled, why; a running or
// queued job can be cancelled from here (POST /api/jobs/{id}/cancel).
import { useState } from "react";
import { client, ok } from "../api";
import { FINISHED, isFailure, type WatchedJob } from "../jobs/job";
import styles from "./JobStatus.module.css";

interface Props {
  id: number;
  /** What useJob knows of it: its latest event (Schemas["JobEvent"] or ["JobPublic"]), or why not. */
  job: WatchedJob | null;
}

export default function JobStatus({ id, job }: Props) {
  const [cancelError, setCancelError] = useState<string | null>(null);
  const [cancelling, setCancelling] = useState(false);
  if (!job) return <p className="muted" data-testid="job-status">Job {id}: reading its state…</p>;
  if (isFailure(job)) {
    return (
      <p className="error" role="alert" data-testid="job-status">
        Job {id}: {job.failure}
      </p>
    );
  }
  const cancel = async () => {
    setCancelling(true);
    setCancelError(null);
    try {
      await ok(client.POST("/api/jobs/{job_id}/cancel", { params: { path: { job_id: id } } }));
    } catch (e) {
      setCancelError(e instanceof Error ? e.message : String(e)); // e.g. it ended meanwhile (409)
      setCancelling(false);
    }
  };
  const percent = Math.round(job.progress * 100);
  const finished = FINISHED.has(job.state);
  const stopped = job.state === "failed" || job.state === "cancelled";
  return (
    <div className={styles.job} data-testid="job-status" data-state={job.state}>
      <span>
        Job {id}: <strong data-testid="job-state">{job.state}</strong>
      </span>
      <progress max="100" value={percent} aria-label={`job ${id} progress`} />
      <span className="muted">{percent}%</span>
      {job.message && <span className="muted">{job.message}</span>}
      {!finished && (
        <button type="button" onClick={() => void cancel()} disabled={cancelling}>
          Cancel job
        </button>
      )}
      {stopped && (
        <p className={`error ${styles.problem}`} role="alert" data-testid="job-error">
          {job.error || `the job ${job.state === "failed" ? "failed" : "was cancelled"}`}
        </p>
      )}
      {cancelError && !finished && (
        <p className={`error ${styles.problem}`} role="alert">
          The job cannot be cancelled: {cancelError}
        </p>
      )}
    </div>
  );
}
