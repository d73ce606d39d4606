// What the review page loads from the service: the history, the two revisions compared and their
// diff, and the comments and verdict of the head revision. Documents keep their floats (api.js, keepFloats).
import { useCallback, useEffect, useState } from "react";
import { api } from "../api";

const PAGE = 100;

/** The route after "review" as {base, head} (null where not given), or {bad} naming a wrong part.
 *
 * [] is the head against its parent, ["15"] revision 15 against its parent, ["12", "15"] 12 to 15. */
export function parseRoute(route) {
  const parts = route.filter((p) => p !== "");
  const bad = parts.find((p) => !/^\d{1,15}$/.test(p));
  if (bad !== undefined) return { bad: `“${bad}” is not a revision number` };
  if (parts.length > 2) return { bad: `a review compares two revisions, not ${parts.length}` };
  const [a, b] = parts.map(Number);
  return parts.length === 2 ? { base: a, head: b } : { base: null, head: parts.length ? a : null };
}

/** The revisions (newest first, on one branch or all) and the branches, read again on `reloadKey`. */
export function useHistory(modelId, branch, reloadKey) {
  const [state, setState] = useState({ revisions: [], branches: [], error: null, more: false, loaded: false });
  const [limit, setLimit] = useState(PAGE);
  const [tick, setTick] = useState(0);
  useEffect(() => {
    let cancelled = false;
    const query = `?limit=${limit}${branch ? `&branch=${encodeURIComponent(branch)}` : ""}`;
    Promise.all([api(`/models/${modelId}/revisions${query}`), api(`/models/${modelId}/branches`)])
      .then(([revisions, branches]) => {
        if (!cancelled) setState({ revisions, branches, error: null, more: revisions.length === limit, loaded: true });
      })
      .catch((e) => {
        if (!cancelled) setState((s) => ({ ...s, error: e.message, loaded: true }));
      });
    return () => {
      cancelled = true;
    };
  }, [modelId, branch, limit, tick, reloadKey]);
  const reload = useCallback(() => setTick((t) => t + 1), []);
  const loadMore = useCallback(() => setLimit((l) => Math.min(l + PAGE, 1000)), []);
  return { ...state, reload, loadMore };
}

/** A revision with its document, or {missing} with the service's words when it has none of that id. */
async function revision(modelId, id) {
  try {
    return { revision: await api(`/models/${modelId}/revisions/${id}`, { keepFloats: true }) };
  } catch (e) {
    if (e.status === 404) return { missing: { id, message: e.message } };
    throw e;
  }
}

/** The pair compared: both revisions with their documents, and the service's diff of them. */
export function useComparison(modelId, picked, defaultHead) {
  const [state, setState] = useState({ loading: true });
  const headId = picked.head ?? defaultHead;
  useEffect(() => {
    if (picked.bad || headId == null) return undefined;
    let cancelled = false;
    setState({ loading: true });
    (async () => {
      const wanted = picked.base != null ? [picked.base, headId] : [headId];
      const found = await Promise.all(wanted.map((id) => revision(modelId, id)));
      const missing = found.filter((f) => f.missing).map((f) => f.missing);
      if (missing.length) return { missing };
      const head = found[found.length - 1].revision;
      const baseId = picked.base ?? head.parent;
      if (baseId == null) return { head, first: true };
      const base = found.length === 2 ? found[0].revision : (await revision(modelId, baseId)).revision;
      if (!base) return { head, missing: [{ id: baseId, message: `the parent ${baseId} cannot be read` }] };
      const diff = await api(`/models/${modelId}/diff?base=${base.id}&head=${head.id}`, { keepFloats: true });
      return { base, head, diff };
    })()
      .then((result) => !cancelled && setState({ loading: false, ...result }))
      .catch((e) => !cancelled && setState({ loading: false, error: e.message }));
    return () => {
      cancelled = true;
    };
  }, [modelId, picked.bad, picked.base, headId]);
  return state;
}

/** The comments and the verdict of one revision, and the two ways to add to them. Each answers
 * null once stored, else the service's reason. */
export function useRevisionReview(modelId, revisionId, onChanged, reloadKey) {
  // Each answer is kept with the revision it is of: a late answer for the one shown before is not shown.
  const [comments, setComments] = useState({ revision: null, list: [], error: null });
  const [status, setStatus] = useState({ revision: null, value: null, error: null });
  const base = `/models/${modelId}/revisions/${revisionId}`;
  const loadComments = useCallback(
    () =>
      api(`${base}/comments`)
        .then((list) => setComments({ revision: revisionId, list, error: null }))
        .catch((e) => setComments((c) => ({ ...c, revision: revisionId, error: e.message }))),
    [base, revisionId],
  );
  useEffect(() => {
    if (revisionId == null) return;
    loadComments();
    api(`${base}/review`)
      .then((value) => setStatus({ revision: revisionId, value, error: null }))
      .catch((e) => setStatus({ revision: revisionId, value: null, error: e.message }));
  }, [base, revisionId, loadComments, reloadKey]);

  const post = useCallback(
    async (comment) => {
      try {
        await api(`${base}/comments`, { method: "POST", body: comment });
      } catch (e) {
        return e.message;
      }
      await loadComments();
      return null;
    },
    [base, loadComments],
  );
  const setVerdict = useCallback(
    async (state, comment) => {
      try {
        const value = await api(`${base}/review`, { method: "PUT", body: { state, comment } });
        setStatus({ revision: revisionId, value, error: null });
      } catch (e) {
        return e.message;
      }
      onChanged?.();
      return null;
    },
    [base, revisionId, onChanged],
  );
  const current = (answer, empty) => (answer.revision === revisionId ? answer : { ...empty, error: null });
  return {
    comments: current(comments, { list: [] }),
    status: current(status, { value: null }),
    post,
    setVerdict,
  };
}
