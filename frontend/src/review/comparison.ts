// Which two revisions the review compares and how they are read: the address's pair, the head's
// parent when it names only a head, which of them are missing, and the first revision (no parent).
// Fetch-free: the reads come in as a `RevisionSource` (service.ts gives the service's).
import type { Schemas } from "../api";

export type Revision = Schemas["RevisionPublic"];

/** The pair an address names (null where not given), or `bad` saying what is wrong with it. */
export interface Picked {
  base: number | null;
  head: number | null;
  bad: string | null;
}

/** The route after "review" as the pair it names.
 *
 * [] is the head against its parent, ["15"] revision 15 against its parent, ["12", "15"] 12 to 15. */
export function parseRoute(route: readonly string[]): Picked {
  const parts = route.filter((p) => p !== "");
  const wrong = parts.find((p) => !/^\d{1,15}$/.test(p));
  if (wrong !== undefined) return { base: null, head: null, bad: `“${wrong}” is not a revision number` };
  if (parts.length > 2) return { base: null, head: null, bad: `a review compares two revisions, not ${parts.length}` };
  const [a, b] = parts.map(Number);
  return parts.length === 2 ? { base: a, head: b, bad: null } : { base: null, head: parts.length ? a : null, bad: null };
}

/** A revision the service does not have, with its words. */
export interface Missing {
  id: number;
  message: string;
}

export type Found = { revision: Revision } | { missing: Missing };

/** How the comparison reads revisions and diffs: a revision by its id (`missing` for one the
 * service does not have; other failures reject) and the diff of two. */
export interface RevisionSource {
  revision(id: number): Promise<Found>;
  diff(base: number, head: number): Promise<Schemas["Diff"]>;
}

/** What the comparison found: revisions missing, the first revision (nothing to compare it
 * with), or both revisions with the service's diff of them. */
export type Comparison =
  | { kind: "missing"; missing: Missing[] }
  | { kind: "first"; head: Revision }
  | { kind: "pair"; base: Revision; head: Revision; diff: Schemas["Diff"] };

/** Reads the pair `base` (default: the head's parent) to `head` from `source`. */
export async function compare(base: number | null, head: number, source: RevisionSource): Promise<Comparison> {
  const wanted = base !== null ? [base, head] : [head];
  const found = await Promise.all(wanted.map((id) => source.revision(id)));
  const missing = found.flatMap((f) => ("missing" in f ? [f.missing] : []));
  const revisions = found.flatMap((f) => ("revision" in f ? [f.revision] : []));
  if (missing.length) return { kind: "missing", missing };
  const headRevision = revisions[revisions.length - 1];
  const baseId = base ?? headRevision.parent;
  if (baseId === null) return { kind: "first", head: headRevision };
  let baseRevision: Revision;
  if (revisions.length === 2) {
    baseRevision = revisions[0];
  } else {
    const parent = await source.revision(baseId);
    if (!("revision" in parent)) {
      return { kind: "missing", missing: [{ id: baseId, message: `the parent ${baseId} cannot be read` }] };
    }
    baseRevision = parent.revision;
  }
  const diff = await source.diff(baseRevision.id, headRevision.id);
  return { kind: "pair", base: baseRevision, head: headRevision, diff };
}

/** An answer kept with what it answers (a revision, a pair), so that a late answer for what was
 * shown before is not shown for what is shown now. */
export interface Kept<K, T> {
  of: K;
  value: T;
}

/** The kept answer if it is of `asked`, else undefined (not answered yet). */
export function answerOf<K, T>(kept: Kept<K, T> | null, asked: K): T | undefined {
  return kept !== null && kept.of === asked ? kept.value : undefined;
}
