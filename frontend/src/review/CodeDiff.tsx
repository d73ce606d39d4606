// A processor's code as diff rows: removed lines red, added lines green, with the old and new line
// numbers. Comments on a line of the new code sit under it; a new line's number opens a form for one.
import { Fragment, useState } from "react";
import styles from "./CodeDiff.module.css";
import { CommentForm, Thread, type PostComment } from "./Comments";
import type { Comment } from "./items";
import { newLine, oldLine, type DiffRow } from "./unified";

const LOOK: Readonly<Record<DiffRow["kind"], string>> = {
  hunk: styles.hunkRow,
  add: styles.add,
  del: styles.del,
  ctx: styles.ctx,
};

const SIGN: Readonly<Record<DiffRow["kind"], string>> = { hunk: "", add: "+", del: "-", ctx: " " };

interface CodeDiffProps {
  processor: string;
  rows: readonly DiffRow[];
  /** The comments on lines the rows show. */
  comments: readonly Comment[];
  onPost: PostComment;
}

export default function CodeDiff({ processor, rows, comments, onPost }: CodeDiffProps) {
  const [commenting, setCommenting] = useState<number | null>(null); // the new line a form is open under
  const onLine = (n: number) => comments.filter((c) => c.line === n);
  return (
    <table className={styles.code} data-testid={`code-diff-${processor}`}>
      <tbody>
        {rows.map((row, i) => {
          const line = newLine(row);
          const thread = line === undefined ? [] : onLine(line);
          return (
            <Fragment key={i}>
              <tr className={LOOK[row.kind]} data-testid={row.kind === "hunk" ? undefined : `line-${row.kind}`}>
                {row.kind === "hunk" ? (
                  <td colSpan={4} className={styles.hunk}>
                    {row.text}
                  </td>
                ) : (
                  <>
                    <td className={styles.num}>{oldLine(row) ?? ""}</td>
                    <td className={styles.num}>
                      {line !== undefined && (
                        <button
                          type="button"
                          className={styles.lineButton}
                          title={`Comment on line ${line}`}
                          onClick={() => {
                            setCommenting(line);
                          }}
                        >
                          {line}
                        </button>
                      )}
                    </td>
                    <td className={styles.sign}>{SIGN[row.kind]}</td>
                    <td className={styles.text}>{row.text}</td>
                  </>
                )}
              </tr>
              {line !== undefined && (thread.length > 0 || commenting === line) && (
                <tr className={styles.lineComments}>
                  <td colSpan={4}>
                    <Thread comments={thread} />
                    {commenting === line && (
                      <CommentForm
                        anchor={{ processor, line }}
                        onPost={onPost}
                        onClose={() => {
                          setCommenting(null);
                        }}
                      />
                    )}
                  </td>
                </tr>
              )}
            </Fragment>
          );
        })}
      </tbody>
    </table>
  );
}
