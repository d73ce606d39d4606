// Saving the draft as a revision: a message and Save; when someone else saved first (409), what
// happened, and the two ways on: keep the draft on a new branch, or load their head instead.
import { useState, type Ref, type SyntheticEvent } from "react";
import type { Schemas } from "../api";
import styles from "./SavePanel.module.css";

interface Props {
  dirty: boolean;
  busy: boolean;
  base: number | null;
  branch: string | null;
  notice: string | null;
  error: string | null;
  conflict: Schemas["Conflict"] | null;
  /** The save message, kept by the editor (Ctrl+S saves with it), and its field. */
  message: string;
  onMessage: (message: string) => void;
  messageField: Ref<HTMLInputElement>;
  /** Save with `message` (on a new branch, if named); true once stored. */
  onSave: (message: string, branch?: string) => Promise<boolean>;
  onLoadHead: () => Promise<void>;
}

export default function SavePanel({
  dirty,
  busy,
  base,
  branch,
  notice,
  error,
  conflict,
  message,
  onMessage,
  messageField,
  onSave,
  onLoadHead,
}: Props) {
  const [branchName, setBranchName] = useState("");
  const [confirming, setConfirming] = useState(false);

  const save = async (event: SyntheticEvent) => {
    event.preventDefault();
    if (await onSave(message)) onMessage("");
  };
  const saveBranch = async (event: SyntheticEvent) => {
    event.preventDefault();
    if (await onSave(message, branchName.trim())) {
      onMessage("");
      setBranchName("");
    }
  };
  const loadHead = async () => {
    setConfirming(false);
    await onLoadHead();
  };

  return (
    <div className={styles.save} data-testid="save-panel">
      <form className={styles.row} onSubmit={(event) => void save(event)}>
        <span className="muted" data-testid="base">
          revision {base}
          {branch ? ` on branch ${branch}` : ""}
          {dirty ? " · unsaved changes" : ""}
        </span>
        <input
          aria-label="Save message"
          placeholder="What changed?"
          title="The message of the new revision; Ctrl+S saves"
          ref={messageField}
          value={message}
          onChange={(e) => {
            onMessage(e.target.value);
          }}
        />
        <button type="submit" className="primary" disabled={busy} title="Save the draft as a new revision (Ctrl+S)">
          Save
        </button>
        {notice && (
          <span className={styles.ok} role="status">
            {notice}
          </span>
        )}
        {error && (
          <span className="error" role="alert" data-testid="save-error">
            {error}
          </span>
        )}
      </form>
      {conflict && (
        <div className={styles.conflict} role="alert" data-testid="conflict">
          <p>
            The model changed meanwhile: branch {conflict.branch} moved on to revision {conflict.head.id}
            {conflict.head.author ? ` by ${conflict.head.author}` : ""}
            {conflict.head.message ? ` (“${conflict.head.message}”)` : ""}. Your draft was not stored; it is still
            here.
          </p>
          <form className={styles.row} onSubmit={(event) => void saveBranch(event)}>
            <input
              aria-label="Branch name"
              placeholder="new branch name"
              value={branchName}
              onChange={(e) => {
                setBranchName(e.target.value);
              }}
            />
            <button type="submit" disabled={busy || !branchName.trim()}>
              Save as branch
            </button>
            {!confirming ? (
              <button type="button" onClick={() => {
                  setConfirming(true);
                }} disabled={busy}>
                Load head
              </button>
            ) : (
              <span>
                Discard your draft and load revision {conflict.head.id}?{" "}
                <button type="button" onClick={() => void loadHead()}>
                  Discard draft
                </button>{" "}
                <button type="button" onClick={() => {
                    setConfirming(false);
                  }}>
                  Keep draft
                </button>
              </span>
            )}
          </form>
        </div>
      )}
    </div>
  );
}
