// beTee's view of a behavior system (paper section 5): one bar per activation, 0..1, so that
// one sees at a glance which behaviors are active and how smoothly they hand over.
import { round } from "./format";
import type { TracedState } from "./states";
import styles from "./ActivationBars.module.css";

interface Props {
  states: readonly TracedState[];
  /** One number (or null: the robot is not on the field) per state of `states`. */
  values: readonly (number | null)[];
}

export default function ActivationBars({ states, values }: Props) {
  if (!states.length) return <p className="muted">This robot has no activations.</p>;
  return (
    <ul
      className={styles.bars}
      aria-label="activations"
      data-values={values.map((v) => (v === null ? "-" : round(v))).join(" ")}
    >
      {states.map((s, i) => {
        const v = values[i];
        const shown = v === null ? null : Math.min(1, Math.max(0, v));
        return (
          <li key={s.name}>
            <span className={styles.name}>{s.name}</span>
            <span
              className={styles.bar}
              role="meter"
              aria-label={s.name}
              aria-valuemin={0}
              aria-valuemax={1}
              aria-valuenow={v === null ? undefined : round(v)}
              data-testid={`bar-${s.name}`}
              data-value={v === null ? "" : round(v)}
            >
              <span className={styles.fill} style={{ width: `${(shown ?? 0) * 100}%` }} />
            </span>
            <span className={styles.value}>{v === null ? "–" : v.toFixed(2)}</span>
          </li>
        );
      })}
    </ul>
  );
}
