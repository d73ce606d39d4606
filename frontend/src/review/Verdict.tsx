// The review verdict of a revision: its state and who set it, the verdicts before, and the buttons
// that set one (the service decides who may: reviewers, owners and admins; its refusal is shown).
import { useState } from "react";
import type { Schemas } from "../api";
import { REVIEW_STATES, timeText, type ReviewState } from "./format";
import ReviewStateBadge from "./ReviewStateBadge";
import styles from "./Verdict.module.css";

const VERDICTS: readonly (readonly [ReviewState, string])[] = [
  ["approved", "Approve"],
  ["changes_requested", "Request changes"],
  ["open", "Reopen"],
];

interface VerdictProps {
  revision: number;
  /** The review state, null while it is read. */
  status: Schemas["ReviewStatus"] | null;
  error: string | null;
  role: Schemas["ModelDetail"]["role"];
  isAdmin: boolean;
  /** Sets a verdict: null once stored, else the service's reason. */
  onSet: (state: ReviewState, comment: string) => Promise<string | null>;
}

export default function Verdict({ revision, status, error, role, isAdmin, onSet }: VerdictProps) {
  const [comment, setComment] = useState("");
  const [busy, setBusy] = useState(false);
  const [refused, setRefused] = useState<string | null>(null);
  const verdicts = status?.history ?? [];
  const latest = verdicts.length ? verdicts[verdicts.length - 1] : null;
  const mayReview = isAdmin || role === "owner" || role === "reviewer";

  const set = async (state: ReviewState) => {
    setBusy(true);
    const message = await onSet(state, comment);
    setBusy(false);
    setRefused(message);
    if (!message) setComment("");
  };

  return (
    <section className={styles.panel} data-testid="verdict">
      <h3>Review of revision {revision}</h3>
      {error ? (
        <p className="error" role="alert">
          The review state cannot be read: {error}
        </p>
      ) : !status ? (
        <p className="muted">Loading…</p>
      ) : (
        <p>
          <ReviewStateBadge state={status.state} testId="review-state" />{" "}
          <span className="muted" data-testid="review-by">
            {latest ? `set by ${latest.reviewer ?? "someone"}, ${timeText(latest.created_at)}` : "no verdict yet"}
          </span>
        </p>
      )}
      <textarea
        aria-label="Verdict comment"
        placeholder="A word on the verdict (optional)"
        rows={2}
        value={comment}
        onChange={(e) => {
          setComment(e.target.value);
        }}
      />
      <div className={styles.row}>
        {VERDICTS.map(([state, label]) => (
          <button key={state} type="button" disabled={busy} onClick={() => void set(state)}>
            {label}
          </button>
        ))}
      </div>
      {!mayReview && <p className="muted">Verdicts take the reviewer or owner role; yours is {role ?? "none"}.</p>}
      {refused && (
        <p className="error" role="alert" data-testid="verdict-error">
          Verdict not set: {refused}
        </p>
      )}
      {verdicts.length > 1 && (
        <details>
          <summary>Earlier verdicts</summary>
          <ul className={styles.verdicts}>
            {verdicts
              .slice(0, -1)
              .reverse()
              .map((r, i) => (
                <li key={i}>
                  {REVIEW_STATES[r.state]} by {r.reviewer ?? "someone"}, {timeText(r.created_at)}
                  {r.comment ? `: ${r.comment}` : ""}
                </li>
              ))}
          </ul>
        </details>
      )}
      {latest?.comment && <p className={styles.verdictComment}>“{latest.comment}”</p>}
    </section>
  );
}
