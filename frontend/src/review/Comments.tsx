// Comments on a revision: a thread (author, time, body, what it is anchored to) and the form that
// adds one, anchored to a processor, a line of its code, a state, or the revision as a whole.
import { useState, type SubmitEvent } from "react";
import type { Schemas } from "../api";
import styles from "./Comments.module.css";
import { anchorText, chosenAnchor, type Anchor } from "./anchors";
import { timeText } from "./format";
import { byName, type Comment, type Document } from "./items";

/** Posts a comment: null once it is stored, else the service's reason. */
export type PostComment = (comment: Schemas["CommentCreate"]) => Promise<string | null>;

export function Thread({ comments, showAnchor = false }: { comments: readonly Comment[]; showAnchor?: boolean }) {
  if (!comments.length) return null;
  return (
    <ul className={styles.thread}>
      {comments.map((c) => (
        <li key={c.id} className={styles.comment} data-testid="comment" data-comment={c.id}>
          <div className={styles.commentHead}>
            <strong>{c.author ?? "someone"}</strong> <span className="muted">{timeText(c.created_at)}</span>
            {(showAnchor || c.line) && <span className={styles.anchor}>on {anchorText(c)}</span>}
          </div>
          <div className={styles.commentBody}>{c.body}</div>
        </li>
      ))}
    </ul>
  );
}

interface CommentFormProps {
  /** Where the comment goes: {processor, line}, {processor}, {state} or {} (the revision). */
  anchor: Anchor;
  onPost: PostComment;
  onClose?: () => void;
}

/** A form for one comment with a fixed anchor. */
export function CommentForm({ anchor, onPost, onClose }: CommentFormProps) {
  const [body, setBody] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const submit = async (event: SubmitEvent<HTMLFormElement>) => {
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
    <form className={styles.commentForm} onSubmit={(e) => void submit(e)} data-testid="comment-form">
      <textarea
        aria-label={`Comment on ${anchorText(anchor)}`}
        placeholder={`Comment on ${anchorText(anchor)}`}
        value={body}
        rows={2}
        onChange={(e) => {
          setBody(e.target.value);
        }}
      />
      <div className={styles.row}>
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
export function ItemComments({ comments, anchor, onPost }: { comments: readonly Comment[]; anchor: Anchor; onPost: PostComment }) {
  const [open, setOpen] = useState(false);
  return (
    <div className={styles.itemComments}>
      <Thread comments={comments} />
      {open ? (
        <CommentForm
          anchor={anchor}
          onPost={onPost}
          onClose={() => {
            setOpen(false);
          }}
        />
      ) : (
        <button
          type="button"
          className={styles.link}
          onClick={() => {
            setOpen(true);
          }}
        >
          Comment on {anchorText(anchor)}
        </button>
      )}
    </div>
  );
}

interface CommentsPanelProps {
  revision: number;
  /** The comments no item of the diff shows. */
  comments: readonly Comment[];
  /** The revision's document: its processors and states to anchor a comment to. */
  document: Document;
  onPost: PostComment;
}

/** The comments of the revision that no item of the diff shows, and a form with a free anchor. */
export function CommentsPanel({ revision, comments, document, onPost }: CommentsPanelProps) {
  const [picked, setPicked] = useState("");
  const [line, setLine] = useState("");
  const processors = [...byName(document, "processors").keys()];
  const states = [...byName(document, "states").keys()];
  const anchor = chosenAnchor(picked, line);
  return (
    <section className={styles.panel} data-testid="comments">
      <h3>Comments on revision {revision}</h3>
      {comments.length ? (
        <Thread comments={comments} showAnchor />
      ) : (
        <p className="muted">No comments besides those shown with the changes.</p>
      )}
      <div className={styles.row}>
        <label>
          on{" "}
          <select
            aria-label="Comment anchor"
            value={picked}
            onChange={(e) => {
              setPicked(e.target.value);
            }}
          >
            <option value="">the revision</option>
            {processors.map((p) => (
              <option key={`p${p}`} value={`processor:${p}`}>
                processor {p}
              </option>
            ))}
            {states.map((s) => (
              <option key={`s${s}`} value={`state:${s}`}>
                state {s}
              </option>
            ))}
          </select>
        </label>
        {picked.startsWith("processor:") && (
          <label>
            line{" "}
            <input
              aria-label="Code line"
              className={styles.lineInput}
              inputMode="numeric"
              value={line}
              onChange={(e) => {
                setLine(e.target.value.replace(/\D/g, ""));
              }}
            />
          </label>
        )}
      </div>
      <CommentForm anchor={anchor} onPost={onPost} />
    </section>
  );
}
