// A job's state while a page shows it: /ws/jobs/{id} sends it now and at each change until the
// job has finished; if that socket breaks off early, GET /api/jobs/{id} is polled instead.
import { useEffect, useState } from "react";
import { api, socketUrl } from "../api";

export const FINISHED = new Set(["succeeded", "failed", "cancelled"]); // backend/jobs/service.py TERMINAL
const POLL_MS = 1000;

/** The job a run belongs to: `job-12` is the run of simulation job 12 (backend/api/routes/jobs.py). */
export function jobOfRun(name) {
  const match = /^job-(\d+)$/.exec(name || "");
  return match ? Number(match[1]) : null;
}

/** Job `id` as {id, state, progress, message, error}; null until known, {failure} if unreadable. */
export function useJob(id) {
  const [job, setJob] = useState(null);
  useEffect(() => {
    if (id === null) return undefined;
    setJob(null);
    let stopped = false;
    let timer = 0;
    let last = null;
    const show = (value) => {
      last = value;
      if (!stopped) setJob(value);
    };
    const poll = async () => {
      try {
        show(await api(`/jobs/${id}`));
      } catch (e) {
        show({ id, failure: e.message });
        return;
      }
      if (!stopped && !FINISHED.has(last.state)) timer = setTimeout(poll, POLL_MS);
    };
    const ws = new WebSocket(socketUrl(`/ws/jobs/${id}`));
    ws.onmessage = (event) => show(JSON.parse(event.data));
    ws.onclose = (event) => {
      if (stopped || (last && FINISHED.has(last.state))) return;
      if (event.code >= 4000 && event.code < 5000) {
        show({ id, failure: event.reason || `job ${id} cannot be read` });
      } else {
        poll();
      }
    };
    return () => {
      stopped = true;
      clearTimeout(timer);
      ws.onclose = null;
      ws.close();
    };
  }, [id]);
  return job;
}
