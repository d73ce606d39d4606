"""Reading the graph in a real browser: the zoom the editor opens at keeps names readable, the
legend, auto-layout in layers that keeps pinned nodes, the reads and writes of a selected node lit
up, team reads drawn dashed, levels on higher activations, and new nodes placed in view.

Each test leaves a screenshot of what it checked in its temporary folder (`graph-*.png`)."""

from __future__ import annotations

import re

from playwright.sync_api import expect

from tests.frontend.test_editor import drag, head_document, open_model, save

READABLE_PX = 12


def zoom(page) -> float:
    """The graph's zoom, from the transform React Flow puts on its viewport."""
    transform = page.locator(".react-flow__viewport").evaluate("e => getComputedStyle(e).transform")
    return float(re.match(r"matrix\(([-\d.e]+)", transform).group(1))


def name_on_screen(page, testid) -> dict:
    """The height on screen of a node's name (its box) and its font size times the zoom, in px."""
    label = page.get_by_test_id(testid).locator("[class*=name]").first
    box = label.bounding_box()
    font = label.evaluate("e => parseFloat(getComputedStyle(e).fontSize)")
    return {"box": box["height"], "font": font * zoom(page)}


def shot(page, tmp_path, name):
    page.screenshot(path=str(tmp_path / f"graph-{name}.png"))


def test_the_goalkeeper_opens_with_readable_names_a_legend_and_its_levels(signed_in, tmp_path):
    page = signed_in
    open_model(page, fit=False)
    for testid in ("processor-goalie", "processor-ball_bearing", "state-ir"):
        expect(page.get_by_test_id(testid)).to_be_visible()
        size = name_on_screen(page, testid)
        assert size["font"] >= READABLE_PX and size["box"] >= READABLE_PX, (testid, size)
    legend = page.get_by_test_id("legend")
    expect(legend).to_be_visible()
    for label in ("sensor filter", "higher activation", "activation dynamics", "target dynamics"):
        expect(legend.get_by_role("list", name="processor kinds")).to_contain_text(label)
    for label in ("sensor", "sensor variable", "activation", "target", "actuator"):
        expect(legend.get_by_role("list", name="state classes")).to_contain_text(label)
    expect(legend).to_contain_text("team read (mates.NAME)")
    expect(page.get_by_test_id("level-goalie")).to_have_text("L1")
    expect(page.get_by_test_id("processor-goalie")).to_have_attribute("aria-label", re.compile("level 1"))
    expect(page.get_by_test_id("level-keep_goal")).to_have_count(0)
    shot(page, tmp_path, "goalkeeper")


def test_the_field_player_opens_readable_on_its_sensors_and_fit_shows_all(signed_in, tmp_path):
    page = signed_in
    open_model(page, "field_player", fit=False)
    assert zoom(page) >= 1.0
    sensor = page.get_by_test_id("graph").locator("[data-testid^=state-]").first
    expect(sensor).to_be_in_viewport()
    size = name_on_screen(page, "processor-striker")
    assert size["font"] >= READABLE_PX, size
    # A read of the mates' values is a team edge: dashed, from the public state.
    team = page.locator('.react-flow__edge[aria-label="team_role reads the team mates\' ball_distance"]')
    expect(team).to_have_count(1)
    assert team.locator("path").first.evaluate("e => getComputedStyle(e).strokeDasharray") not in ("", "none")
    shot(page, tmp_path, "field-player")
    page.get_by_role("button", name="Fit", exact=True).click()
    expect(page.get_by_test_id("processor-striker")).to_be_in_viewport()
    page.wait_for_function(
        "() => !document.querySelector('.react-flow__viewport').style.transform.includes('scale(1)')"
    )
    assert zoom(page) < 1.0
    shot(page, tmp_path, "field-player-fit")


def layers(page) -> dict[str, float]:
    """The left edge on screen of one node of each stage of the goalkeeper, by stage."""
    stage_nodes = {
        "sensor": "state-ir",
        "filter": "processor-ball_bearing",
        "higher": "processor-goalie",
        "activation": "processor-keep_goal_act",
        "target": "processor-keep_goal",
        "actuator": "state-u",
    }
    return {stage: page.get_by_test_id(testid).bounding_box()["x"] for stage, testid in stage_nodes.items()}


def test_auto_layout_puts_the_stages_in_layers_and_keeps_pinned_nodes(signed_in, tmp_path):
    page = signed_in
    model_id = open_model(page, fit=False)
    drag(page, page.get_by_test_id("processor-home_act"), 0, 80)
    expect(page.get_by_test_id("pin-home_act")).to_have_attribute("aria-pressed", "true")  # dragged: pinned
    save(page, "home_act by hand")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, before = head_document(page, model_id)

    page.get_by_role("button", name="Auto-layout").click()
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    expect(page.get_by_role("button", name="Auto-layout")).to_be_enabled()
    x = layers(page)
    order = ["sensor", "filter", "higher", "activation", "target", "actuator"]
    assert [x[s] for s in order] == sorted(x[s] for s in order), x
    assert len({round(x[s]) for s in order}) == len(order), x
    shot(page, tmp_path, "auto-layout")

    save(page, "auto-layout")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, after = head_document(page, model_id)
    assert after["layout"]["home_act"] == before["layout"]["home_act"]  # pinned: not moved
    moved = [name for name in before["layout"] if after["layout"].get(name) != before["layout"][name]]
    assert len(moved) > 10, moved
    assert {p["name"] for p in after["processors"]} <= set(after["layout"])

    # Unpinned by hand, it takes its place in the layers too.
    page.get_by_test_id("pin-home_act").dispatch_event("click")  # wherever the view is
    expect(page.get_by_test_id("pin-home_act")).to_have_attribute("aria-pressed", "false")
    page.get_by_role("button", name="Auto-layout").click()
    save(page, "home_act laid out")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, last = head_document(page, model_id)
    assert last["layout"]["home_act"] != before["layout"]["home_act"]


def opacity(locator) -> float:
    return float(locator.evaluate("e => getComputedStyle(e.closest('.react-flow__node')).opacity"))


def test_selecting_a_node_lights_its_reads_and_writes_and_dims_the_rest(signed_in, tmp_path):
    page = signed_in
    open_model(page, fit=False)
    page.get_by_test_id("processor-keep_goal").click()
    expect(page.get_by_test_id("processor-panel")).to_contain_text("keep_goal")
    for related in ("processor-keep_goal", "state-theta", "state-u_keep"):
        assert opacity(page.get_by_test_id(related)) == 1.0, related
    for unrelated in ("processor-home", "state-ir"):
        assert opacity(page.get_by_test_id(unrelated)) < 0.5, unrelated
    read = page.locator('.react-flow__edge[aria-label="keep_goal reads theta"]')
    other = page.locator('.react-flow__edge[aria-label="home reads home_dist"]')
    assert float(read.evaluate("e => getComputedStyle(e).opacity")) == 1.0
    assert float(other.evaluate("e => getComputedStyle(e).opacity")) < 0.5
    shot(page, tmp_path, "selected")
    page.locator(".react-flow__pane").click(position={"x": 5, "y": 300})
    expect(page.get_by_test_id("processor-panel")).to_have_count(0)
    assert opacity(page.get_by_test_id("processor-home")) == 1.0


def test_a_new_processor_appears_inside_the_visible_graph(signed_in, tmp_path):
    page = signed_in
    open_model(page, fit=False)
    structure = page.get_by_test_id("structure-panel")
    structure.get_by_label("Processor name").fill("kicker")
    structure.get_by_label("Processor kind").select_option("elementary_target")
    structure.get_by_role("button", name="Add processor").click()
    node = page.get_by_test_id("processor-kicker")
    expect(node).to_be_visible()
    graph, box = page.get_by_test_id("graph").bounding_box(), node.bounding_box()
    assert graph["x"] <= box["x"] and box["x"] + box["width"] <= graph["x"] + graph["width"], (graph, box)
    assert graph["y"] <= box["y"] and box["y"] + box["height"] <= graph["y"] + graph["height"], (graph, box)
    others = page.locator(".react-flow__node").evaluate_all(
        """nodes => nodes.filter(n => n.dataset.id !== "p:kicker").map(n => {
            const r = n.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; })"""
    )
    overlapping = [
        o
        for o in others
        if o[0] < box["x"] + box["width"]
        and box["x"] < o[0] + o[2]
        and o[1] < box["y"] + box["height"]
        and box["y"] < o[1] + o[3]
    ]
    assert not overlapping, overlapping
    shot(page, tmp_path, "new-processor")


def test_the_dark_theme_keeps_the_graph_and_legend_readable(signed_in, tmp_path):
    page = signed_in
    page.emulate_media(color_scheme="dark")
    open_model(page, fit=False)
    legend = page.get_by_test_id("legend")
    expect(legend).to_be_visible()
    background = legend.evaluate("e => getComputedStyle(e).backgroundColor")
    text = legend.evaluate("e => getComputedStyle(e).color")
    assert background != text
    page.get_by_test_id("processor-goalie").click()
    shot(page, tmp_path, "dark")


def flow_places(page, testids) -> dict[str, str]:
    """Where React Flow draws each node in the drawing's coordinates (its transform), by test id."""
    return {
        t: page.get_by_test_id(t).evaluate("e => e.closest('.react-flow__node').style.transform")
        for t in testids
    }


def test_auto_layout_is_one_step_that_undo_takes_back_and_redo_does_again(signed_in):
    page = signed_in
    open_model(page, fit=False)
    testids = ["state-ir", "processor-ball_bearing", "processor-goalie", "processor-keep_goal", "state-u"]
    before = flow_places(page, testids)
    page.get_by_role("button", name="Auto-layout").click()
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    expect(page.get_by_role("button", name="Auto-layout")).to_be_enabled()
    laid_out = flow_places(page, testids)
    assert laid_out != before

    page.keyboard.press("Control+z")
    page.wait_for_function(
        "([id, place]) => document.querySelector(`[data-testid='${id}']`).closest('.react-flow__node')"
        ".style.transform === place",
        arg=["processor-goalie", before["processor-goalie"]],
    )
    assert flow_places(page, testids) == before
    page.get_by_role("button", name="Redo").click()
    page.wait_for_function(
        "([id, place]) => document.querySelector(`[data-testid='${id}']`).closest('.react-flow__node')"
        ".style.transform === place",
        arg=["processor-goalie", laid_out["processor-goalie"]],
    )
    assert flow_places(page, testids) == laid_out
