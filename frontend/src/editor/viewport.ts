// The zoom the graph opens at: names must stay readable (at least 12 px on screen), so the whole
// drawing is fitted only when that zoom keeps them so; otherwise it opens at the readable zoom on
// its top-left corner (where the sensors are) and the user pans, or asks for "Fit".
import type { Rect, Viewport, XYPosition } from "@xyflow/react";
import { SIZE } from "./layout";

/** The size node names are drawn at (--text-sm), and the least size they may have on screen. */
export const NAME_PX = 12;
export const READABLE_PX = 12;
/** The least zoom at which names are readable. */
export const READABLE_ZOOM = READABLE_PX / NAME_PX;
const MAX_FIT_ZOOM = 1.5; // a small model is not blown up beyond this
const PADDING = 24; // px of screen around the drawing
const TOOLBAR = 56; // px at the pane's top that the graph's toolbar covers

/** What the opening view needs of a node: where it is, its type, its measured size if known. */
export interface Boxed {
  type?: string;
  position: XYPosition;
  measured?: { width?: number; height?: number };
}

/** The box around all `nodes` (their measured size, else the size layout.ts assumes). */
export function boundsOf(nodes: Boxed[]): Rect {
  if (!nodes.length) return { x: 0, y: 0, width: 0, height: 0 };
  let [left, top, right, bottom] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const n of nodes) {
    const size = SIZE[n.type === "processor" ? "processor" : "state"];
    left = Math.min(left, n.position.x);
    top = Math.min(top, n.position.y);
    right = Math.max(right, n.position.x + (n.measured?.width ?? size.w));
    bottom = Math.max(bottom, n.position.y + (n.measured?.height ?? size.h));
  }
  return { x: left, y: top, width: right - left, height: bottom - top };
}

/**
 * The viewport to open a drawing of `bounds` in a pane of `pane` px: the whole drawing, centred,
 * when it fits at a readable zoom (`fits`), else the readable zoom on its top-left corner (below
 * the toolbar).
 */
export function openingViewport(bounds: Rect, pane: { width: number; height: number }): { viewport: Viewport; fits: boolean } {
  const room = { width: Math.max(1, pane.width - 2 * PADDING), height: Math.max(1, pane.height - 2 * PADDING) };
  const fit = Math.min(room.width / Math.max(1, bounds.width), room.height / Math.max(1, bounds.height), MAX_FIT_ZOOM);
  if (fit >= READABLE_ZOOM) {
    const x = (pane.width - bounds.width * fit) / 2 - bounds.x * fit;
    const y = (pane.height - bounds.height * fit) / 2 - bounds.y * fit;
    return { viewport: { x, y, zoom: fit }, fits: true };
  }
  const zoom = READABLE_ZOOM;
  return { viewport: { x: PADDING - bounds.x * zoom, y: TOOLBAR - bounds.y * zoom, zoom }, fits: false };
}

/** The part of the drawing a pane of `pane` px shows at `viewport`, in the drawing's coordinates. */
export function visibleRect(viewport: Viewport, pane: { width: number; height: number }): Rect {
  return {
    x: -viewport.x / viewport.zoom,
    y: -viewport.y / viewport.zoom,
    width: pane.width / viewport.zoom,
    height: pane.height / viewport.zoom,
  };
}
