// The hypergraph in React Flow. The draft decides what is drawn; React Flow keeps what only the
// view knows (measured sizes, selection, a node being dragged), merged into each new drawing.
// It opens at a zoom where names are readable, lays the drawing out on demand (pinned nodes
// stay), and lights up the reads and writes of the selected node.
import {
  Background,
  Controls,
  MiniMap,
  Panel,
  ReactFlow,
  type EdgeChangeset,
  type IsValidConnection,
  type NodeChangeset,
  type OnConnect,
  type OnDelete,
  type OnMove,
  type OnNodeDrag,
  type ReactFlowInstance,
  type Rect,
} from "@xyflow/react";
import "@xyflow/react/style.css";
import { useCallback, useEffect, useImperativeHandle, useMemo, useRef, useState, type Ref } from "react";
import { autoLayout } from "./autolayout";
import { layoutOf, type Mapping, type ModelDocument, type PlatformDocument } from "./document";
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
import { litBy, type Lit } from "./highlight";
import Legend from "./Legend";
import { nodeTypes, PinToggle } from "./nodes";
import { boundsOf, openingViewport, visibleRect } from "./viewport";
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

/** A drawing: its nodes and edges, and the draft's layout it was placed with. */
interface Drawing {
  nodes: EditorNode[];
  edges: EditorEdge[];
  layout: Mapping;
}

/** Where a drawing showed the nodes that had no stored place, as layout entries. */
function shownPlaces(drawing: Drawing): Mapping {
  const places: Mapping = {};
  for (const n of drawing.nodes) if (!(n.data.name in drawing.layout)) places[n.data.name] = [n.position.x, n.position.y];
  return places;
}

/** The nodes lit up and dimmed as `lit` says (every one as it is when nothing is selected). */
function withLight<T extends EditorNode | EditorEdge>(items: T[], lit: Set<string> | undefined, base: (item: T) => string | undefined): T[] {
  return items.map((item) => {
    const className = [base(item), lit?.has(item.id) ? styles.lit : undefined].filter(Boolean).join(" ") || undefined;
    return className === item.className ? item : { ...item, className };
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

/** Drives are drawn dashed, team reads (`mates.NAME`) dashed in the accent colour. */
function edgeClass(e: EditorEdge): string | undefined {
  if (e.data?.kind === "drive") return styles.edgeDrive;
  if (e.data?.kind === "read" && e.data.team) return styles.edgeTeam;
  return undefined;
}
const nodeClass = () => undefined;

const paneOf = (element: HTMLElement | null) => ({ width: element?.clientWidth ?? 0, height: element?.clientHeight ?? 0 });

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

export default function GraphView({ draft, platform, check, allSensors, selection, onSelect, onEdit, onDelete, onMoved, ref }: Props) {
  const pane = useRef<HTMLDivElement>(null);
  const [flowApi, setFlowApi] = useState<ReactFlowInstance<EditorNode, EditorEdge> | null>(null);
  // The visible part of the drawing, where new nodes go; kept as the user pans and zooms.
  const [view, setView] = useState<Rect | null>(null);
  const [pinned, setPinned] = useState<ReadonlySet<string>>(() => new Set());
  const [laying, setLaying] = useState(false);

  // Typing code changes the draft but not the drawing: the graph is placed again only when the
  // structure, the layout or the schedule changes, and only decorated when the diagnostics do.
  const structure = structureKey(draft);
  const order = JSON.stringify((check?.schedule ?? []).map((entry) => entry.processor));
  const latest = useRef(draft);
  useEffect(() => {
    latest.current = draft;
  });
  // The drawing shown last, and where each node without a stored place was first shown: such a
  // node stays there, so that only new nodes are placed (in the visible area), nothing jumps when
  // the user has panned, and undoing a layout puts those nodes back where they were before it.
  const [drawn, setDrawn] = useState<Drawing | null>(null);
  const [firstPlaces, setFirstPlaces] = useState<Mapping>({});
  const placed = useMemo(() => {
    const layout = layoutOf(draft);
    const shown = { ...draft, layout: { ...firstPlaces, ...layout } };
    const drawing = draftToFlow(shown, platform, JSON.parse(order) as string[], { allSensors, view });
    return { nodes: drawing.nodes, edges: drawing.edges, layout };
    // Drawn again only when `structure` says so (see above), not on every keystroke of code, nor
    // when the view moves or the last drawing is kept (both only place the nodes that are new).
    // eslint-disable-next-line react-hooks/exhaustive-deps -- `draft`, `firstPlaces` and `view` are read, `structure` decides
  }, [structure, order, platform, allSensors]);
  const current = selection ? (selection.type === "processor" ? processorId : stateId)(selection.name) : null;
  const lit: Lit | null = useMemo(() => litBy(current, placed.edges), [current, placed]);
  const flow = useMemo(() => {
    const nodes = withCheck(placed.nodes, check, current).map((n): EditorNode =>
      pinned.has(n.data.name) ? ({ ...n, data: { ...n.data, pinned: true } } as EditorNode) : n,
    );
    return {
      nodes: withLight(nodes, lit?.nodes, nodeClass),
      edges: withLight(placed.edges, lit?.edges, edgeClass),
      layout: placed.layout,
    };
  }, [placed, check, current, pinned, lit]);
  const [nodes, setNodes] = useState<EditorNode[]>(flow.nodes);
  const [edges, setEdges] = useState<EditorEdge[]>(flow.edges);
  // A new drawing is merged into what React Flow shows as it renders (React's way to adjust state
  // to a changed prop: https://react.dev/learn/you-might-not-need-an-effect).
  const [selectNext, setSelectNext] = useState<Set<string> | null>(null);
  if (drawn !== flow) {
    setDrawn(flow);
    setFirstPlaces((before) => ({ ...shownPlaces(flow), ...before }));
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
  // them around it anew). A dragged node is pinned: auto-layout leaves it where the user put it.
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
      setPinned((before) => new Set([...before, ...dragged.map((n) => n.data.name)]));
      onMoved(positions);
    },
    [onMoved],
  );
  const togglePin = useCallback((name: string) => {
    setPinned((before) => {
      const after = new Set(before);
      if (!after.delete(name)) after.add(name);
      return after;
    });
  }, []);

  const openAtReadableZoom = useCallback(
    (api: ReactFlowInstance<EditorNode, EditorEdge>, shownNodes: EditorNode[]) => {
      const size = paneOf(pane.current);
      const { viewport } = openingViewport(boundsOf(shownNodes), size);
      void api.setViewport(viewport);
      setView(visibleRect(viewport, size));
    },
    [],
  );
  const onInit = useCallback(
    (api: ReactFlowInstance<EditorNode, EditorEdge>) => {
      setFlowApi(api);
      openAtReadableZoom(api, shown.current);
    },
    [openAtReadableZoom],
  );
  const onMoveEnd = useCallback<OnMove>((_event, viewport) => {
    setView(visibleRect(viewport, paneOf(pane.current)));
  }, []);
  /** Every node not pinned placed by ELK, as one change of the draft's layout (one undo step). */
  const layOut = useCallback(async () => {
    setLaying(true);
    try {
      const now = shown.current;
      const pins = new Set(now.filter((n) => pinned.has(n.data.name)).map((n) => n.id));
      const places = await autoLayout(now, edges.map((e) => ({ ...e, team: e.data?.kind === "read" && e.data.team })), pins);
      const positions: Record<string, Point> = {};
      const moved = now.map((n) => ({ ...n, position: places[n.id] ?? n.position }));
      for (const n of moved) positions[n.data.name] = [n.position.x, n.position.y];
      onMoved(positions);
      if (flowApi) openAtReadableZoom(flowApi, moved);
    } finally {
      setLaying(false);
    }
  }, [edges, pinned, onMoved, flowApi, openAtReadableZoom]);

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
      visibleCentre: () => (view ? [view.x + view.width / 2, view.y + view.height / 2] : [0, 0]),
    }),
    [view],
  );

  return (
    <div className={`${styles.graph} ${lit ? styles.focusing : ""}`} data-testid="graph" ref={pane}>
      <PinToggle value={togglePin}>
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
          onNodeClick={(_event, node) => {
            onSelect({ type: node.type, name: node.data.name });
          }}
          onPaneClick={() => {
            onSelect(null);
          }}
          onInit={onInit}
          onMoveEnd={onMoveEnd}
          multiSelectionKeyCode={["Shift", "Control", "Meta"]}
          deleteKeyCode={["Backspace", "Delete"]}
          minZoom={0.1}
        >
          <Background gap={20} />
          <Panel position="top-left" className={styles.toolbar} aria-label="graph tools">
            <button
              type="button"
              disabled={laying}
              onClick={() => void layOut()}
              title="Place every node that is not pinned in layers: sensors, filters, higher levels, activations, targets, actuators"
            >
              {laying ? "Laying out…" : "Auto-layout"}
            </button>
            <button type="button" onClick={() => void flowApi?.fitView()} title="Show the whole graph (names may get small)">
              Fit
            </button>
          </Panel>
          <Panel position="bottom-center">
            <Legend />
          </Panel>
          <Controls />
          <MiniMap<EditorNode> pannable zoomable nodeColor={minimapColour} />
        </ReactFlow>
      </PinToggle>
    </div>
  );
}
