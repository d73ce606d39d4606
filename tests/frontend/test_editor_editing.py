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


def selected_nodes(page):
    return page.locator(".react-flow__node.selected")


def test_shift_click_box_select_and_select_all_pick_several_and_their_delete_is_undone(signed_in):
    page = signed_in
    open_model(page)
    select_node(page, "keep_goal")
    select_node(page, "keep_goal_act", modifiers=["Shift"])
    expect(selected_nodes(page)).to_have_count(2)
    page.keyboard.press("Delete")
    for name in ("keep_goal", "keep_goal_act"):
        expect(page.get_by_test_id(f"processor-{name}")).to_have_count(0)
    page.keyboard.press("Control+z")  # one step brings both back
    for name in ("keep_goal", "keep_goal_act"):
        expect(page.get_by_test_id(f"processor-{name}")).to_be_visible()

    click_empty_graph(page)
    expect(selected_nodes(page)).to_have_count(0)
    page.keyboard.press("Control+a")
    expect(selected_nodes(page)).to_have_count(page.locator(".react-flow__node").count())

    click_empty_graph(page)
    box = page.locator('.react-flow__node[data-id="p:goal_line"]').bounding_box()
    graph = page.get_by_test_id("graph").bounding_box()
    page.keyboard.down("Shift")  # Shift and a drag over the background: a selection box
    page.mouse.move(graph["x"] + 4, graph["y"] + 4)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] + 20, box["y"] + box["height"] + 20, steps=8)
    page.mouse.up()
    page.keyboard.up("Shift")
    expect(selected_nodes(page).get_by_test_id("processor-goal_line")).to_be_visible()


def grant_clipboard(page, service):
    page.context.grant_permissions(["clipboard-read", "clipboard-write"], origin=service.http)


def test_a_selection_copied_in_one_model_pastes_into_another_with_fresh_names(signed_in, service):
    page = signed_in
    grant_clipboard(page, service)
    open_model(page)
    select_node(page, "avoid_act")
    select_node(page, "avoid_obstacle", modifiers=["Shift"])
    page.keyboard.press("Control+c")
    expect(page.get_by_test_id("edit-notice")).to_have_text(
        "copied avoid_act, avoid_obstacle, a_avoid, u_avoid, w_avoid"
    )
    copied = page.evaluate("navigator.clipboard.readText()")
    assert copied.startswith("# DD-Designer: 2 processors and 3 states of goalkeeper\n"), copied
    assert "reads: [ f_avoid ]" in copied and "GAMMA: 0.1" in copied

    page.get_by_role("link", name="Models").click()
    other = open_model(page, "field_player")
    click_empty_graph(page)
    page.keyboard.press("Control+v")
    # field_player has an avoid_act and the states a_avoid, u_avoid, w_avoid already.
    for name in ("avoid_act_2", "avoid_obstacle"):
        expect(page.get_by_test_id(f"processor-{name}")).to_be_visible()
        expect(page.get_by_test_id(f"processor-{name}")).to_be_in_viewport()
    expect(page.get_by_role("group", name="avoid_act_2 reads f_avoid")).to_have_count(1)
    expect(selected_nodes(page)).to_have_count(5)  # what was pasted, to move it on together
    save(page, "the keeper's corner behavior")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, other)
    processors = {p["name"]: p for p in stored["processors"]}
    assert processors["avoid_act_2"]["writes"] == ["a_avoid_2"]
    assert processors["avoid_act_2"]["code"] == "a_avoid_2' = (-a_avoid_2 + f_avoid) / GAMMA;\n"
    assert processors["avoid_obstacle"]["writes"] == ["u_avoid_2", "w_avoid_2"]
    assert processors["avoid_obstacle"]["code"] == "u_avoid_2 = 0.0;\nw_avoid_2 = 0.0;\n"
    assert processors["avoid_act"]["writes"] == ["a_avoid"]  # field_player's own are as they were
    assert stored["parameters"]["GAMMA"] == 0.15  # the model's own value of a parameter it has


def test_cut_removes_what_paste_and_duplicate_bring_back_under_fresh_names(signed_in, service):
    page = signed_in
    grant_clipboard(page, service)
    open_model(page)
    select_node(page, "home")
    page.keyboard.press("Control+x")
    expect(page.get_by_test_id("processor-home")).to_have_count(0)
    expect(page.get_by_test_id("state-u_home")).to_have_count(0)  # its states went with it
    click_empty_graph(page)
    page.keyboard.press("Control+v")
    expect(page.get_by_test_id("processor-home")).to_be_visible()  # the same names: they are free again
    expect(page.get_by_role("group", name="home writes u_home")).to_have_count(1)
    select_node(page, "home")
    page.keyboard.press("Control+d")
    expect(page.get_by_test_id("processor-home_2")).to_be_visible()
    expect(page.get_by_role("group", name="home_2 writes u_home_2")).to_have_count(1)
    expect(page.get_by_test_id("check-verdict")).not_to_have_text("not checked yet")
    page.keyboard.press("Control+z")
    expect(page.get_by_test_id("processor-home_2")).to_have_count(0)


def test_ctrl_s_asks_for_a_message_first_and_then_saves(signed_in):
    page = signed_in
    model_id = open_model(page)
    before, _ = head_document(page, model_id)
    page.get_by_test_id("processor-avoid_obstacle").click()
    type_at_end_of(page, "w_avoid = 0.0;", " // by key")
    page.keyboard.press("Control+s")  # from inside the code editor, without a message yet
    expect(page.get_by_label("Save message")).to_be_focused()
    assert head_document(page, model_id)[0] == before
    page.keyboard.type("saved with the keyboard")
    page.keyboard.press("Control+s")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    expect(page.get_by_label("Save message")).to_have_value("")
    head, stored = head_document(page, model_id)
    assert head != before and "w_avoid = 0.0; // by key" in processor_code(stored, "avoid_obstacle")
    revision = page.request.get(f"/api/models/{model_id}/revisions/{head}").json()
    assert revision["message"] == "saved with the keyboard"


def test_a_draft_the_service_refuses_is_never_shown_as_ok_and_says_why_by_name(signed_in):
    page = signed_in
    open_model(page)
    status = page.get_by_test_id("draft-status")
    expect(status).to_have_text("checked ok")
    page.get_by_test_id("processor-avoid_obstacle").click()
    code_editor(page).get_by_text("w_avoid = 0.0;").click()
    page.keyboard.press("End")
    page.keyboard.insert_text(" // " + "x" * 70_000)  # 70 kB of code: more than the service takes
    expect(page.get_by_test_id("check-status")).to_have_attribute("data-state", "refused")
    expect(status).to_contain_text("refused by the service: code longer than")
    expect(page.get_by_test_id("check-verdict")).to_have_count(0)  # no "ok" of a draft nobody checked

    save(page, "too much code")
    expect(page.get_by_test_id("save-error")).to_contain_text(
        "not saved: processor avoid_obstacle: code of 70"
    )
    expect(status).to_contain_text("refused by the service: processor avoid_obstacle: code of 70")
    click_empty_graph(page)
    page.keyboard.press("Control+z")
    expect(status).to_have_text("checked ok")


def test_a_schema_error_names_the_processor_and_the_field_in_words(signed_in):
    page = signed_in
    open_model(page)
    page.get_by_test_id("processor-goalie").click()
    field = page.get_by_test_id("processor-panel").get_by_label("Level", exact=True)
    field.fill("-3")
    field.press("Enter")
    expect(page.get_by_test_id("check-status")).to_have_attribute("data-state", "errors")
    expect(page.get_by_test_id("draft-status")).to_have_text("checked: 1 error")
    diagnostic = page.get_by_test_id("diagnostic").filter(has_text="E001")
    expect(diagnostic).to_contain_text("processor goalie: level must be 0 or more")
    expect(diagnostic).not_to_contain_text("processors[")


def test_the_status_says_not_connected_once_the_service_stops(signed_in, service):
    page = signed_in
    open_model(page)
    page.get_by_test_id("processor-avoid_obstacle").click()
    type_at_end_of(page, "w_avoid = 0.0;", " // unsaved")
    expect(page.get_by_test_id("draft-status")).to_have_text("unsaved, checked ok")
    service.stop()
    expect(page.get_by_test_id("check-status")).to_have_attribute("data-state", "offline")
    expect(page.get_by_test_id("draft-status")).to_have_text("not connected (reconnecting)")
    expect(page.get_by_test_id("check-verdict")).to_have_count(0)
    expect(page.get_by_test_id("live-status")).to_contain_text("attempt")
