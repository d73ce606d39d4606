import { describe, expect, it } from "vitest";
import { commandOf, type Keystroke } from "./keys";

const stroke = (key: string, mods: Partial<Keystroke> = {}): Keystroke => ({
  key,
  ctrlKey: true,
  metaKey: false,
  shiftKey: false,
  altKey: false,
  ...mods,
});

describe("the editor's keyboard commands", () => {
  it("reads Ctrl and ⌘ alike", () => {
    expect(commandOf(stroke("z"), false)).toBe("undo");
    expect(commandOf(stroke("z", { ctrlKey: false, metaKey: true }), false)).toBe("undo");
    expect(commandOf(stroke("z", { ctrlKey: false }), false)).toBeNull();
  });

  it("redoes with Ctrl+Shift+Z and Ctrl+Y", () => {
    expect(commandOf(stroke("Z", { shiftKey: true }), false)).toBe("redo");
    expect(commandOf(stroke("y"), false)).toBe("redo");
  });

  it("knows select all, copy, cut, paste, duplicate and save", () => {
    expect(["a", "c", "x", "v", "d", "s"].map((k) => commandOf(stroke(k), false))).toEqual([
      "selectAll",
      "copy",
      "cut",
      "paste",
      "duplicate",
      "save",
    ]);
    expect(commandOf(stroke("q"), false)).toBeNull();
    expect(commandOf(stroke("c", { altKey: true }), false)).toBeNull();
    expect(commandOf(stroke("C", { shiftKey: true }), false)).toBeNull();
  });

  it("leaves every key but save to a text field", () => {
    for (const key of ["z", "y", "a", "c", "x", "v", "d"]) expect(commandOf(stroke(key), true)).toBeNull();
    expect(commandOf(stroke("Z", { shiftKey: true }), true)).toBeNull();
    expect(commandOf(stroke("s"), true)).toBe("save");
  });
});
