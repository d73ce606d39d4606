// The checker's answer as pages show it: the diagnostics (severity, code, message, where, line)
// and the static schedule. The editor passes `onPick` to jump to what a row names; the job pages
// show them as they are.
import "./check.css";

export function DiagnosticTable({ diagnostics, onPick }) {
  if (!diagnostics?.length) return <p className="muted">No diagnostics.</p>;
  return (
    <table className={`dd-diagnostics${onPick ? " pickable" : ""}`} data-testid="diagnostics">
      <thead>
        <tr>
          <th>severity</th>
          <th>code</th>
          <th>message</th>
          <th>where</th>
          <th>line</th>
        </tr>
      </thead>
      <tbody>
        {diagnostics.map((d, i) => (
          <tr
            key={i}
            className={`severity-${d.severity}`}
            data-testid="diagnostic"
            data-code={d.code}
            onClick={onPick ? () => onPick(d) : undefined}
          >
            <td>{d.severity}</td>
            <td>
              <code>{d.code}</code>
            </td>
            <td>{d.message}</td>
            <td>{d.processor || d.state || ""}</td>
            <td>{d.line ? `${d.line}:${d.column ?? ""}` : ""}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

/** The schedule in order; with `onPick`, a processor's name selects it (not the superposition). */
export function ScheduleList({ schedule, onPick, empty = "No schedule (the model has errors)." }) {
  if (!schedule?.length) return <p className="muted">{empty}</p>;
  return (
    <ol className="dd-schedule" data-testid="schedule">
      {schedule.map((entry) => (
        <li key={entry.processor}>
          {onPick && entry.kind !== "superposition" ? (
            <button type="button" className="link" onClick={() => onPick({ type: "processor", name: entry.processor })}>
              {entry.processor}
            </button>
          ) : (
            entry.processor
          )}{" "}
          <span className="muted">
            {entry.kind}
            {entry.level ? `, level ${entry.level}` : ""}
          </span>
        </li>
      ))}
    </ol>
  );
}
