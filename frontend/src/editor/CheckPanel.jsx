// The checker's answer for the draft: a status line (connection, ok or the count of problems,
// the check's time), every diagnostic, and the static schedule.
const CONNECTION = {
  connecting: "connecting…",
  live: "live",
  reconnecting: "connection lost, reconnecting; the draft is sent again once it is back",
  refused: "refused",
  closed: "closed",
};

function plural(n, word) {
  return `${n} ${word}${n === 1 ? "" : "s"}`;
}

export function StatusLine({ check, connection, sent, overtaken, error }) {
  const diagnostics = check?.diagnostics || [];
  const errors = diagnostics.filter((d) => d.severity === "error").length;
  const warnings = diagnostics.filter((d) => d.severity === "warning").length;
  const verdict = !check ? "not checked yet" : errors ? plural(errors, "error") : "ok";
  return (
    <div
      className="dd-status"
      data-testid="check-status"
      data-ok={check ? String(!errors) : undefined}
      data-sent={sent}
      data-answered={check?.seq ?? 0}
      data-overtaken={overtaken}
    >
      <span className={`dd-connection state-${connection.state}`} data-testid="live-status">
        {CONNECTION[connection.state] || connection.state}
        {connection.detail ? (connection.state === "reconnecting" ? ` (${connection.detail})` : `: ${connection.detail}`) : ""}
      </span>
      <span className={errors ? "error" : "dd-ok"} data-testid="check-verdict">
        {verdict}
        {check && warnings ? `, ${plural(warnings, "warning")}` : ""}
      </span>
      {check?.elapsed_ms !== undefined && <span className="muted">checked in {check.elapsed_ms} ms</span>}
      {connection.state === "live" && sent > (check?.seq ?? 0) && <span className="muted">checking…</span>}
      {error && (
        <span className="error" role="alert">
          {error}
        </span>
      )}
    </div>
  );
}
