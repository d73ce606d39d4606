// A processor's code as diff rows: removed lines red, added lines green, with the old and new line
// numbers. Comments on a line of the new code sit under it; a new line's number opens a form for one.
import { Fragment, useState } from "react";
import { CommentForm, Thread } from "./Comments";

export default function CodeDiff({ processor, rows, comments, onPost }) {
  const [commenting, setCommenting] = useState(null); // the new line a form is open under
  const onLine = (n) => comments.filter((c) => c.line === n);
  return (
    <table className="rv-code" data-testid={`code-diff-${processor}`}>
      <tbody>
        {rows.map((row, i) => (
          <Fragment key={i}>
            <tr className={`rv-${row.kind}`} data-testid={row.kind === "hunk" ? undefined : `line-${row.kind}`}>
              {row.kind === "hunk" ? (
                <td colSpan={4} className="rv-hunk">
                  {row.text}
                </td>
              ) : (
                <>
                  <td className="rv-num">{row.old ?? ""}</td>
                  <td className="rv-num">
                    {row.new !== undefined && (
                      <button
                        type="button"
                        className="link"
                        title={`Comment on line ${row.new}`}
                        onClick={() => setCommenting(row.new)}
                      >
                        {row.new}
                      </button>
                    )}
                  </td>
                  <td className="rv-sign">{row.kind === "add" ? "+" : row.kind === "del" ? "-" : " "}</td>
                  <td className="rv-text">{row.text}</td>
                </>
              )}
            </tr>
            {row.new !== undefined && (onLine(row.new).length > 0 || commenting === row.new) && (
              <tr className="rv-line-comments">
                <td colSpan={4}>
                  <Thread comments={onLine(row.new)} />
                  {commenting === row.new && (
                    <CommentForm
                      anchor={{ processor, line: row.new }}
                      onPost={onPost}
                      onClose={() => setCommenting(null)}
                    />
                  )}
                </td>
              </tr>
            )}
          </Fragment>
        ))}
      </tbody>
    </table>
  );
}

/** The new-code line numbers the rows show (comments on other lines go with the processor). */
export function shownLines(rows) {
  return new Set(rows.filter((r) => r.new !== undefined).map((r) => r.new));
}
