// The two kinds of graph node: a processor (coloured and labelled by its kind, red with errors)
// and a state (coloured by its class). Handles: reads come in on the left, writes go out on the right.
import { Handle, Position } from "@xyflow/react";

export const KIND_LABEL = {
  sensor_filter: "sensor filter",
  higher_activation: "higher activation",
  elementary_activation: "activation dynamics",
  elementary_target: "target dynamics",
};

function ProcessorNode({ data, selected }) {
  const classes = ["dd-node", "dd-processor", `kind-${data.kind}`];
  if (data.errors) classes.push("has-errors");
  else if (data.warnings) classes.push("has-warnings");
  if (selected) classes.push("selected");
  if (data.current) classes.push("current");
  return (
    <div
      className={classes.join(" ")}
      data-testid={`processor-${data.name}`}
      data-errors={data.errors || 0}
      aria-label={`processor ${data.name}, ${KIND_LABEL[data.kind] || data.kind}${data.errors ? `, ${data.errors} errors` : ""}`}
    >
      <Handle type="target" position={Position.Left} />
      <div className="dd-node-name">{data.name}</div>
      <div className="dd-node-kind">
        {data.step ? <span className="dd-step">{data.step}</span> : null}
        {KIND_LABEL[data.kind] || String(data.kind)}
        {data.errors ? <span className="dd-badge">{data.errors}</span> : null}
      </div>
      <Handle type="source" position={Position.Right} />
    </div>
  );
}

function StateNode({ data, selected }) {
  const classes = ["dd-node", "dd-state", `class-${data.cls}`];
  if (data.errors) classes.push("has-errors");
  if (selected) classes.push("selected");
  if (data.current) classes.push("current");
  return (
    <div
      className={classes.join(" ")}
      data-testid={`state-${data.name}`}
      aria-label={`${data.cls} ${data.name}`}
      title={[data.cls, data.type, data.unit].filter(Boolean).join(", ")}
    >
      {data.cls !== "sensor" && <Handle type="target" position={Position.Left} />}
      <span className="dd-node-name">{data.name}</span>
      {data.public && <span className="dd-public" title="shared with the team mates"> ⇄</span>}
      <Handle type="source" position={Position.Right} />
    </div>
  );
}

export const nodeTypes = { processor: ProcessorNode, state: StateNode };
