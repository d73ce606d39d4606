// One job (#/models/ID/jobs/JOB): its state and progress live over /ws/jobs/{id}, why it failed
// (with the checker's diagnostics when the model did not pass), what it made, and its files.
import { useEffect, useState } from "react";
import { api } from "../api";
import { FINISHED, useJob } from "./job";
import { href } from "../router";
import Artifacts from "./Artifacts";
import CancelButton from "./CancelButton";
import { CheckAnswer } from "./Diagnostics";
import { duration, formatTime } from "./format";
import JobProgress from "./JobProgress";
import JobResult, { Metrics } from "./JobResult";

export default function JobPage({ modelId, jobId }) {
  const [job, setJob] = useState(null);
  const [error, setError] = useState(null);
  const [ended, setEnded] = useState(false);
  const [attempt, setAttempt] = useState(0);
  const live = useJob(ended ? null : jobId);

  // Read the whole job at first and once more when it has finished (its result and files).
  const finishedLive = live && FINISHED.has(live.state);
  useEffect(() => {
    let stopped = false;
    let timer = 0;
    api(`/jobs/${jobId}`)
      .then((read) => {
        if (stopped) return;
        setJob(read);
        if (FINISHED.has(read.state)) setEnded(true);
        // the socket told of the end before the row said so: read it again shortly
        else if (finishedLive) timer = setTimeout(() => setAttempt((n) => n + 1), 500);
      })
      .catch((e) => !stopped && setError(e.message));
    return () => {
      stopped = true;
      clearTimeout(timer);
    };
  }, [jobId, finishedLive, attempt]);

  const back = (
    <a href={href("models", modelId, "jobs")} className="dd-back">
      ← all jobs of this model
    </a>
  );
  if (error) {
    return (
      <div className="page dd-jobs">
        {back}
        <p className="error" role="alert" data-testid="job-error">
          Job {jobId} cannot be read: {error}
        </p>
      </div>
    );
  }
  if (!job) return <div className="page muted">Reading job {jobId}…</div>;

  // The live state is newer than the read one until the job has ended and been read again.
  const shown = !ended && live && !live.failure ? { ...job, ...live } : job;
  const finished = FINISHED.has(shown.state);
  return (
    <div className="page dd-jobs dd-job-page" data-testid="job-page" data-state={shown.state}>
      {back}
      <h2>
        Job #{job.id}: {job.kind} of revision #{job.revision_id}
      </h2>
      {job.model_id !== modelId && (
        <p className="warning">
          This job belongs to <a href={href("models", job.model_id, "jobs", job.id)}>model {job.model_id}</a>.
        </p>
      )}
      <div className="dd-job-status">
        <JobProgress job={shown} />
        {!finished && <CancelButton job={shown} />}
        {!finished && shown.run && (
          <a href={href("monitor", shown.run)} data-testid="watch-live">
            watch it live
          </a>
        )}
      </div>
      <dl className="dd-job-stats">
        <Time label="created" at={job.created_at} />
        <Time label="started" at={job.started_at} />
        <Time label="finished" at={job.finished_at} />
        {job.started_at && job.finished_at && (
          <div>
            <dt>ran for</dt>
            <dd>{duration(job.started_at, job.finished_at)}</dd>
          </div>
        )}
      </dl>
      <Params params={job.params} />
      {(shown.state === "failed" || shown.state === "cancelled") && (
        <section aria-label="error" className="dd-failure">
          <p className="error" role="alert" data-testid="job-error">
            {shown.error || `the job ${shown.state === "failed" ? "failed" : "was cancelled"}`}
          </p>
          {ended && job.result?.diagnostics && <CheckAnswer answer={job.result} />}
          {ended && job.kind === "simulate" && job.result?.shots && <Metrics result={job.result} />}
        </section>
      )}
      {ended && job.state === "succeeded" && <JobResult job={job} />}
      {ended && <Artifacts job={job} />}
    </div>
  );
}

function Time({ label, at }) {
  if (!at) return null;
  return (
    <div>
      <dt>{label}</dt>
      <dd>{formatTime(at)}</dd>
    </div>
  );
}

function Params({ params }) {
  const entries = Object.entries(params || {});
  if (!entries.length) return null;
  return (
    <p className="dd-params" data-testid="job-params">
      {entries.map(([name, value]) => (
        <span key={name}>
          {name} <code>{Array.isArray(value) ? value.join(", ") : String(value)}</code>
        </span>
      ))}
    </p>
  );
}
