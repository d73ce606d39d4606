// Saving the draft as a revision (POST /api/models/{id}/revisions): the revision it is based on,
// the branch it goes to, what was saved last (to tell unsaved changes), and a 409's head.
import { useCallback, useState } from "react";
import { api } from "../api";

const IDLE = { busy: false, notice: null, error: null, conflict: null };

/**
 * `draftRef` holds the present draft, `replaceDraft(document)` puts another in its place (only
 * "Load head" does). Answers {base, branch, savedText, status, loaded, save, loadHead}.
 */
export function useSaving(modelId, draftRef, replaceDraft) {
  const [base, setBase] = useState(null);
  const [branch, setBranch] = useState(null); // null: the model's default branch
  const [savedText, setSavedText] = useState(null);
  const [status, setStatus] = useState(IDLE);

  /** The draft is now revision `id` of `branchName`, as stored. */
  const loaded = useCallback((id, document, branchName = null) => {
    setBase(id);
    setBranch(branchName);
    setSavedText(JSON.stringify(document));
  }, []);

  /** Save the draft (on `newBranch`, if given); true if it was stored. Never touches the draft. */
  const save = async (message, newBranch) => {
    const document = draftRef.current;
    const onBranch = newBranch || branch;
    setStatus((s) => ({ ...s, busy: true, notice: null, error: null }));
    try {
      const body = { base, document, message, ...(onBranch ? { branch: onBranch } : {}) };
      const revision = await api(`/models/${modelId}/revisions`, { method: "POST", body });
      loaded(revision.id, document, onBranch);
      setStatus({ ...IDLE, notice: `saved as revision ${revision.id}` });
      return true;
    } catch (e) {
      if (e.status === 409 && e.body?.head) {
        setStatus({ ...IDLE, conflict: { branch: e.body.branch, head: e.body.head } });
      } else {
        setStatus((s) => ({ ...s, busy: false, error: `not saved: ${e.message}` }));
      }
      return false;
    }
  };

  /** After a conflict: the head that moved on replaces the draft (the user has agreed to lose it). */
  const loadHead = async (defaultBranch) => {
    const { head, branch: headBranch } = status.conflict;
    setStatus((s) => ({ ...s, busy: true, error: null }));
    try {
      const revision = await api(`/models/${modelId}/revisions/${head.id}`, { keepFloats: true });
      replaceDraft(revision.document);
      loaded(revision.id, revision.document, headBranch === defaultBranch ? null : headBranch);
      setStatus({ ...IDLE, notice: `loaded revision ${revision.id}` });
      return true;
    } catch (e) {
      setStatus((s) => ({ ...s, busy: false, error: `not loaded: ${e.message}` }));
      return false;
    }
  };

  return { base, branch, savedText, status, loaded, save, loadHead };
}
