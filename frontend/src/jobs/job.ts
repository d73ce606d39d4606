// A job's state while a page shows it: /ws/jobs/{id} sends it now and at each change until the
// job has finished; if that socket breaks off early, GET /api/jobs/{id} is polled instead.
import { useEffect, useState } from "react";
import { client, ok, socketUrl, type Schemas } from "../api";
import { jobStateValues } from "../client/schema.gen";

type JobState = Schemas["JobState"];

/** The three ends of a job (backend/jobs/spec.py TERMINAL): it changes no more after one. */
export const FINISHED: ReadonlySet<JobState> = new Set(
  jobStateValues.filter((s) => s !== "queued" && s !== "running"),
);
const POLL_MS = 1000;

/** The job a run belongs to: `job-12` is the run of simulation job 12 (backend/api/routes/jobs.py). */
export function jobOfRun(name: string | null | undefined): number | null {
  const match = /^job-(\d+)$/.exec(name ?? "");
  return match ? Number(match[1]) : null;
}

/** A job that cannot be followed: why (e.g. it does not exist, or may not be read). */
export interface JobFailure {
  id: number;
  failure: string;
}

/** What a page knows of a job it follows: its latest event (a whole job when polled), or why not. */
export type WatchedJob = Schemas["JobEvent"] | Schemas["JobPublic"] | JobFailure;

export function isFailure(job: WatchedJob): job is JobFailure {
  return "failure" in job;
}

/** Job `id` as the service reports it, null until known; for id null, nothing is followed. */
export function useJob(id: number | null): WatchedJob | null {
  // Kept with the id it is of: a page that follows another job sees null until that one is known;
  // one that stops following (id null, e.g. the job has ended) keeps the last state seen.
  const [seen, setSeen] = useState<{ id: number; job: WatchedJob } | null>(null);
  useEffect(() => {
    if (id === null) return undefined;
    let stopped = false;
    let timer = 0;
    let last: WatchedJob | null = null;
    const show = (value: WatchedJob) => {
      last = value;
      if (!stopped) setSeen({ id, job: value });
    };
    const goesOn = () => last !== null && !isFailure(last) && !FINISHED.has(last.state);
    const poll = async () => {
      try {
        show(await ok(client.GET("/api/jobs/{job_id}", { params: { path: { job_id: id } } })));
      } catch (e) {
        show({ id, failure: e instanceof Error ? e.message : String(e) });
        return;
      }
      if (!stopped && goesOn()) timer = window.setTimeout(() => void poll(), POLL_MS);
    };
    const ws = new WebSocket(socketUrl(`/ws/jobs/${id}`));
    ws.onmessage = (event: MessageEvent<string>) => {
      // the socket sends JobEvent messages only (backend/messages.py)
      show(JSON.parse(event.data) as Schemas["JobEvent"]);
    };
    ws.onclose = (event) => {
      if (stopped || (last !== null && !isFailure(last) && FINISHED.has(last.state))) return;
      if (event.code >= 4000 && event.code < 5000) {
        show({ id, failure: event.reason || `job ${id} cannot be read` });
      } else {
        void poll();
      }
    };
    return () => {
      stopped = true;
      clearTimeout(timer);
      ws.onclose = null;
      ws.close();
    };
  }, [id]);
  return seen !== null && (id === null || seen.id === id) ? seen.job : null;
}
