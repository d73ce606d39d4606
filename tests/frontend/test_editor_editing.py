"""Editing in the node editor, in a real browser against the real service: undo and redo over every
change of the draft, multi-select, copy and paste through the system clipboard, Ctrl+S, and a
status line that says what is true."""

from __future__ import annotations

import re

from playwright.sync_api import expect

from tests.frontend.test_editor import code_editor, head_document, open_model, save, type_at_end_of


def processor_code(document, name):
    return next(p["code"] for p in document["processors"] if p["name"] == name)


def click_empty_graph(page):
    """A click on the graph's background: nothing selected, the focus off the side panel."""
    page.get_by_test_id("graph").click(position={"x": 8, "y": 8})


def select_node(page, name, kind="processor", modifiers=None):
    page.get_by_test_id(f"{kind}-{name}").click(modifiers=modifiers or [])
    expect(page.locator(".react-flow__node.selected").get_by_test_id(f"{kind}-{name}")).to_be_visible()


def test_a_deleted_processor_comes_back_with_its_edges_and_code_on_ctrl_z(signed_in):
    page = signed_in
    model_id = open_model(page)
    _, document = head_document(page, model_id)
    undo, redo = page.get_by_role("button", name="Undo"), page.get_by_role("button", name="Redo")
    expect(undo).to_be_disabled()
    expect(undo).to_have_attribute("title", re.compile("Ctrl\\+Z"))
    reads = page.get_by_role("group", name="keep_goal reads theta")
    expect(reads).to_have_count(1)

    select_node(page, "keep_goal")
    page.keyboard.press("Delete")
    expect(page.get_by_test_id("processor-keep_goal")).to_have_count(0)
    expect(reads).to_have_count(0)
    expect(undo).to_be_enabled()

    page.keyboard.press("Control+z")
    expect(page.get_by_test_id("processor-keep_goal")).to_be_visible()
    expect(reads).to_have_count(1)
    expect(page.get_by_role("group", name="keep_goal writes u_keep")).to_have_count(1)
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    expect(redo).to_be_enabled()
    page.keyboard.press("Control+Shift+z")
    expect(page.get_by_test_id("processor-keep_goal")).to_have_count(0)
    undo.click()
    expect(page.get_by_test_id("processor-keep_goal")).to_be_visible()
    page.get_by_test_id("processor-keep_goal").click()
    first_line = processor_code(document, "keep_goal").splitlines()[0]
    expect(code_editor(page).locator(".cm-line").first).to_have_text(first_line)
    expect(page.get_by_test_id("base")).not_to_contain_text("unsaved changes")  # back to what is stored


def test_typing_is_one_step_and_undo_outlives_a_save(signed_in):
    page = signed_in
    model_id = open_model(page)
    page.get_by_test_id("processor-avoid_obstacle").click()
    type_at_end_of(page, "w_avoid = 0.0;", " // stand")
    page.keyboard.press("Control+z")  # inside the code editor: CodeMirror's own undo of text
    expect(code_editor(page)).not_to_contain_text("// stand")
    page.keyboard.type(" // still")
    save(page, "a comment")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    assert "w_avoid = 0.0; // still" in processor_code(stored, "avoid_obstacle")

    click_empty_graph(page)
    page.keyboard.press("Control+z")  # outside it: the typing, all of it, is one step of the draft
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    page.get_by_test_id("processor-avoid_obstacle").click()
    expect(code_editor(page)).not_to_contain_text("// st")
    expect(page.get_by_role("button", name="Undo")).to_be_disabled()
    page.keyboard.press("Control+y")
    expect(code_editor(page)).to_contain_text("w_avoid = 0.0; // still")
    expect(page.get_by_test_id("base")).not_to_contain_text("unsaved changes")
