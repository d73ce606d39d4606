// The live runs (GET /api/runs), read again every few seconds; each opens its run view.
import { useEffect, useState } from "react";
import { api } from "../api";
import { href } from "../router";
import "./dashboard.css";

const REFRESH_MS = 3000;

export default function RunList() {
  const [runs, setRuns] = useState(null);
  const [error, setError] = useState(null);

  useEffect(() => {
    let stopped = false;
    let timer = 0;
    const load = async () => {
      try {
        const listed = await api("/runs");
        if (stopped) return;
        setRuns(listed);
        setError(null);
      } catch (e) {
        if (!stopped) setError(e.message);
      }
      if (!stopped) timer = setTimeout(load, REFRESH_MS);
    };
    load();
    return () => {
      stopped = true;
      clearTimeout(timer);
    };
  }, []);

  return (
    <section className="dd-runs" aria-label="live runs">
      <h2>Live runs</h2>
      {error && (
        <p className="error" role="alert">
          The live runs cannot be read: {error}
        </p>
      )}
      {runs === null && !error && <p className="muted">Loading…</p>}
      {runs && runs.length === 0 && <p className="muted">No live runs.</p>}
      {runs && runs.length > 0 && (
        <table data-testid="runs">
          <thead>
            <tr>
              <th>run</th>
              <th>source</th>
              <th>robots</th>
              <th>frames</th>
              <th>watching</th>
              <th>started</th>
            </tr>
          </thead>
          <tbody>
            {runs.map((run) => (
              <tr key={run.name}>
                <td>
                  <a href={href("monitor", run.name)}>{run.name}</a>
                </td>
                <td>{run.live ? run.source : `${run.source}, waiting for its source`}</td>
                <td>{run.robots}</td>
                <td>{run.frames}</td>
                <td>{run.clients}</td>
                <td>{new Date(run.started_at).toLocaleTimeString()}</td>
              </tr>
            ))}
          </tbody>
        </table>
      )}
    </section>
  );
}
