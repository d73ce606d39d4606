// The legend of the graph: the colour of each processor kind and state class (the same classes
// the nodes use, so it follows the theme), the kinds of edges, the level badge and the pin.
import { PROCESSOR_KINDS, STATE_CLASSES } from "./edits";
import { CLASS_CLASS, KIND_CLASS, KIND_LABEL } from "./nodes";
import node from "./nodes.module.css";
import styles from "./Legend.module.css";

/** The classes a graph shows: the platform's sensors and actuators around the declared ones. */
const CLASSES = ["sensor", ...STATE_CLASSES, "actuator", "unknown"];
const CLASS_LABEL: Record<string, string | undefined> = {
  sensor_var: "sensor variable",
  unknown: "undeclared name",
};

const EDGES = [
  { kind: "link", label: "read / write", className: styles.edgeRead },
  { kind: "drive", label: "target drives actuator", className: styles.edgeDrive },
  { kind: "team", label: "team read (mates.NAME)", className: styles.edgeTeam },
];

export default function Legend() {
  return (
    <details className={styles.legend} open data-testid="legend">
      <summary>Legend</summary>
      <ul aria-label="processor kinds">
        {PROCESSOR_KINDS.map((kind) => (
          <li key={kind} data-kind={kind}>
            <span className={`${styles.kind} ${KIND_CLASS[kind] ?? ""}`} aria-hidden="true" />
            {KIND_LABEL[kind] ?? kind}
          </li>
        ))}
      </ul>
      <ul aria-label="state classes">
        {CLASSES.map((cls) => (
          <li key={cls} data-class={cls}>
            <span className={`${styles.cls} ${CLASS_CLASS[cls] ?? ""}`} aria-hidden="true" />
            {CLASS_LABEL[cls] ?? cls}
          </li>
        ))}
      </ul>
      <ul aria-label="edges and marks">
        {EDGES.map((e) => (
          <li key={e.kind} data-edge={e.kind}>
            <svg className={e.className} width="26" height="8" aria-hidden="true">
              <path d="M1 4 H25" />
            </svg>
            {e.label}
          </li>
        ))}
        <li>
          <span className={node.level}>L2</span> level
        </li>
        <li>
          <span className={`${styles.pin} ${node.pinned}`} aria-hidden="true">
            ●
          </span>
          pinned: auto-layout keeps it (dragged, or pinned by hand)
        </li>
      </ul>
    </details>
  );
}
