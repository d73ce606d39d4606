// A simulation job's state, progress and, if it failed, why.
export default function JobStatus({ id, job }) {
  if (!job) return <p className="muted" data-testid="job-status">Job {id}: reading its state…</p>;
  if (job.failure) {
    return (
      <p className="error" role="alert" data-testid="job-status">
        Job {id}: {job.failure}
      </p>
    );
  }
  const percent = Math.round((job.progress || 0) * 100);
  return (
    <div className="dd-job" data-testid="job-status" data-state={job.state}>
      <span>
        Job {id}: <strong data-testid="job-state">{job.state}</strong>
      </span>
      <progress max="100" value={percent} aria-label={`job ${id} progress`} />
      <span className="muted">{percent}%</span>
      {job.message && <span className="muted">{job.message}</span>}
      {job.state === "failed" && (
        <p className="error" role="alert" data-testid="job-error">
          {job.error || "the job failed"}
        </p>
      )}
    </div>
  );
}
