// The hypergraph in React Flow. The draft decides what is drawn; React Flow keeps what only the
// view knows (measured sizes, selection, a node being dragged), merged into each new drawing.
import {
  Background,
  Controls,
  MiniMap,
  ReactFlow,
  type EdgeChangeset,
  type IsValidConnection,
  type NodeChangeset,
  type OnConnect,
  type OnDelete,
  type OnNodeDrag,
  type ReactFlowInstance,
} from "@xyflow/react";
import "@xyflow/react/style.css";
import { useCallback, useEffect, useImperativeHandle, useMemo, useRef, useState, type Ref } from "react";
import { layoutOf, type ModelDocument, type PlatformDocument } from "./document";
import type { Point } from "./edits";
import {
  connectionEdit,
  draftToFlow,
  processorId,
  stateId,
  structureKey,
  withCheck,
  type CheckAnswer,
  type ConnectionEdit,
  type EditorEdge,
  type EditorNode,
} from "./graph";
import { nodeTypes } from "./nodes";
import styles from "./GraphView.module.css";

/** A processor or a state picked for the side panel. */
export interface Selection {
  type: "processor" | "state";
  name: string;
}

/** What the editor asks of the view: the nodes selected, selecting all or the nodes of names that
 * the next drawing shows (pasted ones), and the middle of the visible area in flow coordinates. */
export interface GraphControl {
  selected: () => EditorNode[];
  selectAll: () => void;
  selectNext: (names: string[]) => void;
  visibleCentre: () => Point;
}

/** What the view keeps of an item across drawings. */
const VIEW_KEYS = ["measured", "selected", "dragging", "width", "height"] as const;

function merge<T extends EditorNode | EditorEdge>(previous: T[], fresh: T[]): T[] {
  const old = new Map(previous.map((item) => [item.id, item]));
  return fresh.map((item) => {
    const before = old.get(item.id);
    if (!before) return item;
    const kept: Record<string, unknown> = { ...item };
    const was: Record<string, unknown> = before;
    for (const key of VIEW_KEYS) if (was[key] !== undefined) kept[key] = was[key];
    if (was.dragging) kept.position = was.position;
    return kept as T; // the same item, with the view's keys of the one shown before
  });
}

// The minimap draws each node in its class's or kind's token, so that it follows the theme.
const MINIMAP_COLOURS: Record<string, string | undefined> = {
  sensor: "var(--class-sensor)",
  sensor_var: "var(--class-sensor)",
  activation: "var(--class-activation)",
  target: "var(--class-target)",
  actuator: "var(--class-actuator)",
};
const minimapColour = (n: EditorNode) =>
  n.type === "processor" ? "var(--muted)" : (MINIMAP_COLOURS[n.data.cls] ?? "var(--line-strong)");

/** Drives are drawn dashed, reads from the team mates dotted. */
function edgeClass(e: EditorEdge): string | undefined {
  if (e.data?.kind === "drive") return styles.edgeDrive;
  if (e.data?.kind === "read" && e.data.entry.startsWith("mates.")) return styles.edgeMates;
  return undefined;
}

interface Props {
  draft: ModelDocument;
  platform: PlatformDocument | null;
  check: CheckAnswer | null;
  allSensors: boolean;
  selection: Selection | null;
  onSelect: (selection: Selection | null) => void;
  onEdit: (edit: ConnectionEdit) => void;
  onDelete: (removed: { nodes: EditorNode[]; edges: EditorEdge[] }) => void;
  onMoved: (positions: Record<string, Point>) => void;
  ref?: Ref<GraphControl>;
}

export default function GraphView({
  draft,
  platform,
  check,
  allSensors,
  selection,
  onSelect,
  onEdit,
  onDelete,
  onMoved,
  ref,
}: Props) {
  // Typing code changes the draft but not the drawing: the graph is placed again only when the
  // structure, the layout or the schedule changes, and only decorated when the diagnostics do.
  const structure = structureKey(draft);
  const order = JSON.stringify((check?.schedule ?? []).map((entry) => entry.processor));
  const latest = useRef(draft);
  useEffect(() => {
    latest.current = draft;
  });
  const placed = useMemo(() => {
    const drawn = draftToFlow(draft, platform, JSON.parse(order) as string[], { allSensors });
    return { nodes: drawn.nodes, edges: drawn.edges.map((e) => ({ ...e, className: edgeClass(e) })) };
    // Drawn again only when `structure` says so (see above), not on every keystroke of code.
    // eslint-disable-next-line react-hooks/exhaustive-deps -- `draft` is read, `structure` decides
  }, [structure, order, platform, allSensors]);
  const current = selection ? (selection.type === "processor" ? processorId : stateId)(selection.name) : null;
  const flow = useMemo(
    () => ({ nodes: withCheck(placed.nodes, check, current), edges: placed.edges }),
    [placed, check, current],
  );
  const [nodes, setNodes] = useState<EditorNode[]>(flow.nodes);
  const [edges, setEdges] = useState<EditorEdge[]>(flow.edges);
  // A new drawing is merged into what React Flow shows as it renders (React's way to adjust state
  // to a changed prop: https://react.dev/learn/you-might-not-need-an-effect).
  const [drawn, setDrawn] = useState(flow);
  const [selectNext, setSelectNext] = useState<Set<string> | null>(null);
  if (drawn !== flow) {
    setDrawn(flow);
    setNodes((previous) => {
      const merged = merge(previous, flow.nodes);
      return selectNext ? merged.map((n) => ({ ...n, selected: selectNext.has(n.data.name) })) : merged;
    });
    setEdges((previous) => merge(previous, flow.edges));
    if (selectNext) setSelectNext(null);
  }

  const classes = useMemo(
    () => new Map(flow.nodes.flatMap((n) => (n.type === "state" ? [[n.data.name, n.data.cls] as const] : []))),
    [flow],
  );
  // React Flow 13 hands over a changeset. Removals go through the draft (onDelete), and the next
  // drawing leaves the removed items out.
  const onNodesChange = useCallback((changes: NodeChangeset<EditorNode>) => {
    for (const removal of changes.getByType("remove")) changes.remove(removal);
    setNodes((nds) => changes.applyTo(nds));
  }, []);
  const onEdgesChange = useCallback((changes: EdgeChangeset<EditorEdge>) => {
    for (const removal of changes.getByType("remove")) changes.remove(removal);
    setEdges((eds) => changes.applyTo(eds));
  }, []);
  const isValidConnection = useCallback<IsValidConnection<EditorEdge>>(
    (connection) => connectionEdit(connection, classes) !== null,
    [classes],
  );
  const onConnect = useCallback<OnConnect>(
    (connection) => {
      const edit = connectionEdit(connection, classes);
      if (edit) onEdit(edit);
    },
    [classes, onEdit],
  );
  const onDeleted = useCallback<OnDelete<EditorNode, EditorEdge>>((removed) => {
    onDelete(removed);
  }, [onDelete]);
  // The first drag keeps the whole drawing: every node without a stored place gets the one it is
  // shown at, so that placing one node by hand does not move the others (layout.ts would place
  // them around it anew).
  const shown = useRef(nodes);
  useEffect(() => {
    shown.current = nodes;
  });
  const onNodeDragStop = useCallback<OnNodeDrag<EditorNode>>(
    (_event, _node, dragged) => {
      const stored = layoutOf(latest.current);
      const positions: Record<string, Point> = {};
      for (const n of shown.current) if (!(n.data.name in stored)) positions[n.data.name] = [n.position.x, n.position.y];
      for (const n of dragged) positions[n.data.name] = [n.position.x, n.position.y];
      onMoved(positions);
    },
    [onMoved],
  );

  const instance = useRef<ReactFlowInstance<EditorNode, EditorEdge> | null>(null);
  const box = useRef<HTMLDivElement>(null);
  useImperativeHandle(
    ref,
    () => ({
      selected: () => shown.current.filter((n) => n.selected),
      selectAll: () => {
        setNodes((nds) => nds.map((n) => (n.selected ? n : { ...n, selected: true })));
      },
      selectNext: (names) => {
        setSelectNext(new Set(names));
      },
      visibleCentre: () => {
        const rect = box.current?.getBoundingClientRect();
        const centre = { x: rect ? rect.left + rect.width / 2 : 0, y: rect ? rect.top + rect.height / 2 : 0 };
        const at = instance.current?.screenToFlowPosition(centre) ?? centre;
        return [at.x, at.y];
      },
    }),
    [],
  );

  return (
    <div className={styles.graph} data-testid="graph" ref={box}>
      <ReactFlow<EditorNode, EditorEdge>
        nodes={nodes}
        edges={edges}
        nodeTypes={nodeTypes}
        onNodesChange={onNodesChange}
        onEdgesChange={onEdgesChange}
        onConnect={onConnect}
        isValidConnection={isValidConnection}
        onDelete={onDeleted}
        onNodeDragStop={onNodeDragStop}
        onInit={(flowInstance) => {
          instance.current = flowInstance;
        }}
        multiSelectionKeyCode={["Shift", "Control", "Meta"]}
        onNodeClick={(_event, node) => {
          onSelect({ type: node.type, name: node.data.name });
        }}
        onPaneClick={() => {
          onSelect(null);
        }}
        deleteKeyCode={["Backspace", "Delete"]}
        fitView
        minZoom={0.1}
      >
        <Background gap={20} />
        <Controls />
        <MiniMap<EditorNode> pannable zoomable nodeColor={minimapColour} />
      </ReactFlow>
    </div>
  );
}
