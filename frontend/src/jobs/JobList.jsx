// The model's jobs (GET /api/models/{id}/jobs), newest first. The list is read again every few
// seconds (jobs started elsewhere appear); a job that has not finished follows /ws/jobs/{id}.
import { useEffect, useState } from "react";
import { api } from "../api";
import { FINISHED, useJob } from "./job";
import { href } from "../router";
import CancelButton from "./CancelButton";
import { formatTime } from "./format";
import JobProgress from "./JobProgress";

const REFRESH_MS = 3000;

export default function JobList({ modelId }) {
  const [jobs, setJobs] = useState(null);
  const [error, setError] = useState(null);

  useEffect(() => {
    let stopped = false;
    let timer = 0;
    const read = async () => {
      try {
        const listed = await api(`/models/${modelId}/jobs`);
        if (!stopped) {
          setJobs(listed);
          setError(null);
        }
      } catch (e) {
        if (!stopped) setError(e.message);
      }
      if (!stopped) timer = setTimeout(read, REFRESH_MS);
    };
    read();
    return () => {
      stopped = true;
      clearTimeout(timer);
    };
  }, [modelId]);

  return (
    <section className="dd-job-list" aria-label="jobs">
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

function JobRow({ modelId, listed }) {
  // Only a job that has not finished is watched; a finished one cannot change any more.
  const ended = FINISHED.has(listed.state);
  const live = useJob(ended ? null : listed.id);
  const job = !ended && live && !live.failure ? { ...listed, ...live } : listed;
  const finished = FINISHED.has(job.state);
  return (
    <tr data-testid={`job-${job.id}`} data-state={job.state}>
      <td>
        <a href={href("models", modelId, "jobs", job.id)}>#{job.id}</a>
      </td>
      <td>{job.kind}</td>
      <td>#{job.revision_id}</td>
      <td>
        <JobProgress job={job} />
        {job.state === "failed" && job.error && <div className="error dd-clip">{job.error}</div>}
      </td>
      <td>{job.created_by ?? "–"}</td>
      <td>{formatTime(job.created_at)}</td>
      <td>
        <div className="dd-actions">
          {!finished && job.run && <a href={href("monitor", job.run)}>watch live</a>}
          {!finished && <CancelButton job={job} />}
        </div>
      </td>
    </tr>
  );
}
