"""The documentation target: every processor and state, equations as MathML, the hypergraph as SVG, escaped text."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from codegen import ir
from codegen.check import check_document
from codegen.lang.types import BOOL, FLOAT, INT
from codegen.targets.docs import diagram, latex, mathml, render
from codegen.targets.protocol import layout as protocol_layout
from tests.codegen.random_models import models as random_models

REPO = Path(__file__).resolve().parents[3]
MATHML = "{http://www.w3.org/1998/Math/MathML}"

# Every statement and most expression kinds of the language, in one sensor filter.
EVERYTHING = """
dd: 1
name: everything
platform: gmd-robot
parameters: {K: 2, LIM: 3.5, FLAG: true}
states:
  - {name: dist, class: sensor_var, public: true}
  - {name: near, class: sensor_var, type: int}
  - {name: far, class: sensor_var}
  - {name: first, class: sensor_var}
  - {name: acc, class: sensor_var, type: "float[3]"}
  - {name: any_close, class: sensor_var, type: bool}
processors:
  - name: team
    kind: sensor_filter
    reads: [ball_dist, mates.dist, ir]
    writes: [dist, near, far, first, acc, any_close]
    code: |
      static float x = 0.0;
      dist = ball_dist;
      near = count(mates.dist) / K % 3;
      far = max(mates.dist) + pow(ir[0], 2.0) - exp(-ir[1]) + floor(ir[2]) * ceil(ir[3]);
      first = mates.dist[0] - (ir[1] - ir[2]) / (1.0 + ir[3]);
      any_close = near >= 1 && !(far != 0.0) || FLAG;
      for (int i = 0; i < 3; i++) {
        if (i == 1) { continue; }
        acc[i] = i * LIM;
      }
      int n = 0;
      while (n < 5) bound (10) { n += 1; if (n > 3) { break; } }
      x' = -x + sqrt(abs(first)) + PI * CYCLE + float(TEAM_SIZE) + sin(E) + min(INF, 1.0e300);
"""

HOSTILE = """
dd: 1
name: hostile
doc: "<script>alert('model')</script> & more"
platform:
  dd_platform: 1
  name: evil-bot
  doc: "<iframe src=x></iframe>"
  sensors:
    - {name: s, doc: "<img src=x onerror=alert(1)>", unit: "<b>m</b>"}
  actuators:
    - {name: u, doc: "</td></tr><script>alert(2)</script>"}
parameters: {G: 1.0}
states:
  - {name: y, class: sensor_var, unit: "<i>x</i>|y", doc: "</math><script>alert(3)</script> | a cell"}
processors:
  - name: f
    kind: sensor_filter
    doc: "</pre><script>alert(4)</script>"
    reads: [s]
    writes: [y]
    code: |
      // </code></pre><script>alert(5)</script> ``` and ````
      y = s * G; /* <!-- --> */
"""


def program_of(text_or_doc):
    doc = yaml.safe_load(text_or_doc) if isinstance(text_or_doc, str) else text_or_doc
    result = check_document(doc, base_dir=REPO / "examples")
    assert result.ok, [str(d) for d in result.diagnostics]
    return result.program


def goalkeeper_doc() -> dict:
    return yaml.safe_load((REPO / "examples" / "goalkeeper.yaml").read_text())


@pytest.fixture(scope="module")
def goalkeeper():
    doc = goalkeeper_doc()
    program = program_of(doc)
    files = {f.path: f.content for f in render(program, layout=doc["layout"])}
    assert set(files) == {"index.html", "model.md"}
    return program, files["index.html"], files["model.md"]


def section(html: str, anchor: str) -> str:
    start = html.index(f'id="{anchor}"')
    end = html.find("</article>", start)
    return html[start : end if end > 0 else len(html)]


def maths(html: str) -> list[ET.Element]:
    """Every <math> element, parsed as XML (so each is well-formed MathML)."""
    return [ET.fromstring(m) for m in re.findall(r"<math .*?</math>", html, re.S)]


def text_of(markup: str) -> str:
    return re.sub(r"\s+", "", re.sub(r"<[^>]+>", "", markup)).replace("&#x2061;", "")


# --- contents -------------------------------------------------------------------------------


@pytest.fixture(scope="module", params=["goalkeeper", "field_player"])
def example(request):
    doc = yaml.safe_load((REPO / "examples" / f"{request.param}.yaml").read_text())
    program = program_of(doc)
    files = {f.path: f.content for f in render(program, layout=doc.get("layout"))}
    return program, files["index.html"], files["model.md"]


def test_every_processor_state_and_schedule_entry_is_documented(example):
    program, html, md = example
    for p in program.processors:
        assert f'id="p-{p.name}"' in html
        assert f". {p.name}\n" in md
    for s in program.states:
        assert f'id="s-{s.name}"' in html, s.name
        assert f"`{s.name}`" in md, s.name
    for static in program.statics:
        assert static.qualified in html and static.qualified in md
    for e in program.schedule:
        assert e.reason in html and e.reason in md
    for f in program.platform.functions:
        assert f"{f.name}(float" in html and f.cpp in html
    assert "Revision <code>" + program.revision in html and program.revision in md


def test_processor_sections_name_kind_level_behavior_reads_and_writes(goalkeeper):
    _, html, _ = goalkeeper
    goalie = section(html, "p-goalie")
    assert "higher-level activation dynamics, level 1" in goalie
    assert 'href="#s-corner_ahead"' in goalie and 'href="#s-f_keep"' in goalie
    assert "<code>int mode</code>" in goalie
    keep = section(html, "p-keep_goal")
    assert "elementary target dynamics" in keep and "behavior <code>keep_goal</code>" in keep
    assert "sinc(phi)" in keep  # the code, escaped in a <pre>


def test_equations_are_well_formed_mathml_with_dots_fractions_and_radicals(goalkeeper):
    _, html, _ = goalkeeper
    assert len(maths(html)) > 30
    act = section(html, "p-keep_goal_act")
    (eq, euler) = maths(act)
    # a_keep' = (-a_keep + f_keep) / GAMMA: a dotted a with subscript keep, equal to a fraction.
    dotted = eq.find(f".//{MATHML}msub/{MATHML}mover")
    assert dotted is not None and dotted.get("accent") == "true"
    assert dotted[0].text == "a" and dotted[1].text == "˙"
    assert eq.find(f".//{MATHML}mfrac") is not None
    assert text_of(ET.tostring(eq, encoding="unicode")).endswith("=−akeep+fkeepGAMMA")
    # the lowered difference equation: a ← a + Δt ⋅ ȧ
    assert "←" in ET.tostring(euler, encoding="unicode")
    home = section(html, "p-odometry_home")
    assert "<msqrt>" in home
    goal_line = section(html, "p-goal_line")
    assert "<msub><mi>ir</mi><mrow><mn>6</mn></mrow></msub>" in goal_line  # ir[6] as a subscript
    assert "<mi>φ</mi>" in goal_line  # phi as the Greek letter
    assert "<mtable" in section(html, "p-goalie")  # the ternaries as piecewise braces
    assert "<mo>|</mo>" in section(html, "p-position")  # abs as bars
    sp = html[html.index('id="superposition"') :]
    assert "clamp" in sp and "<mi>u</mi><mo>=</mo>" in sp


def test_every_statement_and_expression_kind_renders():
    program = program_of(EVERYTHING)
    html = render(program)[0].content
    team = section(html, "p-team")
    for element in maths(team):
        assert element.tag == f"{MATHML}math"
    words = re.sub(r"<[^>]+>", " ", team)
    for kw in ("for", "while", "break", "continue", "if", "3 iterations", "at most 10 iterations"):
        assert kw in words
    assert "trunc" in team  # int division truncates toward zero
    assert "<mi>mates</mi><mo>.</mo>" in team and "<mo>⌊</mo>" in team and "<mo>⌈</mo>" in team
    assert "<msup>" in team and "<mi>π</mi>" in team and "<mi>∞</mi>" in team
    md = render(program)[1].content
    assert r"- $`x \leftarrow x + \Delta t \cdot \dot{x}`$" in md
    assert (
        r"- (3) $`\mathit{near} = \operatorname{trunc}\left(\frac{\left|\mathrm{mates}.\mathit{dist}\right|}{K}\right) \bmod 3`$"
        in md
    )
    assert "- (7) for $`i = 0;" in md and "  - (8) if $`i = 1`$:" in md and "    - (8) continue" in md


def _a(name: str) -> ir.Ref:
    return ir.Ref(FLOAT, ir.RefKind.STATE, name)


@pytest.mark.parametrize(
    ("expr", "text"),
    [
        (ir.Binary(FLOAT, "sub", _a("a"), ir.Binary(FLOAT, "sub", _a("b"), _a("c"))), "a−(b−c)"),
        (ir.Binary(FLOAT, "sub", ir.Binary(FLOAT, "sub", _a("a"), _a("b")), _a("c")), "a−b−c"),
        (ir.Binary(FLOAT, "add", _a("a"), ir.Binary(FLOAT, "add", _a("b"), _a("c"))), "a+b+c"),
        (ir.Binary(FLOAT, "mul", ir.Binary(FLOAT, "add", _a("a"), _a("b")), _a("c")), "(a+b)⋅c"),
        (ir.Unary(FLOAT, "neg", ir.Binary(FLOAT, "add", _a("a"), _a("b"))), "−(a+b)"),
        (ir.Binary(FLOAT, "mul", _a("a"), ir.Const(FLOAT, -2.5)), "a⋅(−2.5)"),
        (
            ir.Binary(INT, "div", ir.Ref(INT, ir.RefKind.LOCAL, "n"), ir.Const(INT, 2)),
            "trunc(n2)",
        ),
        (ir.Call(FLOAT, "atan2", (_a("y"), _a("x"))), "atan2(y,x)"),
        (ir.Call(FLOAT, "abs", (_a("theta"),)), "|θ|"),
        (ir.Const(FLOAT, 1.0), "1"),
        (ir.Const(FLOAT, 0.1), "0.1"),
    ],
)
def test_mathml_precedence_and_notation(expr, text):
    markup, _ = mathml.expr(expr)
    ET.fromstring(str(mathml.math(markup)))
    assert text_of(markup) == text


def test_identifiers_split_into_subscripts_only_where_that_reads_well():
    assert text_of(mathml.identifier("a_keep")) == "akeep" and "<msub>" in mathml.identifier("a_keep")
    assert mathml.identifier("home_dist") == "<mi>home_dist</mi>"
    assert mathml.identifier("phi") == "<mi>φ</mi>"
    assert "<mover" in mathml.identifier("x", dot=True)
    assert "′" in mathml.identifier("mode", dot=True)  # a multi-letter name gets a prime, not a dot


# --- the hypergraph -------------------------------------------------------------------------


def svg_of(html: str) -> ET.Element:
    (svg,) = re.findall(r"<svg .*?</svg>", html, re.S)
    return ET.fromstring(svg)


SVG = "{http://www.w3.org/2000/svg}"


def boxes(svg: ET.Element) -> dict[str, tuple[float, float]]:
    out = {}
    for g in svg.iter(f"{SVG}g"):
        if g.get("class") == "box":
            rect = g.find(f"{SVG}rect")
            out[g.get("data-processor")] = (float(rect.get("x")), float(rect.get("y")))
    return out


def test_the_hypergraph_has_a_box_per_processor_and_labelled_edges(goalkeeper):
    program, html, _ = goalkeeper
    svg = svg_of(html)
    assert set(boxes(svg)) == {p.name for p in program.processors} | {"superposition"}
    titles = {t.text for t in svg.iter(f"{SVG}title")}
    assert "goal_line → ball_bearing: phi" in titles
    assert "ir → goal_line: ir" in titles  # a sensor node
    assert "keep_goal → superposition: u_keep, w_keep" in titles
    assert "superposition → u: u" in titles  # an actuator node
    for a in svg.iter(f"{SVG}a"):
        assert a.get("href").startswith("#")


def test_the_hypergraph_uses_the_editor_layout(goalkeeper):
    _, html, _ = goalkeeper
    doc_layout = goalkeeper_doc()["layout"]
    pos = boxes(svg_of(html))
    x0, y0 = pos["goal_line"]
    for name, (x, y) in doc_layout.items():
        assert pos[name] == (x0 + x - doc_layout["goal_line"][0], y0 + y - doc_layout["goal_line"][1])


def test_without_a_layout_the_hypergraph_is_layered_by_schedule_phase():
    program = program_of(goalkeeper_doc())
    pos = boxes(svg_of(render(program)[0].content))
    x = {name: p[0] for name, p in pos.items()}
    filters = ["goal_line", "ball_bearing", "position", "odometry_home"]
    assert x["goal_line"] < x["ball_bearing"]  # ball_bearing reads phi from goal_line
    assert max(x[f] for f in filters) < x["goalie"]
    assert x["goalie"] < x["keep_goal_act"] == x["avoid_act"] == x["home_act"]
    assert x["home_act"] < x["keep_goal"] == x["home"] == x["avoid_obstacle"] < x["superposition"]
    # no two boxes on one spot
    assert len(set(pos.values())) == len(pos)


def test_feedback_edges_are_dashed():
    # b reads the integrated a (its start-of-cycle value) although a runs after it.
    program = program_of(
        """
dd: 1
name: loop
platform: gmd-robot
states:
  - {name: a, class: sensor_var}
  - {name: b, class: sensor_var}
processors:
  - {name: p1, kind: sensor_filter, reads: [a], writes: [b], code: "b = a;"}
  - {name: p2, kind: sensor_filter, reads: [b], writes: [a], code: "a' = b - a;"}
"""
    )
    _, edges = diagram.build(program)
    svg = svg_of(render(program)[0].content)
    back = [g for g in svg.iter(f"{SVG}g") if g.get("class") == "edge back"]
    assert [g.find(f"{SVG}title").text for g in back] == ["p2 → p1: a"]
    assert {(e.source, e.target) for e in edges} >= {("p1", "p2"), ("p2", "p1")}


# --- escaping -------------------------------------------------------------------------------


def test_hostile_text_is_escaped_in_html_and_markdown():
    program = program_of(HOSTILE)
    files = {f.path: f.content for f in render(program)}
    html, md = files["index.html"], files["model.md"]
    for tag in ("<script", "<img", "<iframe", "<b>m", "<i>x", "</pre><s", "</code></pre><s"):
        assert tag not in html, tag
    assert "&lt;script&gt;alert(&#39;model&#39;)&lt;/script&gt; &amp; more" in html
    assert "&lt;img src=x onerror=alert(1)&gt;" in html
    assert "// &lt;/code&gt;&lt;/pre&gt;&lt;script&gt;alert(5)&lt;/script&gt;" in html
    # Markdown: free text is escaped too; code is inside a fence longer than any backtick run in it.
    outside_code = re.sub(r"(`{5,}).*?\1", "", md, flags=re.S)
    for tag in ("<script", "<img", "<iframe", "<b>", "<i>"):
        assert tag not in outside_code, tag
    assert "`````c\n// </code></pre><script>alert(5)</script> ``` and ````" in md
    assert "&lt;/math&gt;&lt;script&gt;alert(3)&lt;/script&gt; \\| a cell" in md
    assert "&lt;i&gt;x&lt;/i&gt;\\|y" in md


# --- the team protocol section --------------------------------------------------------------


def test_public_states_and_protocol_are_documented(goalkeeper):
    program, html, md = goalkeeper
    lay = protocol_layout(program)
    proto = html[html.index('id="protocol"') :]
    assert f"0x{lay.version:08X}" in proto and f"{lay.size} bytes" in proto
    assert 'href="#s-a_keep"' in proto
    assert f"0x{lay.version:08X}" in md and "| 16 | 8 | `a_keep` | IEEE double |" in md
    assert 'title="shared with the team">public</span>' in section(html, "s-a_keep")
    nobody = goalkeeper_doc()
    for s in nobody["states"]:
        s.pop("public", None)
    empty = render(program_of(nobody))[0].content
    assert "the 16-byte header only" in empty


# --- property: any expression prints as well-formed MathML ----------------------------------

_leaf = st.one_of(
    st.sampled_from(["a", "b_c", "phi", "home_dist"]).map(_a),
    st.floats(allow_nan=True, allow_infinity=True).map(lambda v: ir.Const(FLOAT, v)),
    st.sampled_from(["PI", "E", "INF", "CYCLE"]).map(lambda n: ir.Ref(FLOAT, ir.RefKind.CONST, n)),
)


def _extend(children):
    binary = st.tuples(st.sampled_from(["add", "sub", "mul", "div", "mod"]), children, children).map(
        lambda t: ir.Binary(FLOAT, *t)
    )
    unary = children.map(lambda c: ir.Unary(FLOAT, "neg", c))
    call = st.tuples(
        st.sampled_from(["sqrt", "abs", "floor", "exp", "sin", "pow", "atan2"]), children, children
    ).map(lambda t: ir.Call(FLOAT, t[0], (t[1],) if t[0] not in ("pow", "atan2") else (t[1], t[2])))
    select = st.tuples(children, children, children).map(
        lambda t: ir.Select(FLOAT, ir.Binary(BOOL, "lt", t[0], t[1]), t[1], t[2])
    )
    return st.one_of(binary, unary, call, select)


@settings(max_examples=300, deadline=None)
@given(st.recursive(_leaf, _extend, max_leaves=12))
def test_any_expression_is_well_formed_mathml_and_balanced_latex(e):
    markup, _ = mathml.expr(e)
    root = ET.fromstring(str(mathml.math(markup)))
    ops = [el.text for el in root.iter(f"{MATHML}mo")]
    assert ops.count("(") == ops.count(")")
    tex, _ = latex.expr(e)
    depth = 0
    for ch in tex:
        depth += {"{": 1, "}": -1}.get(ch, 0)
        assert depth >= 0, tex
    assert depth == 0 and tex.count(r"\left") == tex.count(r"\right"), tex


class _TagBalance(HTMLParser):
    VOID = frozenset({"meta", "br", "img", "hr", "link", "input", "col", "wbr"})

    def __init__(self):
        super().__init__()
        self.stack: list[str] = []
        self.problems: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.problems.append(f"</{tag}> closes {self.stack[-1:] or 'nothing'} at {self.getpos()}")
        else:
            self.stack.pop()


@pytest.mark.parametrize("model", ["goalkeeper", "everything", "hostile"])
def test_index_html_is_balanced(model):
    doc = {
        "goalkeeper": goalkeeper_doc(),
        "everything": yaml.safe_load(EVERYTHING),
        "hostile": yaml.safe_load(HOSTILE),
    }
    html = render(program_of(doc[model]))[0].content
    parser = _TagBalance()
    parser.feed(html)
    parser.close()
    assert parser.problems == [] and parser.stack == []
    assert html.count("<script") == 0 and "<style>" in html  # self-contained, no script
    assert not re.search(r'(src|href)="(?!#)', html)  # nothing loaded from elsewhere, links are anchors


# --- property: any valid model documents -----------------------------------------------------


@pytest.mark.slow
@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_models())  # a few seconds per model to draw: a handful of them
def test_any_valid_model_gets_balanced_html_and_well_formed_mathml_and_svg(doc):
    result = check_document(doc, base_dir=REPO / "examples")
    assert result.ok, [str(d) for d in result.diagnostics]
    html, md = (f.content for f in render(result.program))
    parser = _TagBalance()
    parser.feed(html)
    parser.close()
    assert parser.problems == [] and parser.stack == []
    assert len(maths(html)) >= len(result.program.processors)
    svg_of(html)
    for p in result.program.processors:
        assert f'id="p-{p.name}"' in html and f". {p.name}\n" in md


def test_a_partial_layout_places_the_rest_below_and_ignores_unknown_names():
    program = program_of(goalkeeper_doc())
    partial = {"goal_line": [0, 0], "goalie": [300, 0], "no_such_processor": [5000, 5000]}
    pos = boxes(svg_of(render(program, layout=partial)[0].content))
    assert pos["goalie"][0] - pos["goal_line"][0] == 300 and pos["goalie"][1] == pos["goal_line"][1]
    placed_bottom = pos["goal_line"][1] + diagram.BOX_H
    for name, (_, y) in pos.items():
        if name not in partial and name != "superposition":  # that one goes right of everything
            assert y > placed_bottom, name
    assert pos["superposition"][0] > max(x for name, (x, _) in pos.items() if name != "superposition")
    assert len(set(pos.values())) == len(pos) and "no_such_processor" not in pos
