// The hypergraph in React Flow. The draft decides what is drawn; React Flow keeps what only the
// view knows (measured sizes, selection, a node being dragged), merged into each new drawing.
import { Background, Controls, MiniMap, ReactFlow } from "@xyflow/react";
import "@xyflow/react/style.css";
import { useCallback, useEffect, useMemo, useRef, useState } from "react";
import { layoutOf } from "./edits";
import { connectionEdit, draftToFlow, processorId, stateId, structureKey, withCheck } from "./graph";
import { nodeTypes } from "./nodes";

const VIEW_KEYS = ["measured", "selected", "dragging", "width", "height"];

function merge(previous, fresh) {
  const old = new Map(previous.map((item) => [item.id, item]));
  return fresh.map((item) => {
    const before = old.get(item.id);
    if (!before) return item;
    const kept = { ...item };
    for (const key of VIEW_KEYS) if (before[key] !== undefined) kept[key] = before[key];
    if (before.dragging) kept.position = before.position;
    return kept;
  });
}

function withoutRemovals(changes) {
  for (const change of changes.getByType("remove")) changes.remove(change);
  return changes;
}

const MINIMAP_COLOURS = {
  sensor: "var(--sensor)",
  sensor_var: "var(--sensor)",
  activation: "var(--activation)",
  target: "var(--target)",
  actuator: "var(--actuator)",
};

export default function GraphView({ draft, platform, check, allSensors, selection, onSelect, onEdit, onDelete, onMoved }) {
  // Typing code changes the draft but not the drawing: the graph is placed again only when the
  // structure, the layout or the schedule changes, and only decorated when the diagnostics do.
  const structure = structureKey(draft);
  const order = JSON.stringify((check?.schedule || []).map((entry) => entry.processor));
  const latest = useRef(draft);
  latest.current = draft;
  const placed = useMemo(
    () => draftToFlow(latest.current, platform, JSON.parse(order), { allSensors }),
    [structure, order, platform, allSensors],
  );
  const current = selection ? (selection.type === "processor" ? processorId : stateId)(selection.name) : null;
  const flow = useMemo(
    () => ({ nodes: withCheck(placed.nodes, check, current), edges: placed.edges }),
    [placed, check, current],
  );
  const [nodes, setNodes] = useState(flow.nodes);
  const [edges, setEdges] = useState(flow.edges);
  useEffect(() => {
    setNodes((previous) => merge(previous, flow.nodes));
    setEdges((previous) => merge(previous, flow.edges));
  }, [flow]);

  const classes = useMemo(() => new Map(flow.nodes.filter((n) => n.type === "state").map((n) => [n.data.name, n.data.cls])), [flow]);
  // React Flow 13 hands over a changeset. Removals go through the draft (onDelete), and the next
  // drawing leaves the removed items out.
  const onNodesChange = useCallback((changes) => setNodes((nds) => withoutRemovals(changes).applyTo(nds)), []);
  const onEdgesChange = useCallback((changes) => setEdges((eds) => withoutRemovals(changes).applyTo(eds)), []);
  const isValidConnection = useCallback((connection) => connectionEdit(connection, classes) !== null, [classes]);
  const onConnect = useCallback((connection) => {
    const edit = connectionEdit(connection, classes);
    if (edit) onEdit(edit);
  }, [classes, onEdit]);
  // The first drag keeps the whole drawing: every node without a stored place gets the one it is
  // shown at, so that placing one node by hand does not move the others (layout.js would place
  // them around it anew).
  const shown = useRef(nodes);
  shown.current = nodes;
  const onNodeDragStop = useCallback((_event, _node, dragged) => {
    const stored = layoutOf(latest.current);
    const positions = {};
    for (const n of shown.current) if (!(n.data.name in stored)) positions[n.data.name] = [n.position.x, n.position.y];
    for (const n of dragged) positions[n.data.name] = [n.position.x, n.position.y];
    onMoved(positions);
  }, [onMoved]);

  return (
    <div className="dd-graph" data-testid="graph">
      <ReactFlow
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        onNodesChange={onNodesChange}
        onEdgesChange={onEdgesChange}
        onConnect={onConnect}
        isValidConnection={isValidConnection}
        onDelete={onDelete}
        onNodeDragStop={onNodeDragStop}
        onNodeClick={(_event, node) => onSelect({ type: node.type, name: node.data.name })}
        onPaneClick={() => onSelect(null)}
        deleteKeyCode={["Backspace", "Delete"]}
        fitView
        minZoom={0.1}
      >
        <Background gap={20} />
        <Controls />
        <MiniMap pannable zoomable nodeColor={(n) => (n.type === "processor" ? "#90a4ae" : MINIMAP_COLOURS[n.data.cls] || "#bbb")} />
      </ReactFlow>
    </div>
  );
}
