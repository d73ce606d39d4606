// The checker's answer as a job carries it (check.json, or the result of a job whose model did
// not pass): every diagnostic with its code and place, and the schedule.

export function DiagnosticTable({ diagnostics }) {
  if (!diagnostics?.length) return <p className="muted">No diagnostics.</p>;
  return (
    <table className="dd-job-diagnostics" data-testid="job-diagnostics">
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
          <tr key={i} className={`severity-${d.severity}`} data-testid="job-diagnostic" data-code={d.code}>
            <td className={d.severity === "error" ? "error" : d.severity === "warning" ? "warning" : ""}>
              {d.severity}
            </td>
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

export function Schedule({ schedule }) {
  if (!schedule?.length) return <p className="muted">No schedule (the model has errors).</p>;
  return (
    <ol className="dd-job-schedule" data-testid="job-schedule">
      {schedule.map((entry) => (
        <li key={entry.processor}>
          {entry.processor}{" "}
          <span className="muted">
            {entry.kind}
            {entry.level ? `, level ${entry.level}` : ""}
          </span>
        </li>
      ))}
    </ol>
  );
}

/** A checker answer {ok, diagnostics, schedule}: verdict, diagnostics, schedule. */
export function CheckAnswer({ answer }) {
  const errors = answer.diagnostics.filter((d) => d.severity === "error").length;
  const warnings = answer.diagnostics.filter((d) => d.severity === "warning").length;
  return (
    <div className="dd-check-answer">
      <p data-testid="check-verdict" className={answer.ok ? "dd-job-ok" : "error"}>
        {answer.ok ? "The model passes the checker" : "The model does not pass the checker"}: {errors} error
        {errors === 1 ? "" : "s"}, {warnings} warning{warnings === 1 ? "" : "s"}.
      </p>
      <h4>Diagnostics</h4>
      <DiagnosticTable diagnostics={answer.diagnostics} />
      {answer.schedule && (
        <>
          <h4>Schedule</h4>
          <Schedule schedule={answer.schedule} />
        </>
      )}
    </div>
  );
}
