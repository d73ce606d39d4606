// #/monitor/NAME: one live run, beTee style (paper section 5): per robot the activations as bars
// and a time plot of the states picked; the frame counter, simulated time, frames dropped, the end.
import { useEffect } from "react";
import { Link } from "react-router";
import { FINISHED, isFailure, jobOfRun, useJob } from "../jobs/job";
import { path } from "../routes";
import JobStatus from "./JobStatus";
import RobotPanel from "./RobotPanel";
import { useRunStream, type RunStatus } from "./stream";
import styles from "./RunView.module.css";

const RETRY_MS = 1000;

const STATUS: Record<RunStatus, string> = {
  connecting: "connecting",
  waiting: "waiting for the run to start",
  live: "live",
  ended: "ended",
  closed: "closed",
};

interface Props {
  /** The run's name: /ws/runs/{name}. */
  name: string;
}

export default function RunView({ name }: Props) {
  const [stream, reconnect] = useRunStream(name);
  const jobId = jobOfRun(name);
  const job = useJob(jobId);
  // A job's run that is not there (yet, or any more while the job is still queued or running):
  // try again, since the job opens it (backend/api/routes/jobs.py) and may be slow to stream.
  const jobGoesOn = jobId !== null && (job === null || (!isFailure(job) && !FINISHED.has(job.state)));
  const notThere = stream.status === "closed" && stream.closed?.code === 4404;
  const retrying = notThere && jobGoesOn;
  useEffect(() => {
    if (!retrying) return undefined;
    const timer = setTimeout(reconnect, RETRY_MS);
    return () => {
      clearTimeout(timer);
    };
  }, [retrying, reconnect, stream]);

  const status: RunStatus = retrying ? "waiting" : stream.status;
  const { frames, time, droppedTotal, latency } = stream.counters;
  const endedEarly = stream.status === "ended" && !stream.robots;
  const { robots, history } = stream;

  return (
    <div className={styles.run}>
      <p>
        <Link to={path("monitor")}>← all runs</Link>
      </p>
      <h2>Run {name}</h2>
      <dl className={styles.stats}>
        <div>
          <dt>status</dt>
          <dd data-testid="run-status" data-status={status}>
            {STATUS[status]}
          </dd>
        </div>
        <div>
          <dt>frames</dt>
          <dd data-testid="run-frames">{frames}</dd>
        </div>
        <div>
          <dt>simulated time</dt>
          <dd data-testid="run-time">{time === null ? "–" : `${time.toFixed(2)} s`}</dd>
        </div>
        <div>
          <dt>dropped</dt>
          <dd data-testid="run-dropped" title="frames the service dropped because this page read too slowly">
            {droppedTotal}
          </dd>
        </div>
        {latency !== null && (
          <div>
            <dt>latency</dt>
            <dd title="from the simulation step (the source's clock) to this page (this computer's clock)">
              {Math.round(latency * 1000)} ms
            </dd>
          </div>
        )}
      </dl>
      {jobId !== null && <JobStatus id={jobId} job={job} />}
      {stream.status === "closed" && !retrying && (
        <div className={styles.closed}>
          <p className="error" role="alert" data-testid="run-error">
            {stream.closed?.text}
          </p>
          <button type="button" onClick={reconnect}>
            Reconnect
          </button>
        </div>
      )}
      {stream.status === "ended" && (
        <p data-testid="run-end">
          {endedEarly
            ? `The run ${name} ended before it started.`
            : `The run ${name} has ended after ${frames} frames.`}
        </p>
      )}
      {robots && history && (
        <div className={styles.robots}>
          {robots.map((robot, i) => (
            <RobotPanel key={`${i}:${robot.name}`} robot={robot} index={i} history={history} />
          ))}
        </div>
      )}
    </div>
  );
}
