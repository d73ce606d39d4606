import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { isConflict, keptBranch, revisionBody, saveRefusal, targetBranch } from "./saving";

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

describe("a refused save", () => {
  const document = { processors: [{ name: "goal_line" }, { name: "goalie" }] };
  it("names the processor of a place in the document", () => {
    const body = {
      detail: [{ loc: ["body", "document", "processors", 1, "code"], msg: "code of 70000 characters, more than the limit of 65536" }],
    };
    expect(saveRefusal(body, 413, document)).toBe("processor goalie: code of 70000 characters, more than the limit of 65536");
  });

  it("says other refusals as the service does", () => {
    const body = { detail: [{ loc: ["body", "branch"], msg: "String should match pattern '^[a-z]'" }] };
    expect(saveRefusal(body, 422, document)).toBe("branch: String should match pattern '^[a-z]'");
    expect(saveRefusal({ detail: "your role (viewer) may not write" }, 403, document)).toBe("your role (viewer) may not write");
  });
});
