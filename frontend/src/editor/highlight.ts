// What selecting a node lights up: its reads and writes (the edges that touch it) and the nodes at
// their other ends; the rest of the drawing is dimmed.

/** An edge as highlighting needs it. */
export interface Touching {
  id: string;
  source: string;
  target: string;
}

/** The lit part of the drawing: node ids and edge ids. */
export interface Lit {
  nodes: Set<string>;
  edges: Set<string>;
}

/** The edges touching node `id` and the nodes at their ends (`id` among them); null for no node. */
export function litBy(id: string | null, edges: Touching[]): Lit | null {
  if (id === null) return null;
  const lit: Lit = { nodes: new Set([id]), edges: new Set() };
  for (const e of edges) {
    if (e.source !== id && e.target !== id) continue;
    lit.edges.add(e.id);
    lit.nodes.add(e.source);
    lit.nodes.add(e.target);
  }
  return lit;
}
