// The two kinds of graph node: a processor (coloured and labelled by its kind, red with errors,
// a higher activation with its level) and a state (coloured by its class). Handles: reads come in
// on the left, writes go out on the right. Each node has a pin that keeps it out of auto-layout.
import { Handle, Position, type NodeProps, type NodeTypes } from "@xyflow/react";
import { createContext, memo, useContext } from "react";
import type { ProcessorNode as ProcessorNodeType, StateNode as StateNodeType } from "./graph";
import styles from "./nodes.module.css";

/** How the editor names a processor kind (paper section 3). */
export const KIND_LABEL: Record<string, string | undefined> = {
  sensor_filter: "sensor filter",
  higher_activation: "higher activation",
  elementary_activation: "activation dynamics",
  elementary_target: "target dynamics",
};

/** The class that colours a processor kind (the --kind-* tokens), "" for a kind the format lacks. */
export const KIND_CLASS: Record<string, string | undefined> = {
  sensor_filter: styles.kindSensorFilter,
  higher_activation: styles.kindHigherActivation,
  elementary_activation: styles.kindElementaryActivation,
  elementary_target: styles.kindElementaryTarget,
};

/** The class that colours a state class (the --class-* tokens). */
export const CLASS_CLASS: Record<string, string | undefined> = {
  sensor: styles.classSensor,
  sensor_var: styles.classSensorVar,
  activation: styles.classActivation,
  target: styles.classTarget,
  actuator: styles.classActuator,
  unknown: styles.classUnknown,
};

const classes = (...names: (string | false | undefined)[]) => names.filter(Boolean).join(" ");

/** Pins or unpins the node of a name; given by the graph to its nodes. */
export const PinToggle = createContext<(name: string) => void>(() => undefined);

/** The pin of a node: filled when auto-layout leaves the node where it is. */
function Pin({ name, pinned }: { name: string; pinned: boolean }) {
  const toggle = useContext(PinToggle);
  return (
    <button
      type="button"
      className={classes("nodrag", styles.pin, pinned && styles.pinned)}
      aria-pressed={pinned}
      aria-label={pinned ? `unpin ${name}` : `pin ${name}`}
      title={pinned ? "Pinned: auto-layout leaves it here (click to unpin)" : "Pin: auto-layout leaves it here"}
      data-testid={`pin-${name}`}
      onClick={(event) => {
        event.stopPropagation();
        toggle(name);
      }}
    >
      <svg viewBox="0 0 12 12" width="10" height="10" aria-hidden="true">
        <circle cx="6" cy="4.5" r="3.2" />
        <path d="M6 7.5 V11.5" />
      </svg>
    </button>
  );
}

function ProcessorNode({ data, selected }: NodeProps<ProcessorNodeType>) {
  const label = KIND_LABEL[data.kind] ?? data.kind;
  return (
    <div
      className={classes(
        styles.node,
        styles.processor,
        KIND_CLASS[data.kind],
        data.errors ? styles.hasErrors : data.warnings > 0 && styles.hasWarnings,
        selected && styles.selected,
        data.current && styles.current,
      )}
      data-testid={`processor-${data.name}`}
      data-errors={data.errors}
      aria-label={`processor ${data.name}, ${label}${data.level !== undefined ? `, level ${data.level}` : ""}${data.errors ? `, ${data.errors} errors` : ""}`}
    >
      <Handle type="target" position={Position.Left} />
      <div className={styles.name} title={data.name}>
        {data.name}
      </div>
      <div className={styles.kind}>
        {data.step ? <span className={styles.step}>{data.step}</span> : null}
        {data.level !== undefined && (
          <span className={styles.level} title={`level ${data.level}`} data-testid={`level-${data.name}`}>
            L{data.level}
          </span>
        )}
        {label}
        {data.errors ? <span className={styles.badge}>{data.errors}</span> : null}
      </div>
      <Pin name={data.name} pinned={data.pinned} />
      <Handle type="source" position={Position.Right} />
    </div>
  );
}

function StateNode({ data, selected }: NodeProps<StateNodeType>) {
  return (
    <div
      className={classes(
        styles.node,
        styles.state,
        CLASS_CLASS[data.cls],
        data.errors > 0 && styles.hasErrors,
        selected && styles.selected,
        data.current && styles.current,
      )}
      data-testid={`state-${data.name}`}
      aria-label={`${data.cls} ${data.name}`}
      title={[data.name, data.cls, data.type, data.unit].filter(Boolean).join(", ")}
    >
      {data.cls !== "sensor" && <Handle type="target" position={Position.Left} />}
      <span className={styles.name}>{data.name}</span>
      {data.public && (
        <span className={styles.public} title="shared with the team mates">
          {" "}
          ⇄
        </span>
      )}
      <Pin name={data.name} pinned={data.pinned} />
      <Handle type="source" position={Position.Right} />
    </div>
  );
}

// At module level, so that React Flow sees the same node types on every render.
export const nodeTypes = { processor: memo(ProcessorNode), state: memo(StateNode) } satisfies NodeTypes;
