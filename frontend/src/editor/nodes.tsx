// The two kinds of graph node: a processor (coloured and labelled by its kind, red with errors)
// and a state (coloured by its class). Handles: reads come in on the left, writes go out on the right.
import { Handle, Position, type NodeProps, type NodeTypes } from "@xyflow/react";
import { memo } from "react";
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
      aria-label={`processor ${data.name}, ${label}${data.errors ? `, ${data.errors} errors` : ""}`}
    >
      <Handle type="target" position={Position.Left} />
      <div className={styles.name}>{data.name}</div>
      <div className={styles.kind}>
        {data.step ? <span className={styles.step}>{data.step}</span> : null}
        {label}
        {data.errors ? <span className={styles.badge}>{data.errors}</span> : null}
      </div>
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
      title={[data.cls, data.type, data.unit].filter(Boolean).join(", ")}
    >
      {data.cls !== "sensor" && <Handle type="target" position={Position.Left} />}
      <span className={styles.name}>{data.name}</span>
      {data.public && (
        <span className={styles.public} title="shared with the team mates">
          {" "}
          ⇄
        </span>
      )}
      <Handle type="source" position={Position.Right} />
    </div>
  );
}

// At module level, so that React Flow sees the same node types on every render.
export const nodeTypes = { processor: memo(ProcessorNode), state: memo(StateNode) } satisfies NodeTypes;
