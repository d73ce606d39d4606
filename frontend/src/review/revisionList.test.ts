import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { hasMore, HISTORY_MAX, HISTORY_PAGE, historyQuery, isBranchHead, nextLimit } from "./revisionList";

function summary(id: number, branch: string): Schemas["RevisionSummary"] {
  return {
    id,
    branch,
    author: "ada",
    content_hash: "h",
    created_at: "2024-01-01T00:00:00Z",
    message: "",
    model_id: 1,
    ok: true,
    parent: id > 1 ? id - 1 : null,
    review_state: "open",
  };
}

describe("paging", () => {
  it("asks for one page more, up to the most the service lists", () => {
    expect(HISTORY_PAGE).toBe(100);
    expect(nextLimit(100)).toBe(200);
    expect(nextLimit(950)).toBe(HISTORY_MAX);
    expect(nextLimit(HISTORY_MAX)).toBe(HISTORY_MAX);
  });

  it("offers older revisions while a page came back full", () => {
    expect(hasMore(100, 100)).toBe(true);
    expect(hasMore(99, 100)).toBe(false);
    expect(hasMore(0, 100)).toBe(false);
  });

  it("names the branch in the query only when one is picked", () => {
    expect(historyQuery(100, "")).toEqual({ limit: 100 });
    expect(historyQuery(200, "experiment")).toEqual({ limit: 200, branch: "experiment" });
  });
});

describe("isBranchHead", () => {
  const branches: Schemas["BranchPublic"][] = [
    { name: "main", head: 3, created_at: "2024-01-01T00:00:00Z" },
    { name: "experiment", head: 4, created_at: "2024-01-02T00:00:00Z" },
  ];

  it("marks the head of the branch a revision was saved on", () => {
    expect(isBranchHead(summary(3, "main"), branches)).toBe(true);
    expect(isBranchHead(summary(4, "experiment"), branches)).toBe(true);
  });

  it("does not mark an older revision, nor the head of another branch", () => {
    expect(isBranchHead(summary(2, "main"), branches)).toBe(false);
    expect(isBranchHead(summary(4, "main"), branches)).toBe(false);
    expect(isBranchHead(summary(3, "main"), [])).toBe(false);
  });
});
