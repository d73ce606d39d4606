// Team review of a stored model (#/models/ID/review[/BASE]/HEAD): the history to pick two
// revisions from, their structural diff with the comments anchored in it, and the head's verdict.
import { useEffect, useMemo, useState } from "react";
import { api } from "../api";
import { go } from "../router";
import { CommentsPanel } from "./Comments";
import { parseRoute, useComparison, useHistory, useRevisionReview } from "./data";
import DiffView from "./DiffView";
import { checkText, timeText } from "./format";
import History from "./History";
import { diffItems, placeComments } from "./items";
import Verdict from "./Verdict";
import "./review.css";

/** The model (its head, your role), read again whenever `reloadKey` changes. */
function useModel(modelId, reloadKey) {
  const [model, setModel] = useState({ value: null, error: null });
  useEffect(() => {
    let cancelled = false;
    api(`/models/${modelId}`)
      .then((value) => !cancelled && setModel({ value, error: null }))
      .catch((e) => !cancelled && setModel((m) => ({ value: m.value, error: e.message })));
    return () => {
      cancelled = true;
    };
  }, [modelId, reloadKey]);
  return model;
}

function RevisionLine({ label, revision }) {
  return (
    <div className="rv-revision" data-testid={`compare-${label}`}>
      <span className="rv-label">{label}</span> <strong>revision {revision.id}</strong> on {revision.branch} by{" "}
      {revision.author ?? "—"}, {timeText(revision.created_at)}: {revision.message || <em>(no message)</em>}{" "}
      <span className={revision.ok === false ? "error" : "rv-ok"}>check {checkText(revision.ok, revision.check)}</span>
    </div>
  );
}

function Missing({ modelId, missing }) {
  return (
    <div className="rv-missing error" role="alert" data-testid="review-missing">
      {missing.map((m) => (
        <p key={m.id}>
          Revision {m.id} is missing: the service answers “{m.message}”. Pick revisions from the history.
        </p>
      ))}
    </div>
  );
}

export default function Review({ modelId, route, user }) {
  const routeKey = route.join("/");
  // Others save meanwhile: the head and the history are read again on every move and on Refresh.
  const [refreshed, setRefreshed] = useState(0);
  const reloadKey = `${routeKey}#${refreshed}`;
  const model = useModel(modelId, reloadKey);
  const [branch, setBranch] = useState("");
  const history = useHistory(modelId, branch, reloadKey);
  const picked = useMemo(() => parseRoute(routeKey.split("/")), [routeKey]);
  const compared = useComparison(modelId, picked, model.value?.head ?? null);
  const headId = compared.head?.id ?? null;
  const review = useRevisionReview(modelId, headId, history.reload, reloadKey);
  const items = useMemo(
    () => (compared.diff ? diffItems(compared.diff, compared.base.document, compared.head.document) : null),
    [compared],
  );
  const placed = useMemo(
    () => (items ? placeComments(items, review.comments.list) : { rest: review.comments.list }),
    [items, review.comments.list],
  );

  if (model.error && !model.value) {
    return (
      <div className="page error" role="alert">
        Model {modelId}: {model.error}
      </div>
    );
  }
  if (!model.value) return <div className="page muted">Loading model {modelId}…</div>;

  const pick = (base, head) => {
    if (base != null && head != null) go("models", modelId, "review", base, head);
    else if (head != null) go("models", modelId, "review", head);
  };
  // The pair as the address names it, while it loads; then as the service found it.
  const base = picked.base ?? compared.base?.id ?? null;
  const shownHead = picked.head ?? headId;

  return (
    <div className="rv-page page" data-testid="review-page">
      <div className="rv-row">
        <h2>Review of {model.value.name}</h2>
        <button type="button" onClick={() => setRefreshed((n) => n + 1)}>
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
        base={base}
        head={shownHead}
        onPick={pick}
        onMore={history.loadMore}
      />
      {picked.bad ? (
        <p className="error" role="alert" data-testid="review-missing">
          This address names no revisions: {picked.bad}.
        </p>
      ) : compared.loading ? (
        <p className="muted">Loading the revisions…</p>
      ) : compared.error ? (
        <p className="error" role="alert" data-testid="review-error">
          The comparison cannot be loaded: {compared.error}
        </p>
      ) : compared.missing ? (
        <Missing modelId={modelId} missing={compared.missing} />
      ) : (
        <div className="rv-body">
          <div className="rv-main">
            {compared.base && <RevisionLine label="base" revision={compared.base} />}
            <RevisionLine label="head" revision={compared.head} />
            {compared.first ? (
              <p className="muted" data-testid="diff-summary">
                Revision {compared.head.id} is the first of the model: it has no parent to compare with.
              </p>
            ) : (
              <DiffView diff={compared.diff} items={items} placed={placed} onPost={review.post} />
            )}
          </div>
          <aside className="rv-side">
            <Verdict
              revision={compared.head.id}
              status={review.status.value}
              error={review.status.error}
              role={model.value.role}
              isAdmin={user?.is_admin}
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
