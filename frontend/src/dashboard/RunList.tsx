// The live runs (GET /api/runs), read again every few seconds; each opens its run view.
import { useEffect, useState } from "react";
import { Link } from "react-router";
import { client, ok, type Schemas } from "../api";
import { path } from "../routes";
import styles from "./RunList.module.css";

const REFRESH_MS = 3000;

export default function RunList() {
  const [runs, setRuns] = useState<Schemas["RunPublic"][] | null>(null);
  const [error, setError] = useState<string | null>(null);

  useEffect(() => {
    let stopped = false;
    let timer = 0;
    const load = async () => {
      try {
        const listed = await ok(client.GET("/api/runs"));
        if (stopped) return;
        setRuns(listed);
        setError(null);
      } catch (e) {
        if (!stopped) setError(e instanceof Error ? e.message : String(e));
      }
      if (!stopped) timer = window.setTimeout(() => void load(), REFRESH_MS);
    };
    void load();
    return () => {
      stopped = true;
      clearTimeout(timer);
    };
  }, []);

  return (
    <section className={styles.runs} aria-label="live runs">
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
                  <Link to={path("monitor", run.name)}>{run.name}</Link>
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
