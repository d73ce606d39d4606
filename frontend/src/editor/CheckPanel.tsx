// The status line of the draft: one status (status.ts: checked ok, errors, refused by the service,
// not connected, unsaved) with the checker's verdict where there is a checked draft to speak of,
// the connection, and the check's time.
import type { Connection, ConnectionState, ShownCheck } from "./live";
import { draftStatus, verdict, type DraftStatusKind } from "./status";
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
const STATUS_CLASS: Record<DraftStatusKind, string> = {
  ok: styles.ok,
  errors: "error",
  refused: "error",
  offline: styles.waiting,
  unsaved: styles.unsaved,
  checking: "muted",
};

interface Props {
  check: ShownCheck | null;
  connection: Connection;
  sent: number;
  overtaken: number;
  /** Why the service refused the latest draft or the last save, in words. */
  refused: string | null;
  dirty: boolean;
  /** A problem of the page itself (the model or its platform could not be loaded). */
  error: string | null;
}

export function StatusLine({ check, connection, sent, overtaken, refused, dirty, error }: Props) {
  const status = draftStatus({ connection, check, refused, dirty });
  const checked = check && (status.kind === "ok" || status.kind === "errors" || status.kind === "unsaved");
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
      data-state={status.kind}
      data-ok={check ? String(!errors) : undefined}
      data-sent={sent}
      data-answered={answered}
      data-overtaken={overtaken}
    >
      <span className={CONNECTION_CLASS[connection.state] ?? "muted"} data-testid="live-status">
        {CONNECTION[connection.state]}
        {detail}
      </span>
      <strong className={`${styles.verdict} ${STATUS_CLASS[status.kind]}`} data-testid="draft-status">
        {status.text}
        {checked && (
          <>
            {" "}
            <span data-testid="check-verdict">{verdict(check)}</span>
          </>
        )}
      </strong>
      {checked && check.elapsed_ms !== undefined && <span className="muted">checked in {check.elapsed_ms} ms</span>}
      {connection.state === "live" && sent > answered && <span className="muted">checking…</span>}
      {error && (
        <span className="error" role="alert">
          {error}
        </span>
      )}
    </div>
  );
}
