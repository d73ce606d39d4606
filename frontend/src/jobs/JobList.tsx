// The model's jobs (GET /api/models/{id}/jobs), newest first. The list is read again every few
// seconds (jobs started elsewhere appear); a job that has not finished follows /ws/jobs/{id}.
import { useEffect, useState } from "react";
import { Link } from "react-router";
import { client, ok, type Schemas } from "../api";
import { path } from "../routes";
import CancelButton from "./CancelButton";
import { errorMessage, formatTime } from "./format";
import { FINISHED, isFailure, useJob } from "./job";
import JobProgress from "./JobProgress";
import styles from "./JobList.module.css";

const REFRESH_MS = 3000;

type Job = Schemas["JobPublic"];

export default function JobList({ modelId }: { modelId: number }) {
  const [jobs, setJobs] = useState<Job[] | null>(null);
  const [error, setError] = useState<string | null>(null);

  useEffect(() => {
    let stopped = false;
    let timer = 0;
    const read = async () => {
      try {
        const listed = await ok(client.GET("/api/models/{model_id}/jobs", { params: { path: { model_id: modelId } } }));
        if (!stopped) {
          setJobs(listed);
          setError(null);
        }
      } catch (e) {
        if (!stopped) setError(errorMessage(e));
      }
      if (!stopped) timer = window.setTimeout(() => void read(), REFRESH_MS);
    };
    void read();
    return () => {
      stopped = true;
      clearTimeout(timer);
    };
  }, [modelId]);

  return (
    <section aria-label="jobs">
      <h2>Jobs</h2>
      {error && (
        <p className="error" role="alert">
          The jobs cannot be read: {error}
        </p>
      )}
      {jobs === null ? (
        !error && <p className="muted">Loading…</p>
      ) : jobs.length === 0 ? (
        <p className="muted">No jobs yet.</p>
      ) : (
        <table data-testid="jobs">
          <thead>
            <tr>
              <th>job</th>
              <th>kind</th>
              <th>revision</th>
              <th>state</th>
              <th>by</th>
              <th>created</th>
              <th />
            </tr>
          </thead>
          <tbody>
            {jobs.map((job) => (
              <JobRow key={job.id} modelId={modelId} listed={job} />
            ))}
          </tbody>
        </table>
      )}
    </section>
  );
}

function JobRow({ modelId, listed }: { modelId: number; listed: Job }) {
  // Only a job that has not finished is watched; a finished one cannot change any more.
  const ended = FINISHED.has(listed.state);
  const live = useJob(ended ? null : listed.id);
  const job = !ended && live && !isFailure(live) ? { ...listed, ...live } : listed;
  const finished = FINISHED.has(job.state);
  return (
    <tr data-testid={`job-${job.id}`} data-state={job.state}>
      <td>
        <Link to={path("models", modelId, "jobs", job.id)}>#{job.id}</Link>
      </td>
      <td>{job.kind}</td>
      <td>#{job.revision_id}</td>
      <td>
        <JobProgress job={job} />
        {job.state === "failed" && job.error && <div className={`error ${styles.clip}`}>{job.error}</div>}
      </td>
      <td>{job.created_by ?? "–"}</td>
      <td>{formatTime(job.created_at)}</td>
      <td>
        <div className={styles.actions}>
          {!finished && job.run && <Link to={path("monitor", job.run)}>watch live</Link>}
          {!finished && <CancelButton job={job} />}
        </div>
      </td>
    </tr>
  );
}
