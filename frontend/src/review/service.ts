// What the review page reads from and writes to the service: the model, the history, the two
// revisions compared and their diff, and the comments and verdict of the head revision. Revisions
// and diffs keep their floats (okKeepingFloats, api.ts): `H: 2.0` reads "2.0", not "2".
import { useCallback, useEffect, useState } from "react";
import { ApiError, client, ok, okKeepingFloats, type Schemas } from "../api";
import {
  answerOf,
  compare,
  type Comparison,
  type Found,
  type Kept,
  type Picked,
  type RevisionSource,
} from "./comparison";
import { hasMore, HISTORY_PAGE, historyQuery, nextLimit } from "./revisionList";
import type { ReviewState } from "./format";

/** The words of a failure: an ApiError's readable message, else what was thrown. */
function reason(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

export interface ModelAnswer {
  value: Schemas["ModelDetail"] | null;
  error: string | null;
}

/** The model (its head, your role), read again whenever `reloadKey` changes; the model read
 * before stays while a new read fails. */
export function useModel(modelId: number, reloadKey: string): ModelAnswer {
  const [model, setModel] = useState<ModelAnswer>({ value: null, error: null });
  useEffect(() => {
    let cancelled = false;
    ok(client.GET("/api/models/{model_id}", { params: { path: { model_id: modelId } } }))
      .then((value) => {
        if (!cancelled) setModel({ value, error: null });
      })
      .catch((e: unknown) => {
        if (!cancelled) setModel((m) => ({ value: m.value, error: reason(e) }));
      });
    return () => {
      cancelled = true;
    };
  }, [modelId, reloadKey]);
  return model;
}

export interface HistoryAnswer {
  revisions: Schemas["RevisionSummary"][];
  branches: Schemas["BranchPublic"][];
  error: string | null;
  more: boolean;
  reload: () => void;
  loadMore: () => void;
}

/** The revisions (newest first, on one branch or all) and the branches, read again on `reloadKey`. */
export function useHistory(modelId: number, branch: string, reloadKey: string): HistoryAnswer {
  const [state, setState] = useState<Omit<HistoryAnswer, "reload" | "loadMore">>({
    revisions: [],
    branches: [],
    error: null,
    more: false,
  });
  const [limit, setLimit] = useState(HISTORY_PAGE);
  const [tick, setTick] = useState(0);
  useEffect(() => {
    let cancelled = false;
    const path = { model_id: modelId };
    Promise.all([
      ok(client.GET("/api/models/{model_id}/revisions", { params: { path, query: historyQuery(limit, branch) } })),
      ok(client.GET("/api/models/{model_id}/branches", { params: { path } })),
    ])
      .then(([revisions, branches]) => {
        if (!cancelled) setState({ revisions, branches, error: null, more: hasMore(revisions.length, limit) });
      })
      .catch((e: unknown) => {
        if (!cancelled) setState((s) => ({ ...s, error: reason(e) }));
      });
    return () => {
      cancelled = true;
    };
  }, [modelId, branch, limit, tick, reloadKey]);
  const reload = useCallback(() => {
    setTick((t) => t + 1);
  }, []);
  const loadMore = useCallback(() => {
    setLimit(nextLimit);
  }, []);
  return { ...state, reload, loadMore };
}

/** The service's revisions and diffs of a model, documents with their floats. */
function serviceSource(modelId: number): RevisionSource {
  return {
    async revision(id: number): Promise<Found> {
      try {
        const revision = await okKeepingFloats<Schemas["RevisionPublic"]>(
          client.GET("/api/models/{model_id}/revisions/{revision_id}", {
            params: { path: { model_id: modelId, revision_id: id } },
            parseAs: "text",
          }),
        );
        return { revision };
      } catch (e) {
        if (e instanceof ApiError && e.status === 404) return { missing: { id, message: e.message } };
        throw e;
      }
    },
    diff: (base: number, head: number) =>
      okKeepingFloats<Schemas["Diff"]>(
        client.GET("/api/models/{model_id}/diff", {
          params: { path: { model_id: modelId }, query: { base, head } },
          parseAs: "text",
        }),
      ),
  };
}

export type ComparisonAnswer = { kind: "loading" } | { kind: "error"; error: string } | Comparison;

/** The pair compared: both revisions with their documents, and the service's diff of them. The
 * head is the picked one, else `defaultHead` (the model's). */
export function useComparison(modelId: number, picked: Picked, defaultHead: number | null): ComparisonAnswer {
  const headId = picked.head ?? defaultHead;
  const asked = `${modelId}:${picked.base ?? ""}:${headId ?? ""}`;
  const [kept, setKept] = useState<Kept<string, ComparisonAnswer> | null>(null);
  useEffect(() => {
    if (picked.bad !== null || headId === null) return undefined;
    let cancelled = false;
    compare(picked.base, headId, serviceSource(modelId))
      .then((value) => {
        if (!cancelled) setKept({ of: asked, value });
      })
      .catch((e: unknown) => {
        if (!cancelled) setKept({ of: asked, value: { kind: "error", error: reason(e) } });
      });
    return () => {
      cancelled = true;
    };
  }, [modelId, picked.bad, picked.base, headId, asked]);
  return answerOf(kept, asked) ?? { kind: "loading" };
}

/** The head revision of a comparison, once it is read. */
export function comparedHead(answer: ComparisonAnswer): Schemas["RevisionPublic"] | null {
  return answer.kind === "first" || answer.kind === "pair" ? answer.head : null;
}

interface CommentsAnswer {
  list: Schemas["CommentPublic"][];
  error: string | null;
}

interface StatusAnswer {
  value: Schemas["ReviewStatus"] | null;
  error: string | null;
}

export interface RevisionReview {
  comments: CommentsAnswer;
  status: StatusAnswer;
  /** Posts a comment: null once stored, else the service's reason. */
  post: (comment: Schemas["CommentCreate"]) => Promise<string | null>;
  /** Sets the verdict: null once stored, else the service's reason. */
  setVerdict: (state: ReviewState, comment: string) => Promise<string | null>;
}

/** The comments and the verdict of one revision, and the two ways to add to them; `onChanged`
 * after a verdict is stored (the history shows review states). */
export function useRevisionReview(
  modelId: number,
  revisionId: number | null,
  onChanged: () => void,
  reloadKey: string,
): RevisionReview {
  // Each answer is kept with the revision it is of: a late answer for the one shown before is not shown.
  const [comments, setComments] = useState<Kept<number, CommentsAnswer> | null>(null);
  const [status, setStatus] = useState<Kept<number, StatusAnswer> | null>(null);

  const loadComments = useCallback(
    (revision: number) =>
      ok(
        client.GET("/api/models/{model_id}/revisions/{revision_id}/comments", {
          params: { path: { model_id: modelId, revision_id: revision } },
        }),
      ).then(
        (list) => {
          setComments({ of: revision, value: { list, error: null } });
        },
        (e: unknown) => {
          // The comments read before stay with a failed read again.
          setComments((c) => ({ of: revision, value: { list: answerOf(c, revision)?.list ?? [], error: reason(e) } }));
        },
      ),
    [modelId],
  );

  useEffect(() => {
    if (revisionId === null) return;
    void loadComments(revisionId);
    ok(
      client.GET("/api/models/{model_id}/revisions/{revision_id}/review", {
        params: { path: { model_id: modelId, revision_id: revisionId } },
      }),
    ).then(
      (value) => {
        setStatus({ of: revisionId, value: { value, error: null } });
      },
      (e: unknown) => {
        setStatus({ of: revisionId, value: { value: null, error: reason(e) } });
      },
    );
  }, [modelId, revisionId, loadComments, reloadKey]);

  const post = useCallback(
    async (comment: Schemas["CommentCreate"]) => {
      if (revisionId === null) return "no revision is shown";
      try {
        await ok(
          client.POST("/api/models/{model_id}/revisions/{revision_id}/comments", {
            params: { path: { model_id: modelId, revision_id: revisionId } },
            body: comment,
          }),
        );
      } catch (e) {
        return reason(e);
      }
      await loadComments(revisionId);
      return null;
    },
    [modelId, revisionId, loadComments],
  );

  const setVerdict = useCallback(
    async (state: ReviewState, comment: string) => {
      if (revisionId === null) return "no revision is shown";
      try {
        const value = await ok(
          client.PUT("/api/models/{model_id}/revisions/{revision_id}/review", {
            params: { path: { model_id: modelId, revision_id: revisionId } },
            body: { state, comment },
          }),
        );
        setStatus({ of: revisionId, value: { value, error: null } });
      } catch (e) {
        return reason(e);
      }
      onChanged();
      return null;
    },
    [modelId, revisionId, onChanged],
  );

  return {
    comments: answerOf(comments, revisionId) ?? { list: [], error: null },
    status: answerOf(status, revisionId) ?? { value: null, error: null },
    post,
    setVerdict,
  };
}
