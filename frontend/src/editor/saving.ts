// Saving the draft as a revision (POST /api/models/{model_id}/revisions): the revision it is based
// on, the branch it goes to, what was saved last (to tell unsaved changes), and a 409's head.
import { useCallback, useState, type RefObject } from "react";
import { client, describeError, okKeepingFloats, type Schemas } from "../api";
import type { ModelDocument } from "./document";
import { namesIn, refusalInWords } from "./wording";

/** Where saving stands: busy, what the last save or load said, why the service refused the last
 * save (of which draft), a conflict that holds the draft. */
export interface SaveStatus {
  busy: boolean;
  notice: string | null;
  error: string | null;
  refused: { why: string; draft: ModelDocument } | null;
  conflict: Schemas["Conflict"] | null;
}
export const IDLE: SaveStatus = { busy: false, notice: null, error: null, refused: null, conflict: null };

interface FieldProblem {
  loc?: (string | number)[];
  msg?: string;
}

/** Why the service refused a save, in words: the document's places by the names of `document`
 * (["body", "document", "processors", 3, "code"] -> "processor goalie: code of …"), others as
 * the service says them. */
export function saveRefusal(body: unknown, status: number, document: ModelDocument): string {
  const detail: unknown = body && typeof body === "object" && "detail" in body ? body.detail : null;
  const problems = Array.isArray(detail) ? (detail as FieldProblem[]) : [];
  const inDocument = (p: FieldProblem) => p.loc?.[0] === "body" && p.loc[1] === "document";
  if (!problems.length || !problems.every(inDocument)) return describeError(body, status);
  return problems.map((p) => refusalInWords((p.loc ?? []).slice(2), p.msg ?? "", namesIn(document))).join("; ");
}

/** The branch a draft goes to: the one named for this save, else the one it is on; null (the
 * model's default branch) when neither is. */
export function targetBranch(newBranch: string | undefined, branch: string | null): string | null {
  return newBranch || branch;
}

/** The request body of a save (RevisionCreate): on the default branch without a `branch`. */
export function revisionBody(
  base: number,
  document: ModelDocument,
  message: string,
  branch: string | null,
): Schemas["RevisionCreate"] {
  return { base, document, message, ...(branch ? { branch } : {}) };
}

/** A 409's answer: the head that moved on. The schema types every refusal of the path as one union. */
export function isConflict(status: number, body: unknown): body is Schemas["Conflict"] {
  return status === 409 && body !== null && typeof body === "object" && "head" in body && "branch" in body;
}

/** The branch a loaded head is on, as the editor keeps it: null for the model's default branch. */
export function keptBranch(branch: string, defaultBranch: string): string | null {
  return branch === defaultBranch ? null : branch;
}

/**
 * `draftRef` holds the present draft, `replaceDraft(document)` puts another in its place (only
 * "Load head" does). Answers {base, branch, savedText, status, loaded, save, loadHead}.
 */
export function useSaving(
  modelId: number,
  draftRef: RefObject<ModelDocument | null>,
  replaceDraft: (document: ModelDocument) => void,
) {
  const [base, setBase] = useState<number | null>(null);
  const [branch, setBranch] = useState<string | null>(null); // null: the model's default branch
  const [savedText, setSavedText] = useState<string | null>(null);
  const [status, setStatus] = useState<SaveStatus>(IDLE);

  /** The draft is now revision `id` of `branchName`, as stored. */
  const loaded = useCallback((id: number, document: ModelDocument, branchName: string | null = null) => {
    setBase(id);
    setBranch(branchName);
    setSavedText(JSON.stringify(document));
  }, []);

  /** Save the draft (on `newBranch`, if given); true if it was stored. Never touches the draft. */
  const save = async (message: string, newBranch?: string): Promise<boolean> => {
    const document = draftRef.current;
    if (document === null || base === null) return false;
    const onBranch = targetBranch(newBranch, branch);
    setStatus((s) => ({ ...s, busy: true, notice: null, error: null, refused: null }));
    try {
      const { data, error, response } = await client.POST("/api/models/{model_id}/revisions", {
        params: { path: { model_id: modelId } },
        body: revisionBody(base, document, message, onBranch),
      });
      if (data) {
        loaded(data.id, document, onBranch);
        setStatus({ ...IDLE, notice: `saved as revision ${data.id}` });
        return true;
      }
      if (isConflict(response.status, error)) {
        setStatus({ ...IDLE, conflict: error });
      } else {
        const why = saveRefusal(error, response.status, document);
        setStatus((s) => ({ ...s, busy: false, error: `not saved: ${why}`, refused: { why, draft: document } }));
      }
    } catch (e) {
      setStatus((s) => ({ ...s, busy: false, error: `not saved: ${e instanceof Error ? e.message : String(e)}` }));
    }
    return false;
  };

  /** After a conflict: the head that moved on replaces the draft (the user has agreed to lose it). */
  const loadHead = async (defaultBranch: string): Promise<boolean> => {
    if (!status.conflict) return false;
    const { head, branch: headBranch } = status.conflict;
    setStatus((s) => ({ ...s, busy: true, error: null }));
    try {
      const revision = await okKeepingFloats<Schemas["RevisionPublic"]>(
        client.GET("/api/models/{model_id}/revisions/{revision_id}", {
          params: { path: { model_id: modelId, revision_id: head.id } },
          parseAs: "text",
        }),
      );
      replaceDraft(revision.document);
      loaded(revision.id, revision.document, keptBranch(headBranch, defaultBranch));
      setStatus({ ...IDLE, notice: `loaded revision ${revision.id}` });
      return true;
    } catch (e) {
      setStatus((s) => ({ ...s, busy: false, error: `not loaded: ${e instanceof Error ? e.message : String(e)}` }));
      return false;
    }
  };

  return { base, branch, savedText, status, loaded, save, loadHead };
}
