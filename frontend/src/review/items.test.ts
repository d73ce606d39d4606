import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { byName, diffItems, diffSummary, parameterRows, placeComments, type Comment, type Document } from "./items";

const diff: Schemas["Diff"] = {
  base: 1,
  head: 2,
  identical: false,
  layout_changed: true,
  layout_only: false,
  other: [{ field: "cycle", old: 0.01, new: 0.02 }],
  parameters: { added: { K: 3 }, changed: [{ field: "H", old: 2, new: 2.5 }], removed: { OLD: 1 } },
  processors: {
    added: ["kick"],
    changed: [
      { name: "goal_line", changes: [{ field: "doc", old: "a", new: "b" }], code_diff: "@@ -1 +1 @@\n-x = 1;\n+x = 2;\n" },
    ],
    removed: ["gone"],
  },
  states: {
    added: ["f_spare"],
    changed: [{ name: "a_keep", changes: [{ field: "init", old: 1, new: 0 }] }],
    removed: ["s_old"],
  },
};

const baseDoc: Document = {
  processors: [
    { name: "goal_line", code: "x = 1;" },
    { name: "gone", kind: "sensor_filter", code: "a = 1;\nb = 2;\n" },
  ],
  states: [
    { name: "a_keep", class: "activation", init: 1 },
    { name: "s_old", class: "sensor" },
  ],
};

const headDoc: Document = {
  processors: [
    { name: "goal_line", code: "x = 2;" },
    { name: "kick", kind: "elementary_target", writes: ["t"], code: "t = 1;" },
  ],
  states: [
    { name: "a_keep", class: "activation", init: 0 },
    { name: "f_spare", class: "activation", doc: "spare" },
  ],
};

describe("byName", () => {
  it("keeps the entries of a section that are objects with a name", () => {
    const document: Document = { processors: [null, 3, { code: "x" }, { name: 7 }, { name: "p", code: "" }] };
    expect([...byName(document, "processors")]).toEqual([["p", { name: "p", code: "" }]]);
  });

  it("has no entries for a section that is not a list, or no document", () => {
    expect(byName({ processors: "none" }, "processors").size).toBe(0);
    expect(byName({}, "states").size).toBe(0);
    expect(byName(null, "states").size).toBe(0);
  });
});

describe("diffItems", () => {
  const items = diffItems(diff, baseDoc, headDoc);

  it("gives an added processor its fields and its whole code as added lines", () => {
    expect(items.processors[0]).toEqual({
      name: "kick",
      status: "added",
      fields: [
        { field: "kind", value: "elementary_target" },
        { field: "writes", value: ["t"] },
      ],
      changes: [],
      rows: [{ kind: "add", text: "t = 1;", new: 1 }],
    });
  });

  it("gives a changed processor the service's changes and its code diff as rows", () => {
    expect(items.processors[1]).toEqual({
      name: "goal_line",
      status: "changed",
      fields: [],
      changes: [{ field: "doc", old: "a", new: "b" }],
      rows: [
        { kind: "hunk", text: "@@ -1 +1 @@" },
        { kind: "del", text: "x = 1;", old: 1 },
        { kind: "add", text: "x = 2;", new: 1 },
      ],
    });
  });

  it("gives a removed processor its fields and its code from the base as removed lines", () => {
    expect(items.processors[2]).toEqual({
      name: "gone",
      status: "removed",
      fields: [{ field: "kind", value: "sensor_filter" }],
      changes: [],
      rows: [
        { kind: "del", text: "a = 1;", old: 1 },
        { kind: "del", text: "b = 2;", old: 2 },
      ],
    });
  });

  it("lists the states added, changed and removed", () => {
    expect(items.states).toEqual([
      {
        name: "f_spare",
        status: "added",
        fields: [
          { field: "class", value: "activation" },
          { field: "doc", value: "spare" },
        ],
        changes: [],
      },
      { name: "a_keep", status: "changed", fields: [], changes: [{ field: "init", old: 1, new: 0 }] },
      { name: "s_old", status: "removed", fields: [{ field: "class", value: "sensor" }], changes: [] },
    ]);
  });

  it("shows an entry the document does not have without fields or code", () => {
    const empty = diffItems(diff, {}, {});
    expect(empty.processors[0]).toMatchObject({ name: "kick", fields: [], rows: [] });
    expect(empty.states[2]).toMatchObject({ name: "s_old", fields: [] });
  });
});

function comment(id: number, anchor: Partial<Pick<Comment, "processor" | "line" | "state">>): Comment {
  return {
    id,
    author: "ada",
    body: `comment ${id}`,
    created_at: "2024-01-01T00:00:00Z",
    revision_id: 2,
    processor: null,
    line: null,
    state: null,
    ...anchor,
  };
}

describe("placeComments", () => {
  const items = diffItems(diff, baseDoc, headDoc);
  const onLine = comment(1, { processor: "goal_line", line: 1 });
  const onProcessor = comment(2, { processor: "goal_line" });
  const onRemoved = comment(3, { processor: "gone" });
  const onState = comment(4, { state: "f_spare" });
  const onRemovedState = comment(5, { state: "s_old" });
  const onUnchanged = comment(6, { processor: "goalie" });
  const onRevision = comment(7, {});
  const all = [onLine, onProcessor, onRemoved, onState, onRemovedState, onUnchanged, onRevision];

  it("puts comments under the processors and states the diff shows", () => {
    const placed = placeComments(items, all);
    expect([...placed.byProcessor]).toEqual([["goal_line", [onLine, onProcessor]]]);
    expect([...placed.byState]).toEqual([["f_spare", [onState]]]);
  });

  it("leaves the panel those on removed or unchanged items and on the revision", () => {
    expect(placeComments(items, all).rest).toEqual([onRemoved, onRemovedState, onUnchanged, onRevision]);
  });

  it("leaves the panel all comments when there is no diff", () => {
    const placed = placeComments(null, all);
    expect(placed.rest).toEqual(all);
    expect(placed.byProcessor.size + placed.byState.size).toBe(0);
  });
});

describe("parameterRows", () => {
  it("lists the parameters added, changed and removed with their values", () => {
    expect(parameterRows(diff.parameters)).toEqual([
      { name: "K", status: "added", new: 3 },
      { name: "H", status: "changed", old: 2, new: 2.5 },
      { name: "OLD", status: "removed", old: 1 },
    ]);
  });
});

describe("diffSummary", () => {
  it("counts every kind of change", () => {
    expect(diffSummary(diff, diffItems(diff, baseDoc, headDoc))).toBe(
      "processors: 1 added, 1 changed, 1 removed · states: 1 added, 1 changed, 1 removed · " +
        "parameters: 3 changed · other fields: cycle · layout changed too",
    );
  });

  it("names only what changed", () => {
    const small: Schemas["Diff"] = {
      ...diff,
      layout_changed: false,
      other: [],
      parameters: { added: {}, changed: [{ field: "H", old: 2, new: 2.5 }], removed: {} },
      processors: { added: [], changed: diff.processors.changed, removed: [] },
      states: { added: ["f_spare"], changed: [], removed: [] },
    };
    expect(diffSummary(small, diffItems(small, baseDoc, headDoc))).toBe(
      "processors: 1 changed · states: 1 added · parameters: 1 changed",
    );
  });
});
