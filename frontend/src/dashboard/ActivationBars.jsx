// beTee's view of a behavior system (paper section 5): one bar per activation, 0..1, so that
// one sees at a glance which behaviors are active and how smoothly they hand over.
import "./dashboard.css";

/** `values`: one number (or null: the robot is not on the field) per state of `states`. */
export default function ActivationBars({ states, values }) {
  if (!states.length) return <p className="muted">This robot has no activations.</p>;
  return (
    <ul
      className="dd-bars"
      aria-label="activations"
      data-values={values.map((v) => (v === null ? "-" : round(v))).join(" ")}
    >
      {states.map((s, i) => {
        const v = values[i];
        const shown = v === null ? null : Math.min(1, Math.max(0, v));
        return (
          <li key={s.name}>
            <span className="dd-bar-name">{s.name}</span>
            <span
              className="dd-bar"
              role="meter"
              aria-label={s.name}
              aria-valuemin={0}
              aria-valuemax={1}
              aria-valuenow={v === null ? undefined : round(v)}
              data-testid={`bar-${s.name}`}
              data-value={v === null ? "" : round(v)}
            >
              <span className="dd-bar-fill" style={{ width: `${(shown ?? 0) * 100}%` }} />
            </span>
            <span className="dd-bar-value">{v === null ? "–" : v.toFixed(2)}</span>
          </li>
        );
      })}
    </ul>
  );
}

/** Three decimals: what a test and a screen reader need, without float noise. */
export function round(v) {
  return Math.round(v * 1000) / 1000;
}
