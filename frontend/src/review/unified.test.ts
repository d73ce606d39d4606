import { describe, expect, it } from "vitest";
import { diffRows, newLine, oldLine, shownLines, wholeRows } from "./unified";

describe("diffRows", () => {
  it("numbers a removed and an added line by the hunk's start", () => {
    expect(diffRows("@@ -1 +1 @@\n-x = 1;\n+x = 2;\n")).toEqual([
      { kind: "hunk", text: "@@ -1 +1 @@" },
      { kind: "del", text: "x = 1;", old: 1 },
      { kind: "add", text: "x = 2;", new: 1 },
    ]);
  });

  it("skips the file header and counts context lines on both sides", () => {
    const text = "--- a\n+++ b\n@@ -2,3 +2,3 @@\n a\n-b\n+c\n d\n";
    expect(diffRows(text)).toEqual([
      { kind: "hunk", text: "@@ -2,3 +2,3 @@" },
      { kind: "ctx", text: "a", old: 2, new: 2 },
      { kind: "del", text: "b", old: 3 },
      { kind: "add", text: "c", new: 3 },
      { kind: "ctx", text: "d", old: 4, new: 4 },
    ]);
  });

  it("starts every hunk at its own line numbers", () => {
    const rows = diffRows("@@ -1 +1 @@\n-a\n+b\n@@ -10,2 +10,3 @@\n x\n+y\n z\n");
    expect(rows.slice(3)).toEqual([
      { kind: "hunk", text: "@@ -10,2 +10,3 @@" },
      { kind: "ctx", text: "x", old: 10, new: 10 },
      { kind: "add", text: "y", new: 11 },
      { kind: "ctx", text: "z", old: 11, new: 12 },
    ]);
  });

  it("counts an empty side (-0,0) from line 1", () => {
    expect(diffRows("@@ -0,0 +1,2 @@\n+a\n+b\n")).toEqual([
      { kind: "hunk", text: "@@ -0,0 +1,2 @@" },
      { kind: "add", text: "a", new: 1 },
      { kind: "add", text: "b", new: 2 },
    ]);
    expect(diffRows("@@ -1 +0,0 @@\n-a\n")).toEqual([
      { kind: "hunk", text: "@@ -1 +0,0 @@" },
      { kind: "del", text: "a", old: 1 },
    ]);
  });

  it("keeps an empty code line of the context and leaves out the no-newline marker", () => {
    expect(diffRows("@@ -1,2 +1,2 @@\n \n-a\n\\ No newline at end of file\n+b\n")).toEqual([
      { kind: "hunk", text: "@@ -1,2 +1,2 @@" },
      { kind: "ctx", text: "", old: 1, new: 1 },
      { kind: "del", text: "a", old: 2 },
      { kind: "add", text: "b", new: 2 },
    ]);
  });

  it("has no rows for no diff", () => {
    expect(diffRows(null)).toEqual([]);
    expect(diffRows("")).toEqual([]);
  });
});

describe("wholeRows", () => {
  it("shows a new processor's code as added lines from 1", () => {
    expect(wholeRows("a = 1;\nb = 2;\n", "add")).toEqual([
      { kind: "add", text: "a = 1;", new: 1 },
      { kind: "add", text: "b = 2;", new: 2 },
    ]);
  });

  it("shows a removed processor's code as removed lines, the last one without a newline too", () => {
    expect(wholeRows("a\n\nb", "del")).toEqual([
      { kind: "del", text: "a", old: 1 },
      { kind: "del", text: "", old: 2 },
      { kind: "del", text: "b", old: 3 },
    ]);
  });

  it("has no rows for empty code or a value that is no text", () => {
    expect(wholeRows("", "add")).toEqual([]);
    expect(wholeRows(undefined, "add")).toEqual([]);
    expect(wholeRows(42, "del")).toEqual([]);
  });
});

describe("line numbers of rows", () => {
  const rows = diffRows("@@ -4,3 +4,3 @@\n a\n-b\n+c\n d\n");

  it("gives the new number of added and context lines and the old one of removed and context lines", () => {
    expect(rows.map(newLine)).toEqual([undefined, 4, undefined, 5, 6]);
    expect(rows.map(oldLine)).toEqual([undefined, 4, 5, undefined, 6]);
  });

  it("lists the new-code lines shown", () => {
    expect([...shownLines(rows)]).toEqual([4, 5, 6]);
    expect(shownLines(wholeRows("x\ny", "del")).size).toBe(0);
  });
});
