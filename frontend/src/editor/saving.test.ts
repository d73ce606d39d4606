import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { isConflict, keptBranch, revisionBody, targetBranch } from "./saving";

describe("saving's pure parts", () => {
  it("saves on the branch named for this save, else on the draft's, else the default", () => {
    expect(targetBranch("keeper/mine", "other")).toBe("keeper/mine");
    expect(targetBranch(undefined, "other")).toBe("other");
    expect(targetBranch("", null)).toBeNull();
  });

  it("sends a branch only when there is one", () => {
    const document = { name: "keeper" };
    expect(revisionBody(4, document, "moved", null)).toEqual({ base: 4, document, message: "moved" });
    expect(revisionBody(4, document, "", "mine")).toEqual({ base: 4, document, message: "", branch: "mine" });
  });

  it("tells a conflict from other refusals", () => {
    const head = { id: 9 } as Schemas["RevisionPublic"];
    expect(isConflict(409, { branch: "main", detail: "moved on", head })).toBe(true);
    expect(isConflict(409, { detail: "moved on" })).toBe(false);
    expect(isConflict(403, { branch: "main", detail: "no", head })).toBe(false);
    expect(isConflict(409, null)).toBe(false);
  });

  it("keeps the default branch as null", () => {
    expect(keptBranch("main", "main")).toBeNull();
    expect(keptBranch("keeper/mine", "main")).toBe("keeper/mine");
  });
});
