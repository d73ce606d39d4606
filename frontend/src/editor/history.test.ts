import { describe, expect, it } from "vitest";
import { canRedo, canUndo, COALESCE_MS, record, redo, start, undo } from "./history";

describe("the undo history", () => {
  it("undoes and redoes steps in order, and a new step drops what was undone", () => {
    let h = start("a");
    h = record(h, "b", { at: 0 });
    h = record(h, "c", { at: 10 });
    expect(canRedo(h)).toBe(false);
    h = undo(h);
    expect(h.present).toBe("b");
    h = undo(h);
    expect(h.present).toBe("a");
    expect(canUndo(h)).toBe(false);
    expect(undo(h)).toBe(h);
    h = redo(h);
    expect(h.present).toBe("b");
    h = record(h, "d", { at: 20 });
    expect(h.past).toEqual(["a", "b"]);
    expect(canRedo(h)).toBe(false);
    expect(redo(h)).toBe(h);
  });

  it("makes one step of edits of the same group that follow closely", () => {
    let h = start("");
    for (const [i, text] of ["x", "xy", "xyz"].entries()) h = record(h, text, { group: "code:goalie", at: i * 100 });
    expect(h.past).toEqual([""]);
    expect(h.present).toBe("xyz");
    h = record(h, "xyz!", { group: "code:goalie", at: 200 + COALESCE_MS + 1 }); // after a pause: a step of its own
    expect(h.past).toEqual(["", "xyz"]);
  });

  it("keeps steps of other groups, and steps without a group, apart", () => {
    let h = start(0);
    h = record(h, 1, { group: "code:a", at: 0 });
    h = record(h, 2, { group: "code:b", at: 1 });
    h = record(h, 3, { at: 2 });
    h = record(h, 4, { at: 3 });
    h = record(h, 5, { group: "code:b", at: 4 });
    expect(h.past).toEqual([0, 1, 2, 3, 4]);
  });

  it("never joins a step to one undone or redone", () => {
    let h = start("a");
    h = record(h, "ab", { group: "code:p", at: 0 });
    h = undo(h);
    h = record(h, "ac", { group: "code:p", at: 1 });
    expect(h.past).toEqual(["a"]);
    h = redo(undo(h));
    h = record(h, "acd", { group: "code:p", at: 2 });
    expect(h.past).toEqual(["a", "ac"]);
  });

  it("records nothing for the same document, and forgets the oldest steps past its depth", () => {
    const h = start("a");
    expect(record(h, "a", { at: 0 })).toBe(h);
    let deep = start(0);
    for (let i = 1; i <= 10; i++) deep = record(deep, i, { at: i }, 3);
    expect(deep.past).toEqual([7, 8, 9]);
    expect(deep.present).toBe(10);
  });
});
