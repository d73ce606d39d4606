// Team review of a stored model (#/models/ID/review[/BASE]/HEAD): the history to pick two
// revisions from, their structural diff with the comments anchored in it, and the head's verdict.
import { useMemo, useState } from "react";
import { useNavigate } from "react-router";
import type { Schemas } from "../api";
import { path } from "../routes";
import { CommentsPanel } from "./Comments";
import { parseRoute, type Missing } from "./comparison";
import DiffView from "./DiffView";
import { checkText, timeText } from "./format";
import History from "./History";
import { diffItems, placeComments } from "./items";
import styles from "./Review.module.css";
import { comparedHead, useComparison, useHistory, useModel, useRevisionReview } from "./service";
import Verdict from "./Verdict";

function RevisionLine({ label, revision }: { label: "base" | "head"; revision: Schemas["RevisionPublic"] }) {
  return (
    <div className={styles.revision} data-testid={`compare-${label}`}>
      <span className={styles.label}>{label}</span> <strong>revision {revision.id}</strong> on {revision.branch} by{" "}
      {revision.author ?? "—"}, {timeText(revision.created_at)}: {revision.message || <em>(no message)</em>}{" "}
      <span className={revision.ok === false ? "error" : styles.ok}>check {checkText(revision.ok, revision.check)}</span>
    </div>
  );
}

function MissingRevisions({ missing }: { missing: Missing[] }) {
  return (
    <div className="error" role="alert" data-testid="review-missing">
      {missing.map((m) => (
        <p key={m.id}>
          Revision {m.id} is missing: the service answers “{m.message}”. Pick revisions from the history.
        </p>
      ))}
    </div>
  );
}

interface ReviewProps {
  modelId: number;
  /** The parts of the address after "review": [], [HEAD] or [BASE, HEAD]. */
  route: string[];
  user: Schemas["UserPublic"] | null;
}

export default function Review({ modelId, route, user }: ReviewProps) {
  const navigate = useNavigate();
  const routeKey = route.join("/");
  // Others save meanwhile: the head and the history are read again on every move and on Refresh.
  const [refreshed, setRefreshed] = useState(0);
  const reloadKey = `${routeKey}#${refreshed}`;
  const model = useModel(modelId, reloadKey);
  const [branch, setBranch] = useState("");
  const history = useHistory(modelId, branch, reloadKey);
  const picked = useMemo(() => parseRoute(routeKey.split("/")), [routeKey]);
  const compared = useComparison(modelId, picked, model.value?.head ?? null);
  const head = comparedHead(compared);
  const review = useRevisionReview(modelId, head?.id ?? null, history.reload, reloadKey);
  const items = useMemo(
    () => (compared.kind === "pair" ? diffItems(compared.diff, compared.base.document, compared.head.document) : null),
    [compared],
  );
  const placed = useMemo(() => placeComments(items, review.comments.list), [items, review.comments.list]);

  if (model.error && !model.value) {
    return (
      <div className={`${styles.page} error`} role="alert">
        Model {modelId}: {model.error}
      </div>
    );
  }
  if (!model.value) return <div className={`${styles.page} muted`}>Loading model {modelId}…</div>;

  const pick = (base: number | null, head: number | null) => {
    if (base !== null && head !== null) void navigate(path("models", modelId, "review", base, head));
    else if (head !== null) void navigate(path("models", modelId, "review", head));
  };
  // The pair as the address names it, while it loads; then as the service found it.
  const shownBase = picked.base ?? (compared.kind === "pair" ? compared.base.id : null);
  const shownHead = picked.head ?? head?.id ?? null;

  return (
    <div className={styles.page} data-testid="review-page">
      <div className={styles.row}>
        <h2>Review of {model.value.name}</h2>
        <button
          type="button"
          onClick={() => {
            setRefreshed((n) => n + 1);
          }}
        >
          Refresh
        </button>
      </div>
      {model.error && (
        <p className="error" role="alert">
          The model cannot be read again: {model.error}
        </p>
      )}
      <History
        modelId={modelId}
        history={history}
        branch={branch}
        onBranch={setBranch}
        base={shownBase}
        head={shownHead}
        onPick={pick}
        onMore={history.loadMore}
      />
      {picked.bad !== null ? (
        <p className="error" role="alert" data-testid="review-missing">
          This address names no revisions: {picked.bad}.
        </p>
      ) : compared.kind === "loading" ? (
        <p className="muted">Loading the revisions…</p>
      ) : compared.kind === "error" ? (
        <p className="error" role="alert" data-testid="review-error">
          The comparison cannot be loaded: {compared.error}
        </p>
      ) : compared.kind === "missing" ? (
        <MissingRevisions missing={compared.missing} />
      ) : (
        <div className={styles.body}>
          <div className={styles.main}>
            {compared.kind === "pair" && <RevisionLine label="base" revision={compared.base} />}
            <RevisionLine label="head" revision={compared.head} />
            {compared.kind === "first" ? (
              <p className="muted" data-testid="diff-summary">
                Revision {compared.head.id} is the first of the model: it has no parent to compare with.
              </p>
            ) : (
              items && <DiffView diff={compared.diff} items={items} placed={placed} onPost={review.post} />
            )}
          </div>
          <aside className={styles.side}>
            <Verdict
              revision={compared.head.id}
              status={review.status.value}
              error={review.status.error}
              role={model.value.role}
              isAdmin={user?.is_admin ?? false}
              onSet={review.setVerdict}
            />
            {review.comments.error && (
              <p className="error" role="alert">
                The comments cannot be loaded: {review.comments.error}
              </p>
            )}
            <CommentsPanel
              revision={compared.head.id}
              comments={placed.rest}
              document={compared.head.document}
              onPost={review.post}
            />
          </aside>
        </div>
      )}
    </div>
  );
}
