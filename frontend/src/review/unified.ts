// The unified diff of a processor's code (as the service's diff answers it) as rows to show, each
// with its line numbers in the old and the new code, so that comments can sit at a line.

/** One row of a code diff: a hunk header, or a line added, removed or kept (context), with its
 * number in the old code (not for an added line) and in the new one (not for a removed line). */
export type DiffRow =
  | { kind: "hunk"; text: string }
  | { kind: "add"; text: string; new: number }
  | { kind: "del"; text: string; old: number }
  | { kind: "ctx"; text: string; old: number; new: number };

export type LineRow = Exclude<DiffRow, { kind: "hunk" }>;

const HUNK = /^@@ -(\d+)(?:,\d+)? \+(\d+)(?:,\d+)? @@/;

/** Rows of a unified diff text.
 *
 * "@@ -1 +1 @@\n-x = 1;\n+x = 2;\n" gives a hunk row, then del (old 1) and add (new 1). */
export function diffRows(text: string | null): DiffRow[] {
  const rows: DiffRow[] = [];
  let oldLine = 0;
  let newLine = 0;
  let inHunk = false;
  for (const line of (text ?? "").split("\n")) {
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
    } else if (line.startsWith("+")) {
      rows.push({ kind: "add", text: line.slice(1), new: newLine++ });
    } else if (line.startsWith("-")) {
      rows.push({ kind: "del", text: line.slice(1), old: oldLine++ });
    } else if (line.startsWith(" ")) {
      rows.push({ kind: "ctx", text: line.slice(1), old: oldLine++, new: newLine++ });
    }
  }
  return rows;
}

/** Rows that show a whole code text as added (a new processor), or as removed; no rows for a
 * value that is not a text. */
export function wholeRows(code: unknown, kind: "add" | "del"): LineRow[] {
  const lines = typeof code === "string" ? code.split("\n") : [];
  if (lines.length && lines[lines.length - 1] === "") lines.pop();
  return lines.map((text, i) => (kind === "add" ? { kind, text, new: i + 1 } : { kind, text, old: i + 1 }));
}

/** The new-code line number of a row, if it has one (added and context lines). */
export function newLine(row: DiffRow): number | undefined {
  return row.kind === "add" || row.kind === "ctx" ? row.new : undefined;
}

/** The old-code line number of a row, if it has one (removed and context lines). */
export function oldLine(row: DiffRow): number | undefined {
  return row.kind === "del" || row.kind === "ctx" ? row.old : undefined;
}

/** The new-code line numbers the rows show (comments on other lines go with the processor). */
export function shownLines(rows: readonly DiffRow[]): Set<number> {
  const lines = new Set<number>();
  for (const row of rows) {
    const line = newLine(row);
    if (line !== undefined) lines.add(line);
  }
  return lines;
}
