// The unified diff of a processor's code (as the service's diff answers it) as rows to show, each
// with its line numbers in the old and the new code, so that comments can sit at a line.

const HUNK = /^@@ -(\d+)(?:,\d+)? \+(\d+)(?:,\d+)? @@/;

/** Rows of a unified diff text: {kind: "hunk" | "add" | "del" | "ctx", text, old, new}.
 *
 * "@@ -1 +1 @@\n-x = 1;\n+x = 2;\n" gives a hunk row, then del (old 1) and add (new 1). */
export function diffRows(text) {
  const rows = [];
  let oldLine = 0;
  let newLine = 0;
  let inHunk = false;
  for (const line of (text || "").split("\n")) {
    const hunk = HUNK.exec(line);
    if (hunk) {
      inHunk = true;
      oldLine = Number(hunk[1]);
      newLine = Number(hunk[2]);
      // "-0,0" and "+0,0" stand for an empty side: its first line would be 1.
      if (oldLine === 0) oldLine = 1;
      if (newLine === 0) newLine = 1;
      rows.push({ kind: "hunk", text: line });
    } else if (!inHunk || line === "") {
      continue; // the ---/+++ header, and the end of the text
    } else if (line[0] === "+") {
      rows.push({ kind: "add", text: line.slice(1), new: newLine++ });
    } else if (line[0] === "-") {
      rows.push({ kind: "del", text: line.slice(1), old: oldLine++ });
    } else if (line[0] === " ") {
      rows.push({ kind: "ctx", text: line.slice(1), old: oldLine++, new: newLine++ });
    }
  }
  return rows;
}

/** Rows that show a whole code text as added (a new processor), or as removed. */
export function wholeRows(code, kind) {
  const lines = typeof code === "string" ? code.split("\n") : [];
  if (lines.length && lines[lines.length - 1] === "") lines.pop();
  return lines.map((text, i) => (kind === "add" ? { kind, text, new: i + 1 } : { kind, text, old: i + 1 }));
}
