// The model's revisions, newest first: number, branch, author, message, time, the checker's
// verdict and the review state; two columns of radio buttons pick the pair to compare.
import { href } from "../router";
import { checkText, REVIEW_STATES, timeText } from "./format";

export default function History({ modelId, history, branch, onBranch, base, head, onPick, onMore }) {
  const heads = new Map((history.branches || []).map((b) => [b.head, b.name]));
  return (
    <section className="rv-history" data-testid="history">
      <div className="rv-row">
        <h3>History</h3>
        <label>
          branch{" "}
          <select aria-label="Branch" value={branch} onChange={(e) => onBranch(e.target.value)}>
            <option value="">all branches</option>
            {(history.branches || []).map((b) => (
              <option key={b.name} value={b.name}>
                {b.name}
              </option>
            ))}
          </select>
        </label>
        <span className="muted">Pick a base and a head to compare; a number compares a revision with its parent.</span>
      </div>
      {history.error && (
        <p className="error" role="alert">
          The history cannot be loaded: {history.error}
        </p>
      )}
      <div className="rv-history-scroll">
        <table className="rv-revisions">
          <thead>
            <tr>
              <th title="base">base</th>
              <th title="head">head</th>
              <th>#</th>
              <th>branch</th>
              <th>author</th>
              <th>message</th>
              <th>time</th>
              <th>check</th>
              <th>review</th>
            </tr>
          </thead>
          <tbody>
            {history.revisions.map((r) => (
              <tr
                key={r.id}
                data-testid={`revision-${r.id}`}
                className={r.id === head ? "rv-picked-head" : r.id === base ? "rv-picked-base" : ""}
              >
                <td>
                  <input
                    type="radio"
                    name="base"
                    aria-label={`base ${r.id}`}
                    checked={r.id === base}
                    onChange={() => onPick(r.id, head)}
                  />
                </td>
                <td>
                  <input
                    type="radio"
                    name="head"
                    aria-label={`head ${r.id}`}
                    checked={r.id === head}
                    onChange={() => onPick(base, r.id)}
                  />
                </td>
                <td>
                  <a href={href("models", modelId, "review", r.id)}>{r.id}</a>
                </td>
                <td>
                  {r.branch}
                  {heads.get(r.id) === r.branch && <span className="rv-head-mark"> head</span>}
                </td>
                <td>{r.author ?? "—"}</td>
                <td className="rv-message">{r.message || <span className="muted">(no message)</span>}</td>
                <td className="rv-time">{timeText(r.created_at)}</td>
                <td className={r.ok === false ? "error" : r.ok ? "rv-ok" : "muted"} data-testid="check-cell">
                  {checkText(r.ok)}
                </td>
                <td data-testid="review-cell">
                  <span className={`rv-state rv-state-${r.review_state}`}>{REVIEW_STATES[r.review_state]}</span>
                </td>
              </tr>
            ))}
          </tbody>
        </table>
        {history.more && (
          <button type="button" onClick={onMore}>
            Older revisions
          </button>
        )}
      </div>
    </section>
  );
}
