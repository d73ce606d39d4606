// A job's state, progress bar and message, as the list and the job's page show them.
import { FINISHED } from "./job";
import { percent } from "./format";

export default function JobProgress({ job }) {
  const value = job.state === "succeeded" ? 100 : percent(job.progress);
  return (
    <span className="dd-job-progress">
      <span className={`dd-job-state job-state-${job.state}`} data-testid="job-state">
        {job.state}
      </span>
      {!FINISHED.has(job.state) && (
        <>
          <progress max="100" value={value} aria-label={`job ${job.id} progress`} />
          <span className="muted">{value}%</span>
        </>
      )}
      {job.message && !FINISHED.has(job.state) && (
        <span className="muted" data-testid="job-message">
          {job.message}
        </span>
      )}
    </span>
  );
}
