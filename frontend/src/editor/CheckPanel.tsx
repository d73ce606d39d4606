// The checker's answer for the draft as a status line: the connection, ok or the count of
// problems, the check's time, and a message the service refused.
import type { Connection, ConnectionState, ShownCheck } from "./live";
import styles from "./CheckPanel.module.css";

const CONNECTION: Record<ConnectionState, string> = {
  connecting: "connecting…",
  live: "live",
  reconnecting: "connection lost, reconnecting; the draft is sent again once it is back",
  refused: "refused",
  closed: "closed",
};
const CONNECTION_CLASS: Partial<Record<ConnectionState, string>> = {
  connecting: styles.waiting,
  reconnecting: styles.waiting,
  refused: "error",
};

export function plural(n: number, word: string): string {
  return `${n} ${word}${n === 1 ? "" : "s"}`;
}

/** What the status line says of a check: "not checked yet", "ok", "2 errors", with its warnings. */
export function verdict(check: ShownCheck | null): string {
  if (!check) return "not checked yet";
  const errors = check.diagnostics.filter((d) => d.severity === "error").length;
  const warnings = check.diagnostics.filter((d) => d.severity === "warning").length;
  return `${errors ? plural(errors, "error") : "ok"}${warnings ? `, ${plural(warnings, "warning")}` : ""}`;
}

interface Props {
  check: ShownCheck | null;
  connection: Connection;
  sent: number;
  overtaken: number;
  error: string | null;
}

export function StatusLine({ check, connection, sent, overtaken, error }: Props) {
  const errors = (check?.diagnostics ?? []).filter((d) => d.severity === "error").length;
  const answered = check?.seq ?? 0;
  const detail = connection.detail
    ? connection.state === "reconnecting"
      ? ` (${connection.detail})`
      : `: ${connection.detail}`
    : "";
  return (
    <div
      className={styles.status}
      data-testid="check-status"
      data-ok={check ? String(!errors) : undefined}
      data-sent={sent}
      data-answered={answered}
      data-overtaken={overtaken}
    >
      <span className={CONNECTION_CLASS[connection.state]} data-testid="live-status">
        {CONNECTION[connection.state]}
        {detail}
      </span>
      <span className={errors ? "error" : styles.ok} data-testid="check-verdict">
        {verdict(check)}
      </span>
      {check?.elapsed_ms !== undefined && <span className="muted">checked in {check.elapsed_ms} ms</span>}
      {connection.state === "live" && sent > answered && <span className="muted">checking…</span>}
      {error && (
        <span className="error" role="alert">
          {error}
        </span>
      )}
    </div>
  );
}
