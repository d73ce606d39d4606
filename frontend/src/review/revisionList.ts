// The history's paging and its branch heads: what the history table asks the service for and marks.
import type { Schemas } from "../api";

/** Revisions asked for at first, and added by each "Older revisions". */
export const HISTORY_PAGE = 100;
/** The most revisions the service lists at once. */
export const HISTORY_MAX = 1000;

/** The limit after one more page: 100 -> 200, never beyond HISTORY_MAX. */
export function nextLimit(limit: number): number {
  return Math.min(limit + HISTORY_PAGE, HISTORY_MAX);
}

/** Whether older revisions may be left: the service filled the whole page asked for. */
export function hasMore(listed: number, limit: number): boolean {
  return listed === limit;
}

/** The query of the history on one branch ("" for all) with at most `limit` revisions. */
export function historyQuery(limit: number, branch: string): { limit: number; branch?: string } {
  return branch ? { limit, branch } : { limit };
}

/** Whether a revision is the head of the branch it was saved on. */
export function isBranchHead(revision: Schemas["RevisionSummary"], branches: readonly Schemas["BranchPublic"][]): boolean {
  return branches.some((b) => b.head === revision.id && b.name === revision.branch);
}
