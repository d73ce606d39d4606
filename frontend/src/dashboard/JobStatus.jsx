// A simulation job's state, progress and, if it failed or was cancelled, why; a running or
// queued job can be cancelled from here (POST /api/jobs/{id}/cancel).
import { useState } from "react";
import { api } from "../api";
import { FINISHED } from "../jobs/job";

export default function JobStatus({ id, job }) {
  const [cancelError, setCancelError] = useState(null);
  const [cancelling, setCancelling] = useState(false);
  if (!job) return <p className="muted" data-testid="job-status">Job {id}: reading its state…</p>;
  if (job.failure) {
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
      await api(`/jobs/${id}/cancel`, { method: "POST" });
    } catch (e) {
      setCancelError(e.message); // e.g. it ended meanwhile (409)
      setCancelling(false);
    }
  };
  const percent = Math.round((job.progress || 0) * 100);
  const finished = FINISHED.has(job.state);
  return (
    <div className="dd-job" data-testid="job-status" data-state={job.state}>
      <span>
        Job {id}: <strong data-testid="job-state">{job.state}</strong>
      </span>
      <progress max="100" value={percent} aria-label={`job ${id} progress`} />
      <span className="muted">{percent}%</span>
      {job.message && <span className="muted">{job.message}</span>}
      {!finished && (
        <button type="button" onClick={cancel} disabled={cancelling}>
          Cancel job
        </button>
      )}
      {(job.state === "failed" || job.state === "cancelled") && (
        <p className="error" role="alert" data-testid="job-error">
          {job.error || `the job ${job.state === "failed" ? "failed" : "was cancelled"}`}
        </p>
      )}
      {cancelError && !finished && (
        <p className="error" role="alert">
          The job cannot be cancelled: {cancelError}
        </p>
      )}
    </div>
  );
}
