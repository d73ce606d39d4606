// The checker's answer as a job carries it (check.json, or the result of a job whose model did
// not pass): the verdict, every diagnostic with its code and place, and the schedule.
import type { Schemas } from "../api";
import { DiagnosticTable, ScheduleList } from "../check/Diagnostics";
import styles from "./Diagnostics.module.css";

/** "1 error", "2 warnings". */
function count(n: number, what: string): string {
  return `${n} ${what}${n === 1 ? "" : "s"}`;
}

/** A checker answer {ok, diagnostics, schedule}: verdict, diagnostics, schedule. */
export function CheckAnswer({ answer }: { answer: Schemas["CheckResult"] }) {
  const errors = answer.diagnostics.filter((d) => d.severity === "error").length;
  const warnings = answer.diagnostics.filter((d) => d.severity === "warning").length;
  return (
    <div>
      <p data-testid="check-verdict" className={answer.ok ? styles.ok : "error"}>
        {answer.ok ? "The model passes the checker" : "The model does not pass the checker"}: {count(errors, "error")},{" "}
        {count(warnings, "warning")}.
      </p>
      <h4>Diagnostics</h4>
      <DiagnosticTable diagnostics={answer.diagnostics} />
      <h4>Schedule</h4>
      <ScheduleList schedule={answer.schedule} />
    </div>
  );
}
