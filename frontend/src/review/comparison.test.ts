import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { answerOf, compare, parseRoute, type Found, type Revision, type RevisionSource } from "./comparison";

describe("parseRoute", () => {
  it("reads the head against its parent, one revision, or a pair", () => {
    expect(parseRoute([])).toEqual({ base: null, head: null, bad: null });
    expect(parseRoute(["15"])).toEqual({ base: null, head: 15, bad: null });
    expect(parseRoute(["12", "15"])).toEqual({ base: 12, head: 15, bad: null });
    expect(parseRoute(["", "15", ""])).toEqual({ base: null, head: 15, bad: null });
  });

  it("says which part is no revision number", () => {
    expect(parseRoute(["latest"]).bad).toBe("“latest” is not a revision number");
    expect(parseRoute(["12", "x"]).bad).toBe("“x” is not a revision number");
    expect(parseRoute(["-1"]).bad).toBe("“-1” is not a revision number");
    expect(parseRoute(["1234567890123456"]).bad).toBe("“1234567890123456” is not a revision number");
  });

  it("refuses more than two revisions", () => {
    expect(parseRoute(["1", "2", "3"])).toEqual({
      base: null,
      head: null,
      bad: "a review compares two revisions, not 3",
    });
  });
});

function revision(id: number, parent: number | null): Revision {
  return {
    id,
    parent,
    author: "ada",
    branch: "main",
    check: null,
    content_hash: "h",
    created_at: "2024-01-01T00:00:00Z",
    document: { name: `r${id}` },
    message: "",
    model_id: 1,
    ok: true,
    review_state: "open",
  };
}

function diffOf(base: number, head: number): Schemas["Diff"] {
  return {
    base,
    head,
    identical: false,
    layout_changed: false,
    layout_only: false,
    other: [],
    parameters: { added: {}, changed: [], removed: {} },
    processors: { added: [], changed: [], removed: [] },
    states: { added: [], changed: [], removed: [] },
  };
}

/** Revisions 1 <- 2 <- 3, and 5 whose parent 4 is gone; records what is read. */
function source(): RevisionSource & { read: number[]; diffs: [number, number][] } {
  const stored = new Map([1, 2, 3, 5].map((id) => [id, revision(id, id === 1 ? null : id - 1)]));
  const read: number[] = [];
  const diffs: [number, number][] = [];
  return {
    read,
    diffs,
    revision(id: number): Promise<Found> {
      read.push(id);
      const found = stored.get(id);
      return Promise.resolve(found ? { revision: found } : { missing: { id, message: `no revision ${id} of model 1` } });
    },
    diff(base: number, head: number) {
      diffs.push([base, head]);
      return Promise.resolve(diffOf(base, head));
    },
  };
}

describe("compare", () => {
  it("compares a head with its parent", async () => {
    const s = source();
    const found = await compare(null, 2, s);
    expect(found).toEqual({ kind: "pair", base: revision(1, null), head: revision(2, 1), diff: diffOf(1, 2) });
    expect(s.read).toEqual([2, 1]);
    expect(s.diffs).toEqual([[1, 2]]);
  });

  it("compares any two revisions, read together", async () => {
    const s = source();
    const found = await compare(1, 3, s);
    expect(found).toMatchObject({ kind: "pair", base: { id: 1 }, head: { id: 3 } });
    expect(s.read).toEqual([1, 3]);
    expect(s.diffs).toEqual([[1, 3]]);
  });

  it("has nothing to compare the first revision with", async () => {
    const s = source();
    expect(await compare(null, 1, s)).toEqual({ kind: "first", head: revision(1, null) });
    expect(s.diffs).toEqual([]);
  });

  it("names every revision that is missing, with the service's words", async () => {
    expect(await compare(999, 1000, source())).toEqual({
      kind: "missing",
      missing: [
        { id: 999, message: "no revision 999 of model 1" },
        { id: 1000, message: "no revision 1000 of model 1" },
      ],
    });
    expect(await compare(1, 1000, source())).toEqual({
      kind: "missing",
      missing: [{ id: 1000, message: "no revision 1000 of model 1" }],
    });
  });

  it("says so when the parent cannot be read", async () => {
    const s = source();
    expect(await compare(null, 5, s)).toEqual({
      kind: "missing",
      missing: [{ id: 4, message: "the parent 4 cannot be read" }],
    });
    expect(s.diffs).toEqual([]);
  });

  it("passes on a failure to read", async () => {
    const s = source();
    s.diff = () => Promise.reject(new Error("the service cannot be reached"));
    await expect(compare(null, 2, s)).rejects.toThrow("the service cannot be reached");
  });
});

describe("answerOf", () => {
  it("gives an answer only for what it answers", () => {
    expect(answerOf({ of: 3, value: "three" }, 3)).toBe("three");
    expect(answerOf({ of: 3, value: "three" }, 4)).toBeUndefined();
    expect(answerOf({ of: 3, value: "three" }, null)).toBeUndefined();
    expect(answerOf(null, 3)).toBeUndefined();
  });
});
