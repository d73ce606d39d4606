// Comments on a revision: a thread (author, time, body, what it is anchored to) and the form that
// adds one, anchored to a processor, a line of its code, a state, or the revision as a whole.
import { useState } from "react";
import { anchorText, timeText } from "./format";

export function Thread({ comments, showAnchor = false }) {
  if (!comments.length) return null;
  return (
    <ul className="rv-thread">
      {comments.map((c) => (
        <li key={c.id} data-testid="comment" data-comment={c.id}>
          <div className="rv-comment-head">
            <strong>{c.author ?? "someone"}</strong> <span className="muted">{timeText(c.created_at)}</span>
            {(showAnchor || c.line) && <span className="rv-anchor">on {anchorText(c)}</span>}
          </div>
          <div className="rv-comment-body">{c.body}</div>
        </li>
      ))}
    </ul>
  );
}

/** A form for one comment with a fixed anchor ({processor, line} or {state} or {}); `onPost`
 * answers an error message, or null once the comment is stored. */
export function CommentForm({ anchor, onPost, onClose, label = "Comment" }) {
  const [body, setBody] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState(null);
  const submit = async (event) => {
    event.preventDefault();
    setBusy(true);
    const refused = await onPost({ ...anchor, body });
    setBusy(false);
    setError(refused);
    if (!refused) {
      setBody("");
      onClose?.();
    }
  };
  return (
    <form className="rv-comment-form" onSubmit={submit} data-testid="comment-form">
      <textarea
        aria-label={`${label} on ${anchorText(anchor)}`}
        placeholder={`Comment on ${anchorText(anchor)}`}
        value={body}
        rows={2}
        onChange={(e) => setBody(e.target.value)}
      />
      <div className="rv-row">
        <button type="submit" className="primary" disabled={busy || !body.trim()}>
          Post comment
        </button>
        {onClose && (
          <button type="button" onClick={onClose}>
            Cancel
          </button>
        )}
        {error && (
          <span className="error" role="alert" data-testid="comment-error">
            Not posted: {error}
          </span>
        )}
      </div>
    </form>
  );
}

/** A thread under an item of the diff with a button that opens the form for one more. */
export function ItemComments({ comments, anchor, onPost }) {
  const [open, setOpen] = useState(false);
  return (
    <div className="rv-item-comments">
      <Thread comments={comments} />
      {open ? (
        <CommentForm anchor={anchor} onPost={onPost} onClose={() => setOpen(false)} />
      ) : (
        <button type="button" className="link" onClick={() => setOpen(true)}>
          Comment on {anchorText(anchor)}
        </button>
      )}
    </div>
  );
}

/** The comments of the revision that no item of the diff shows, and a form with a free anchor. */
export function CommentsPanel({ revision, comments, document, onPost }) {
  const [anchor, setAnchor] = useState("");
  const [line, setLine] = useState("");
  const processors = (Array.isArray(document?.processors) ? document.processors : []).map((p) => p?.name);
  const states = (Array.isArray(document?.states) ? document.states : []).map((s) => s?.name);
  const [kind, name] = anchor ? anchor.split(":") : [null, null];
  const chosen =
    kind === "processor"
      ? { processor: name, ...(line.trim() ? { line: Number(line) } : {}) }
      : kind === "state"
        ? { state: name }
        : {};
  return (
    <section className="rv-panel" data-testid="comments">
      <h3>Comments on revision {revision}</h3>
      {comments.length ? (
        <Thread comments={comments} showAnchor />
      ) : (
        <p className="muted">No comments besides those shown with the changes.</p>
      )}
      <div className="rv-row">
        <label>
          on{" "}
          <select aria-label="Comment anchor" value={anchor} onChange={(e) => setAnchor(e.target.value)}>
            <option value="">the revision</option>
            {processors.filter(Boolean).map((p) => (
              <option key={`p${p}`} value={`processor:${p}`}>
                processor {p}
              </option>
            ))}
            {states.filter(Boolean).map((s) => (
              <option key={`s${s}`} value={`state:${s}`}>
                state {s}
              </option>
            ))}
          </select>
        </label>
        {kind === "processor" && (
          <label>
            line{" "}
            <input
              aria-label="Code line"
              className="rv-line-input"
              inputMode="numeric"
              value={line}
              onChange={(e) => setLine(e.target.value.replace(/\D/g, ""))}
            />
          </label>
        )}
      </div>
      <CommentForm anchor={chosen} onPost={onPost} />
    </section>
  );
}
