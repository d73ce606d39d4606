// The review verdict of a revision: its state and who set it, the verdicts before, and the buttons
// that set one (the service decides who may: reviewers, owners and admins; its refusal is shown).
import { useState } from "react";
import { REVIEW_STATES, timeText } from "./format";

const VERDICTS = [
  ["approved", "Approve"],
  ["changes_requested", "Request changes"],
  ["open", "Reopen"],
];

export default function Verdict({ revision, status, error, role, isAdmin, onSet }) {
  const [comment, setComment] = useState("");
  const [busy, setBusy] = useState(false);
  const [refused, setRefused] = useState(null);
  const latest = status?.history.length ? status.history[status.history.length - 1] : null;
  const mayReview = isAdmin || role === "owner" || role === "reviewer";

  const set = async (state) => {
    setBusy(true);
    const message = await onSet(state, comment);
    setBusy(false);
    setRefused(message);
    if (!message) setComment("");
  };

  return (
    <section className="rv-panel" data-testid="verdict">
      <h3>Review of revision {revision}</h3>
      {error ? (
        <p className="error" role="alert">
          The review state cannot be read: {error}
        </p>
      ) : !status ? (
        <p className="muted">Loading…</p>
      ) : (
        <p>
          <span className={`rv-state rv-state-${status.state}`} data-testid="review-state">
            {REVIEW_STATES[status.state]}
          </span>{" "}
          <span className="muted" data-testid="review-by">
            {latest
              ? `set by ${latest.reviewer ?? "someone"}, ${timeText(latest.created_at)}`
              : "no verdict yet"}
          </span>
        </p>
      )}
      <textarea
        aria-label="Verdict comment"
        placeholder="A word on the verdict (optional)"
        rows={2}
        value={comment}
        onChange={(e) => setComment(e.target.value)}
      />
      <div className="rv-row">
        {VERDICTS.map(([state, label]) => (
          <button key={state} type="button" disabled={busy} onClick={() => set(state)}>
            {label}
          </button>
        ))}
      </div>
      {!mayReview && (
        <p className="muted">
          Verdicts take the reviewer or owner role; yours is {role ?? "none"}.
        </p>
      )}
      {refused && (
        <p className="error" role="alert" data-testid="verdict-error">
          Verdict not set: {refused}
        </p>
      )}
      {status?.history.length > 1 && (
        <details>
          <summary>Earlier verdicts</summary>
          <ul className="rv-verdicts">
            {status.history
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
      {latest?.comment && <p className="rv-verdict-comment">“{latest.comment}”</p>}
    </section>
  );
}
