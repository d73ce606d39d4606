// One job (#/models/ID/jobs/JOB): its state and progress live over /ws/jobs/{id}, why it failed
// (with the checker's diagnostics when the model did not pass), what it made, and its files.
import { useEffect, useState } from "react";
import { Link } from "react-router";
import { client, ok, type Schemas } from "../api";
import { path } from "../routes";
import Artifacts from "./Artifacts";
import CancelButton from "./CancelButton";
import { CheckAnswer } from "./Diagnostics";
import { duration, errorMessage, formatTime, paramText } from "./format";
import { FINISHED, isFailure, useJob } from "./job";
import JobProgress from "./JobProgress";
import JobResult, { Metrics } from "./JobResult";
import { isCheckAnswer, isMetrics } from "./result";
import { Stat, Stats } from "./Stats";
import page from "./Page.module.css";
import styles from "./JobPage.module.css";

export default function JobPage({ modelId, jobId }: { modelId: number; jobId: number }) {
  const [job, setJob] = useState<Schemas["JobPublic"] | null>(null);
  const [error, setError] = useState<string | null>(null);
  const [ended, setEnded] = useState(false);
  const [attempt, setAttempt] = useState(0);
  const live = useJob(ended ? null : jobId);

  // Read the whole job at first and once more when it has finished (its result and files).
  const finishedLive = live !== null && !isFailure(live) && FINISHED.has(live.state);
  useEffect(() => {
    let stopped = false;
    let timer = 0;
    ok(client.GET("/api/jobs/{job_id}", { params: { path: { job_id: jobId } } }))
      .then((read) => {
        if (stopped) return;
        setJob(read);
        if (FINISHED.has(read.state)) setEnded(true);
        // the socket told of the end before the row said so: read it again shortly
        else if (finishedLive) {
          timer = window.setTimeout(() => {
            setAttempt((n) => n + 1);
          }, 500);
        }
      })
      .catch((e: unknown) => {
        if (!stopped) setError(errorMessage(e));
      });
    return () => {
      stopped = true;
      clearTimeout(timer);
    };
  }, [jobId, finishedLive, attempt]);

  const back = <Link to={path("models", modelId, "jobs")}>← all jobs of this model</Link>;
  if (error) {
    return (
      <div className={page.page}>
        {back}
        <p className="error" role="alert" data-testid="job-error">
          Job {jobId} cannot be read: {error}
        </p>
      </div>
    );
  }
  if (!job) return <div className={`${page.page} muted`}>Reading job {jobId}…</div>;

  // The live state is newer than the read one until the job has ended and been read again.
  const shown = !ended && live && !isFailure(live) ? { ...job, ...live } : job;
  const finished = FINISHED.has(shown.state);
  const { result } = job;
  return (
    <div className={`${page.page} ${page.job}`} data-testid="job-page" data-state={shown.state}>
      {back}
      <h2>
        Job #{job.id}: {job.kind} of revision #{job.revision_id}
      </h2>
      {job.model_id !== modelId && (
        <p className="warning">
          This job belongs to <Link to={path("models", String(job.model_id), "jobs", job.id)}>model {job.model_id}</Link>.
        </p>
      )}
      <div className={styles.status}>
        <JobProgress job={shown} />
        {!finished && <CancelButton job={shown} />}
        {!finished && shown.run && (
          <Link to={path("monitor", shown.run)} data-testid="watch-live">
            watch it live
          </Link>
        )}
      </div>
      <Stats>
        {job.created_at && <Stat label="created" value={formatTime(job.created_at)} />}
        {job.started_at && <Stat label="started" value={formatTime(job.started_at)} />}
        {job.finished_at && <Stat label="finished" value={formatTime(job.finished_at)} />}
        {job.started_at && job.finished_at && <Stat label="ran for" value={duration(job.started_at, job.finished_at)} />}
      </Stats>
      <Params params={job.params} />
      {(shown.state === "failed" || shown.state === "cancelled") && (
        <section aria-label="error" className={styles.failure}>
          <p className="error" role="alert" data-testid="job-error">
            {shown.error || `the job ${shown.state === "failed" ? "failed" : "was cancelled"}`}
          </p>
          {ended && isCheckAnswer(result) && <CheckAnswer answer={result} />}
          {ended && job.kind === "simulate" && isMetrics(result) && <Metrics result={result} />}
        </section>
      )}
      {ended && job.state === "succeeded" && <JobResult job={job} />}
      {ended && <Artifacts job={job} />}
    </div>
  );
}

function Params({ params }: { params: Schemas["JobPublic"]["params"] }) {
  const entries = Object.entries(params);
  if (!entries.length) return null;
  return (
    <p className={styles.params} data-testid="job-params">
      {entries.map(([name, value]) => (
        <span key={name}>
          {name} <code>{paramText(value)}</code>
        </span>
      ))}
    </p>
  );
}
