// The model's revisions, newest first: number, branch, author, message, time, the checker's
// verdict and the review state; two columns of radio buttons pick the pair to compare.
import { Link } from "react-router";
import { path } from "../routes";
import { checkText, timeText } from "./format";
import styles from "./History.module.css";
import { isBranchHead } from "./revisionList";
import ReviewStateBadge from "./ReviewStateBadge";
import type { HistoryAnswer } from "./service";

interface HistoryProps {
  modelId: number;
  history: HistoryAnswer;
  /** The branch shown, "" for all. */
  branch: string;
  onBranch: (branch: string) => void;
  base: number | null;
  head: number | null;
  onPick: (base: number | null, head: number | null) => void;
  onMore: () => void;
}

export default function History({ modelId, history, branch, onBranch, base, head, onPick, onMore }: HistoryProps) {
  const rowClass = (id: number) => (id === head ? styles.pickedHead : id === base ? styles.pickedBase : undefined);
  return (
    <section className={styles.history} data-testid="history">
      <div className={styles.row}>
        <h3>History</h3>
        <label>
          branch{" "}
          <select
            aria-label="Branch"
            value={branch}
            onChange={(e) => {
              onBranch(e.target.value);
            }}
          >
            <option value="">all branches</option>
            {history.branches.map((b) => (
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
      <div className={styles.scroll}>
        <table className={styles.revisions}>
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
              <tr key={r.id} data-testid={`revision-${r.id}`} className={rowClass(r.id)}>
                <td>
                  <input
                    type="radio"
                    name="base"
                    aria-label={`base ${r.id}`}
                    checked={r.id === base}
                    onChange={() => {
                      onPick(r.id, head);
                    }}
                  />
                </td>
                <td>
                  <input
                    type="radio"
                    name="head"
                    aria-label={`head ${r.id}`}
                    checked={r.id === head}
                    onChange={() => {
                      onPick(base, r.id);
                    }}
                  />
                </td>
                <td>
                  <Link to={path("models", modelId, "review", r.id)}>{r.id}</Link>
                </td>
                <td>
                  {r.branch}
                  {isBranchHead(r, history.branches) && <span className={styles.headMark}> head</span>}
                </td>
                <td>{r.author ?? "—"}</td>
                <td className={styles.message}>{r.message || <span className="muted">(no message)</span>}</td>
                <td className={styles.time}>{timeText(r.created_at)}</td>
                <td className={r.ok === false ? "error" : r.ok ? styles.ok : "muted"} data-testid="check-cell">
                  {checkText(r.ok)}
                </td>
                <td data-testid="review-cell">
                  <ReviewStateBadge state={r.review_state} />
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
