"""The hypergraph of a program as an inline SVG: processors as boxes, states as labelled edges.

Without editor positions the layout is layered: read sensors, then one column per schedule phase
(sensor filters by dependency depth, higher levels highest first, elementary activations, targets),
the superposition and the actuators. With the model's `layout` the editor positions are used for
the processors it names. Edges go from a state's writer to its readers; an edge that runs against
the schedule (a read of a start-of-cycle or previous-cycle value) is dashed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from markupsafe import Markup, escape

from codegen.ir import Program
from codegen.model.document import ProcessorKind

# The editor's positions of the processors it placed: processor -> [x, y].
Layout = Mapping[str, Sequence[float]]

BOX_H = 40
ROW = 84
COL = 230
SENSOR_ROW = 26
MARGIN = 24
COLORS = {
    ProcessorKind.SENSOR_FILTER: "#dbeafe",
    ProcessorKind.HIGHER_ACTIVATION: "#fde68a",
    ProcessorKind.ELEMENTARY_ACTIVATION: "#fecaca",
    ProcessorKind.ELEMENTARY_TARGET: "#bbf7d0",
    "superposition": "#e5e7eb",
}

# Inside the SVG, so that the picture looks the same when it is saved on its own; scoped to it.
STYLE = """
svg.hypergraph text { font: 11px system-ui, sans-serif; fill: #374151; }
svg.hypergraph .box text.name { font-weight: 600; font-size: 12px; fill: #111827; }
svg.hypergraph .box rect { stroke: #6b7280; } svg.hypergraph a:hover rect { stroke: #111827; stroke-width: 2; }
svg.hypergraph .edge path { fill: none; stroke: #9ca3af; stroke-width: 1.2; }
svg.hypergraph .edge.back path { stroke-dasharray: 5 3; stroke: #c084fc; }
svg.hypergraph .edge text { font-size: 10px; fill: #6b7280; }
svg.hypergraph .signal circle { fill: #fff; stroke: #374151; } svg.hypergraph .actuator circle { fill: #374151; }
"""


@dataclass
class Node:
    id: str
    label: str
    kind: str  # a ProcessorKind value, "superposition", "sensor" or "actuator"
    x: float = 0.0
    y: float = 0.0
    w: float = 0.0
    h: float = BOX_H
    order: int = 0  # schedule position; sensors -1, actuators after everything
    note: str = ""

    @property
    def is_signal(self) -> bool:
        return self.kind in ("sensor", "actuator")

    def right(self) -> tuple[float, float]:
        return (self.x + (0 if self.is_signal else self.w), self.y + (0 if self.is_signal else self.h / 2))

    def left(self) -> tuple[float, float]:
        return (self.x, self.y + (0 if self.is_signal else self.h / 2))


@dataclass
class Edge:
    source: str
    target: str
    states: list[str] = field(default_factory=list)


def _box_width(label: str, note: str) -> float:
    return min(max(7.5 * len(label) + 28, 6.2 * len(note) + 16, 110), COL - 20)


def _phase_columns(program: Program) -> dict[str, int]:
    """Column per processor: sensor filters by dependency depth, then each later phase."""
    order = {p.name: i for i, p in enumerate(program.processors)}
    writer = {s.name: s.writer for s in program.states}
    depth: dict[str, int] = {}
    for p in program.processors:
        if p.kind is ProcessorKind.SENSOR_FILTER:
            before = [depth[w] for r in p.reads if (w := writer.get(r)) in depth and order[w] < order[p.name]]
            depth[p.name] = 1 + max(before, default=0)
    column = dict(depth)
    nxt = max(depth.values(), default=0) + 1
    levels = sorted(
        {p.level for p in program.processors if p.kind is ProcessorKind.HIGHER_ACTIVATION}, reverse=True
    )
    level_col = {lv: nxt + i for i, lv in enumerate(levels)}
    nxt += len(levels)
    for p in program.processors:
        if p.kind is ProcessorKind.HIGHER_ACTIVATION:
            column[p.name] = level_col[p.level]
        elif p.kind is ProcessorKind.ELEMENTARY_ACTIVATION:
            column[p.name] = nxt
        elif p.kind is ProcessorKind.ELEMENTARY_TARGET:
            column[p.name] = nxt + 1
    column["superposition"] = nxt + 2
    return column


def build(program: Program, layout: Layout | None = None) -> tuple[dict[str, Node], list[Edge]]:
    """The nodes with positions and the edges (grouped per writer/reader pair)."""
    layout = layout or {}
    nodes: dict[str, Node] = {}
    for i, p in enumerate(program.processors):
        level = f", level {p.level}" if p.kind is ProcessorKind.HIGHER_ACTIVATION else ""
        note = f"{p.kind}{level}"
        nodes[p.name] = Node(p.name, p.name, str(p.kind), w=_box_width(p.name, note), order=i, note=note)
    nodes["superposition"] = Node(
        "superposition", "superposition", "superposition", w=_box_width("superposition", ""),
        order=len(program.processors), note="u = Σ a_i u_i",
    )  # fmt: skip

    edges: dict[tuple[str, str], Edge] = {}

    def connect(source: str, target: str, state: str) -> None:
        states = edges.setdefault((source, target), Edge(source, target)).states
        if state not in states:
            states.append(state)

    states = {s.name: s for s in program.states}
    for p in program.processors:
        for r in p.reads:
            name = r.removeprefix("mates.")
            s = states.get(name)
            if s is None or r.startswith("mates."):
                continue  # mates' values arrive over the team protocol, not along an edge
            if s.writer is None:
                nodes.setdefault(f"sensor:{name}", Node(f"sensor:{name}", name, "sensor", order=-1))
                connect(f"sensor:{name}", p.name, name)
            elif s.writer == "superposition":
                nodes.setdefault(f"actuator:{name}", Node(f"actuator:{name}", name, "actuator"))
                connect(f"actuator:{name}", p.name, name)
            else:
                connect(s.writer, p.name, name)
    for sp in program.superposition:
        for t in sp.terms:
            for name in (t.activation, t.target):
                if writer := states[name].writer:
                    connect(writer, "superposition", name)
        nodes.setdefault(f"actuator:{sp.actuator}", Node(f"actuator:{sp.actuator}", sp.actuator, "actuator"))
        connect("superposition", f"actuator:{sp.actuator}", sp.actuator)
    for n in nodes.values():
        if n.kind == "actuator":
            n.order = len(program.processors) + 1
    _place(program, nodes, layout)
    return nodes, [edges[k] for k in sorted(edges, key=lambda k: (nodes[k[0]].order, nodes[k[1]].order, k))]


def _place(program: Program, nodes: dict[str, Node], layout: Layout) -> None:
    column = _phase_columns(program)
    rows: dict[int, int] = {}
    boxes = [n for n in nodes.values() if not n.is_signal]
    for n in sorted(boxes, key=lambda n: n.order):
        c = column[n.id]
        n.x, n.y = c * COL, MARGIN + rows.get(c, 0) * ROW
        rows[c] = rows.get(c, 0) + 1
    tallest = max(rows.values())
    for n in boxes:  # each column centred against the tallest
        n.y += (tallest - rows[column[n.id]]) * ROW / 2
    placed = [n for n in boxes if n.id in layout]
    for n in placed:
        n.x, n.y = float(layout[n.id][0]), float(layout[n.id][1])
    if placed and len(placed) < len(boxes):
        # Processors the editor never placed go in a band below the placed ones, by phase.
        below = max(n.y for n in placed) + 2 * ROW
        for n in boxes:
            if n.id not in layout:
                n.y += below
    if placed and "superposition" not in layout:
        sp = nodes["superposition"]
        sp.x = max(n.x + n.w for n in boxes if n is not sp) + 60
        sp.y = sum(n.y for n in placed) / len(placed)
    sensors = sorted((n for n in nodes.values() if n.kind == "sensor"), key=lambda n: n.label)
    actuators = [n for n in nodes.values() if n.kind == "actuator"]
    left = min(n.x for n in boxes) - 90
    top = min(n.y for n in boxes)
    middle = (top + max(n.y + n.h for n in boxes)) / 2
    for i, n in enumerate(sensors):
        n.x, n.y = left, max(top, middle - len(sensors) * SENSOR_ROW / 2) + 10 + i * SENSOR_ROW
    sp = nodes["superposition"]
    for i, n in enumerate(actuators):
        n.x, n.y = sp.x + sp.w + 70, sp.y + BOX_H / 2 + (i - (len(actuators) - 1) / 2) * SENSOR_ROW
    # Shift everything into view: labels of sensors stand left of their dots.
    min_x = min(n.x for n in nodes.values()) - (140 if sensors else 0)
    min_y = min(n.y for n in nodes.values())
    for n in nodes.values():
        n.x += MARGIN - min_x
        n.y += MARGIN + 20 - min_y


def _curve(a: tuple[float, float], b: tuple[float, float], back: bool) -> tuple[str, tuple[float, float]]:
    (x1, y1), (x2, y2) = a, b
    if back:  # against the schedule: loop out to the right and come back from the left, below
        dx = 60.0
        c1, c2 = (x1 + dx, y1 + ROW), (x2 - dx, y2 + ROW)
    else:
        dx = max((x2 - x1) / 2, 30.0)
        c1, c2 = (x1 + dx, y1), (x2 - dx, y2)
    mid = (
        0.125 * x1 + 0.375 * c1[0] + 0.375 * c2[0] + 0.125 * x2,
        0.125 * y1 + 0.375 * c1[1] + 0.375 * c2[1] + 0.125 * y2,
    )
    d = f"M{x1:.1f},{y1:.1f} C{c1[0]:.1f},{c1[1]:.1f} {c2[0]:.1f},{c2[1]:.1f} {x2:.1f},{y2:.1f}"
    return d, mid


def _vertical(a: Node, b: Node) -> tuple[str, tuple[float, float]]:
    """Between boxes stacked in one column: from the bottom (or top) of one to the other."""
    down = b.y > a.y
    x1, y1 = a.x + a.w / 2, a.y + (a.h if down else 0)
    x2, y2 = b.x + b.w / 2, b.y + (0 if down else b.h)
    dy = (y2 - y1) / 2
    d = f"M{x1:.1f},{y1:.1f} C{x1:.1f},{y1 + dy:.1f} {x2:.1f},{y2 - dy:.1f} {x2:.1f},{y2:.1f}"
    return d, ((x1 + x2) / 2 + 4, (y1 + y2) / 2)


def svg(program: Program, layout: Layout | None = None) -> Markup:
    """The inline SVG of the hypergraph; boxes link to the processors' sections (#p-NAME).

    Built from plain strings (Markup.format is slow at 1,000 processors): every name goes
    through `escape`, every coordinate is a formatted number.
    """
    nodes, edges = build(program, layout)
    width = max(n.x + (n.w if not n.is_signal else 90) for n in nodes.values()) + MARGIN
    height = max(n.y + (n.h if not n.is_signal else 10) for n in nodes.values()) + MARGIN + ROW
    out = [
        '<svg xmlns="http://www.w3.org/2000/svg" class="hypergraph" role="img" '
        f'viewBox="0 0 {width:.0f} {height:.0f}" width="{width:.0f}" height="{height:.0f}">',
        f"<title>Hypergraph of model {escape(program.name)}</title>",
        f"<style>{STYLE}</style>",
        '<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" '
        'markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#555"/>'
        "</marker></defs>",
    ]
    for e in edges:
        a, b = nodes[e.source], nodes[e.target]
        # Against the schedule: a start-of-cycle value, or an actuator's value of the last cycle.
        back = (not a.is_signal and not b.is_signal and b.order <= a.order) or a.kind == "actuator"
        if not back and not (a.is_signal or b.is_signal) and b.x < a.x + a.w and a.x < b.x + b.w:
            d, (mx, my) = _vertical(a, b)
        else:
            d, (mx, my) = _curve(a.right(), b.left(), back)
        label = ", ".join(e.states[:3]) + (f", +{len(e.states) - 3}" if len(e.states) > 3 else "")
        out.append(
            f'<g class="edge{" back" if back else ""}"><title>{escape(a.label)} → {escape(b.label)}: '
            f'{escape(", ".join(e.states))}</title><path d="{d}" marker-end="url(#arrow)"/>'
            f'<text x="{mx:.1f}" y="{my - 3:.1f}">{escape(label)}</text></g>'
        )
    for n in sorted(nodes.values(), key=lambda n: (n.order, n.id)):
        label = escape(n.label)
        if n.is_signal:
            anchor, dx = ("end", -9) if n.kind == "sensor" else ("start", 9)
            out.append(
                f'<g class="signal {n.kind}"><title>{n.kind} {label}</title>'
                f'<circle cx="{n.x:.1f}" cy="{n.y:.1f}" r="5"/>'
                f'<text x="{n.x + dx:.1f}" y="{n.y + 4:.1f}" text-anchor="{anchor}">{label}</text></g>'
            )
            continue
        href = "#superposition" if n.kind == "superposition" else f"#p-{escape(n.id)}"
        cx, note = n.x + n.w / 2, escape(n.note)
        out.append(
            f'<a href="{href}"><g class="box" data-processor="{escape(n.id)}"><title>{label}: {note}</title>'
            f'<rect x="{n.x:.1f}" y="{n.y:.1f}" width="{n.w:.1f}" height="{n.h:.1f}" rx="6" '
            f'fill="{COLORS.get(n.kind, "#fff")}"/>'
            f'<text x="{cx:.1f}" y="{n.y + 17:.1f}" text-anchor="middle" class="name">{label}</text>'
            f'<text x="{cx:.1f}" y="{n.y + 32:.1f}" text-anchor="middle" class="kind">{note}</text></g></a>'
        )
    out.append("</svg>")
    return Markup("\n".join(out))
