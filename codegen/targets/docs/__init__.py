"""The documentation target: what a reviewer reads (paper 3.6), as one self-contained `index.html`
(inline CSS, equations in MathML, the hypergraph in SVG, no script) and as `model.md`.

Everything that comes from the model is escaped: names are checked identifiers, but docs, units
and code are free text.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from jinja2 import Environment, select_autoescape
from markupsafe import Markup

from codegen import __version__, ir
from codegen.ir import Program
from codegen.lang.types import Type
from codegen.model.document import ProcessorKind, StateClass
from codegen.project import with_header
from codegen.targets import GeneratedFile, templates
from codegen.targets.docs import diagram, latex, mathml
from codegen.targets.docs.diagram import Layout
from codegen.targets.protocol.layout import HEADER_SIZE
from codegen.targets.protocol.layout import layout as protocol_layout

__all__ = ["render"]

KIND_TITLES = {
    ProcessorKind.SENSOR_FILTER: "sensor filter",
    ProcessorKind.HIGHER_ACTIVATION: "higher-level activation dynamics",
    ProcessorKind.ELEMENTARY_ACTIVATION: "elementary activation dynamics",
    ProcessorKind.ELEMENTARY_TARGET: "elementary target dynamics",
}
CLASS_TITLES = {
    StateClass.SENSOR_VAR: "Sensor variables",
    StateClass.ACTIVATION: "Activations",
    StateClass.TARGET: "Target variables",
}


def _md(text: object) -> str:
    """Free text for a Markdown table cell or paragraph: HTML-escaped, pipes and newlines tamed."""
    s = "" if text is None else str(text)
    s = s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return s.replace("|", "\\|").replace("\r", " ").replace("\n", " ")


def _fence(code: str) -> str:
    """A backtick fence longer than any run of backticks inside the code."""
    longest, run = 0, 0
    for ch in code:
        run = run + 1 if ch == "`" else 0
        longest = max(longest, run)
    return "`" * max(3, longest + 1)


def _range(r: tuple[float, float] | None) -> str:
    return f"[{r[0]:g}, {r[1]:g}]" if r else ""


def _value(v: object) -> str:
    """A parameter or initial value as the equation language writes it: true, 3, 0.5."""
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, float) else str(v)


def _initial(init: ir.Const | tuple[ir.Const, ...] | None, t: Type | None = None) -> str:
    """The initial value of a state or static: zero (false) when none is given."""
    if init is None:
        return "false" if t is not None and t.base == "bool" else "0"
    if isinstance(init, tuple):
        values = [_value(c.value) for c in init]
        if len(set(values)) == 1:
            return f"{values[0]} (each)"
        return "[" + ", ".join(values[:6]) + (", …]" if len(values) > 6 else "]")
    return _value(init.value)


@dataclass
class ProcessorView:
    processor: ir.Processor
    position: int
    reason: str
    title: str
    equations: Markup
    formulas: list[str]  # the same as Markdown list lines with LaTeX
    euler: list[tuple[str, Markup]] = field(default_factory=list)  # (LaTeX, MathML)


def _context(program: Program, layout: Layout | None) -> dict[str, object]:
    reasons = {e.processor: (i, e.reason) for i, e in enumerate(program.schedule, 1)}
    readers: dict[str, list[str]] = {}
    for p in program.processors:
        for r in p.reads:
            readers.setdefault(r, []).append(p.name)
    for sp in program.superposition:
        for t in sp.terms:
            for name in (t.activation, t.target):
                if "superposition" not in readers.setdefault(name, []):
                    readers[name].append("superposition")
    processors = []
    for p in program.processors:
        position, reason = reasons[p.name]
        view = ProcessorView(
            p,
            position,
            reason,
            KIND_TITLES[p.kind] + (f", level {p.level}" if p.kind is ProcessorKind.HIGHER_ACTIVATION else ""),
            mathml.body(p.body),
            latex.body(p.body),
        )
        view.euler = [
            (latex.euler_step(i), mathml.euler_step(i)) for i in program.integrations if i.processor == p.name
        ]
        processors.append(view)
    proto = protocol_layout(program)
    sp_position, sp_reason = reasons.get("superposition", (len(program.schedule), ""))
    return {
        "program": program,
        "version": __version__,
        "platform": program.platform,
        "sensors": program.states_of(StateClass.SENSOR),
        "actuators": program.states_of(StateClass.ACTUATOR),
        "functions": program.platform.functions,
        "state_classes": [(CLASS_TITLES[c], program.states_of(c)) for c in CLASS_TITLES],
        "statics": program.statics,
        "readers": readers,
        "processors": processors,
        "schedule": list(enumerate(program.schedule, 1)),
        "superposition": [
            (s, mathml.superposition(s), latex.superposition(s)) for s in program.superposition
        ],
        "superposition_position": sp_position,
        "superposition_reason": sp_reason,
        "protocol": proto,
        "protocol_header_size": HEADER_SIZE,
        "svg": diagram.svg(program, layout),
        "kind_titles": KIND_TITLES,
    }


def _environment(autoescape: bool) -> Environment:
    env = templates("codegen.targets.docs", select_autoescape(["html.j2"]) if autoescape else False)
    env.filters["md"] = _md
    env.filters["fence"] = _fence
    env.filters["range"] = _range
    env.filters["value"] = _value
    env.filters["initial"] = _initial
    return env


_html = _environment(autoescape=True)
_markdown = _environment(autoescape=False)


def render(program: Program, layout: Layout | None = None) -> list[GeneratedFile]:
    """`index.html` and `model.md`; `layout` is the model's editor positions (processor -> [x, y])."""
    context = _context(program, layout)
    files = [
        GeneratedFile("index.html", _html.get_template("index.html.j2").render(context)),
        GeneratedFile("model.md", _markdown.get_template("model.md.j2").render(context)),
    ]
    return [GeneratedFile(f.path, with_header(program, f)) for f in files]
