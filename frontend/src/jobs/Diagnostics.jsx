// The checker's answer as a job carries it (check.json, or the result of a job whose model did
// not pass): the verdict, every diagnostic with its code and place, and the schedule.
import { DiagnosticTable, ScheduleList } from "../check/Diagnostics";

/** A checker answer {ok, diagnostics, schedule}: verdict, diagnostics, schedule. */
export function CheckAnswer({ answer }) {
  const errors = answer.diagnostics.filter((d) => d.severity === "error").length;
  const warnings = answer.diagnostics.filter((d) => d.severity === "warning").length;
  return (
    <div className="dd-check-answer">
      <p data-testid="check-verdict" className={answer.ok ? "dd-job-ok" : "error"}>
        {answer.ok ? "The model passes the checker" : "The model does not pass the checker"}: {errors} error
        {errors === 1 ? "" : "s"}, {warnings} warning{warnings === 1 ? "" : "s"}.
      </p>
      <h4>Diagnostics</h4>
      <DiagnosticTable diagnostics={answer.diagnostics} />
      {answer.schedule && (
        <>
          <h4>Schedule</h4>
          <ScheduleList schedule={answer.schedule} />
        </>
      )}
    </div>
  );
}
