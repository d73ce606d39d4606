// A job's state, progress bar and message, as the list and the job's page show them.
import type { Schemas } from "../api";
import { FINISHED } from "./job";
import { percent } from "./format";
import styles from "./JobProgress.module.css";

type JobState = Schemas["JobState"];

const STATE_CLASS: Partial<Record<JobState, string>> = {
  succeeded: styles.succeeded,
  failed: styles.failed,
  cancelled: styles.cancelled,
  running: styles.running,
};

export default function JobProgress({ job }: { job: Pick<Schemas["JobEvent"], "id" | "state" | "progress" | "message"> }) {
  const value = job.state === "succeeded" ? 100 : percent(job.progress);
  const finished = FINISHED.has(job.state);
  return (
    <span className={styles.progress}>
      <span className={`${styles.state} ${STATE_CLASS[job.state] ?? ""}`} data-testid="job-state">
        {job.state}
      </span>
      {!finished && (
        <>
          <progress max="100" value={value} aria-label={`job ${job.id} progress`} />
          <span className="muted">{value}%</span>
        </>
      )}
      {job.message && !finished && (
        <span className="muted" data-testid="job-message">
          {job.message}
        </span>
      )}
    </span>
  );
}
