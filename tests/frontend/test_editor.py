"""The node editor in a real browser against the real service: the goalkeeper's hypergraph, live
validation of typed code over the websocket, saving with conflicts and branches, and structural
edits drawn in the graph."""

from __future__ import annotations

import re

from playwright.sync_api import expect

from tests.frontend.conftest import TIMEOUT_MS

expect.set_options(timeout=TIMEOUT_MS)  # the machines are shared (conftest.py)


def open_model(page, name="goalkeeper"):
    """Open a model from the list; answers its id once the live check says the draft is ok."""
    page.get_by_test_id("models").get_by_role("link", name=name).click()
    expect(page).to_have_url(re.compile(r"#/models/\d+$"))
    expect(page.get_by_test_id("live-status")).to_have_text("live")
    return int(page.url.rsplit("/", 1)[1])


def head_document(page, model_id):
    response = page.request.get(f"/api/models/{model_id}")
    assert response.ok, response.text()
    detail = response.json()
    return detail["revision"]["id"], detail["document"]


def test_the_goalkeeper_shows_its_processors_states_and_schedule(signed_in):
    page = signed_in
    open_model(page)
    graph = page.get_by_test_id("graph")
    for name in ("goal_line", "ball_bearing", "goalie", "keep_goal_act", "keep_goal", "home"):
        expect(graph.get_by_test_id(f"processor-{name}")).to_be_visible()
    for name in ("ir", "ball_seen", "phi", "a_keep", "u_keep", "u", "w", "kick"):
        expect(graph.get_by_test_id(f"state-{name}")).to_be_visible()
    expect(graph.get_by_test_id("processor-goalie")).to_contain_text("higher activation")
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    expect(page.get_by_test_id("schedule").locator("li")).to_have_count(12)


def code_editor(page):
    return page.get_by_test_id("processor-panel").locator(".cm-content")


def test_an_error_typed_into_a_processor_is_listed_marked_and_gone_once_fixed(signed_in):
    page = signed_in
    open_model(page)
    node = page.get_by_test_id("processor-avoid_obstacle")
    node.click()
    panel = page.get_by_test_id("processor-panel")
    expect(panel).to_contain_text("avoid_obstacle")
    code = code_editor(page)
    expect(code).to_contain_text("u_avoid = 0.0;")
    code.get_by_text("u_avoid = 0.0;").click()
    page.keyboard.press("End")
    page.keyboard.press("Backspace")
    page.keyboard.type(" +;")  # u_avoid = 0.0 +;
    diagnostic = page.get_by_test_id("diagnostic").filter(has_text="E100")
    expect(diagnostic).to_contain_text("avoid_obstacle")
    expect(diagnostic).to_contain_text("error")
    expect(diagnostic.locator("td").nth(4)).to_have_text("1:16")
    expect(node).to_have_attribute("data-errors", "1")
    expect(node).to_have_class(re.compile("has-errors"))
    expect(page.get_by_test_id("check-verdict")).to_have_text("1 error")
    expect(panel.locator(".cm-lintRange-error")).to_have_count(1)
    expect(page.get_by_test_id("check-status")).to_contain_text(re.compile(r"checked in [\d.]+ ms"))
    for _ in " +;":
        page.keyboard.press("Backspace")
    page.keyboard.type(";")
    expect(page.get_by_test_id("diagnostic").filter(has_text="E100")).to_have_count(0)
    expect(node).to_have_attribute("data-errors", "0")
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    expect(panel.locator(".cm-lintRange-error")).to_have_count(0)
