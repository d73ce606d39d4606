// A row of figures with their labels (a job's times, a result's counts and metrics).
import type { ReactNode } from "react";
import styles from "./Stats.module.css";

export function Stats({ children, testId }: { children: ReactNode; testId?: string }) {
  return (
    <dl className={styles.stats} data-testid={testId}>
      {children}
    </dl>
  );
}

/** One figure; "–" when there is none. `testId` marks the value. */
export function Stat({ label, value, testId }: { label: string; value: ReactNode; testId?: string }) {
  return (
    <div>
      <dt>{label}</dt>
      <dd data-testid={testId}>{value ?? "–"}</dd>
    </div>
  );
}
