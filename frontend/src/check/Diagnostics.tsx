// The checker's answer as pages show it: the diagnostics (severity, code, message, where, line)
// and the static schedule. The editor passes `onPick` to jump to what a row names; the job pages
// show them as they are.
import type { Schemas } from "../api";
import styles from "./Diagnostics.module.css";

type Diagnostic = Schemas["Diagnostic"];

const SEVERITY: Partial<Record<Diagnostic["severity"], string>> = {
  error: styles.error,
  warning: styles.warning,
};

interface DiagnosticTableProps {
  diagnostics: readonly Diagnostic[] | null | undefined;
  /** Called with the row's diagnostic when it is clicked; rows are pickable only with it. */
  onPick?: (diagnostic: Diagnostic) => void;
}

export function DiagnosticTable({ diagnostics, onPick }: DiagnosticTableProps) {
  if (!diagnostics?.length) return <p className="muted">No diagnostics.</p>;
  return (
    <table className={onPick ? `${styles.diagnostics} ${styles.pickable}` : styles.diagnostics} data-testid="diagnostics">
      <thead>
        <tr>
          <th>severity</th>
          <th>code</th>
          <th>message</th>
          <th>where</th>
          <th>line</th>
        </tr>
      </thead>
      <tbody>
        {diagnostics.map((d, i) => (
          <tr
            key={i}
            className={SEVERITY[d.severity]}
            data-testid="diagnostic"
            data-code={d.code}
            onClick={
              onPick
                ? () => {
                    onPick(d);
                  }
                : undefined
            }
          >
            <td>{d.severity}</td>
            <td>
              <code>{d.code}</code>
            </td>
            <td>{d.message}</td>
            <td>{d.processor || d.state || ""}</td>
            <td>{d.line ? `${d.line}:${d.column ?? ""}` : ""}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

/** What picking a schedule entry selects: its processor. */
export interface ProcessorPick {
  type: "processor";
  name: string;
}

interface ScheduleListProps {
  schedule: readonly Schemas["ScheduleEntry"][] | null | undefined;
  /** With it, a processor's name is a button that selects it (not the superposition's). */
  onPick?: (pick: ProcessorPick) => void;
  /** What an empty or missing schedule says. */
  empty?: string;
}

/** The schedule in order; with `onPick`, a processor's name selects it (not the superposition). */
export function ScheduleList({ schedule, onPick, empty = "No schedule (the model has errors)." }: ScheduleListProps) {
  if (!schedule?.length) return <p className="muted">{empty}</p>;
  return (
    <ol className={styles.schedule} data-testid="schedule">
      {schedule.map((entry) => (
        <li key={entry.processor}>
          {onPick && entry.kind !== "superposition" ? (
            <button
              type="button"
              className={styles.link}
              onClick={() => {
                onPick({ type: "processor", name: entry.processor });
              }}
            >
              {entry.processor}
            </button>
          ) : (
            entry.processor
          )}{" "}
          <span className="muted">
            {entry.kind}
            {entry.level ? `, level ${entry.level}` : ""}
          </span>
        </li>
      ))}
    </ol>
  );
}
