"""The node editor in a real browser against the real service: the goalkeeper's hypergraph, live
validation of typed code over the websocket, saving with conflicts and branches, and structural
edits drawn in the graph."""

from __future__ import annotations

import re

from playwright.sync_api import expect

from backend.crud import users
from tests.frontend.conftest import PASSWORD


def open_model(page, name="goalkeeper", fit=True):
    """Open a model from the list; answers its id once the live validation is connected. With
    `fit`, the whole graph is brought into view (it opens at a zoom where names are readable, so
    far nodes start off-screen; these tests reach nodes all over it)."""
    page.get_by_test_id("models").get_by_role("link", name=name).click()
    expect(page).to_have_url(re.compile(r"#/models/\d+$"))
    expect(page.get_by_test_id("live-status")).to_have_text("live")
    if fit:
        page.get_by_role("button", name="Fit", exact=True).click()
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
    expect(graph.get_by_test_id("state-laser")).to_have_count(0)  # sensors nothing reads are left out ...
    page.get_by_label("all sensors").check()
    expect(graph.get_by_test_id("state-laser")).to_be_visible()  # ... unless asked for
    page.get_by_test_id("schedule").get_by_role("button", name="goalie").click()
    expect(page.get_by_test_id("processor-panel")).to_contain_text("higher activation")
    expect(graph.get_by_test_id("processor-goalie")).to_have_class(re.compile("current"))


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
    # Picking the diagnostic from another processor's panel goes back to its place in the code.
    page.get_by_test_id("processor-goalie").click()
    expect(panel).to_contain_text("goalie")
    diagnostic.click()
    expect(panel).to_contain_text("avoid_obstacle")
    expect(panel.locator(".cm-editor.cm-focused .cm-activeLine")).to_have_text("u_avoid = 0.0 +;")
    page.keyboard.press("End")
    for _ in " +;":
        page.keyboard.press("Backspace")
    page.keyboard.type(";")
    expect(code.locator(".cm-line").first).to_have_text("u_avoid = 0.0;")
    expect(page.get_by_test_id("diagnostic").filter(has_text="E100")).to_have_count(0)
    expect(node).to_have_attribute("data-errors", "0")
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    expect(panel.locator(".cm-lintRange-error")).to_have_count(0)


def type_at_end_of(page, text, typed):
    """Put the cursor at the end of the code line showing `text` and type `typed`."""
    code_editor(page).get_by_text(text).click()
    page.keyboard.press("End")
    page.keyboard.type(typed)


def save(page, message):
    page.get_by_label("Save message").fill(message)
    page.get_by_role("button", name="Save", exact=True).click()


def test_saving_stores_a_revision_with_the_draft_and_keeps_the_types_of_numbers(signed_in):
    page = signed_in
    model_id = open_model(page)
    before, _ = head_document(page, model_id)
    page.get_by_test_id("processor-avoid_obstacle").click()
    type_at_end_of(page, "w_avoid = 0.0;", " // stand still")
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    save(page, "comment the corner behavior")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    expect(page.get_by_test_id("base")).not_to_contain_text("unsaved changes")
    head, document = head_document(page, model_id)
    assert head != before
    expect(page.get_by_test_id("base")).to_have_text(f"revision {head}")
    code = next(p["code"] for p in document["processors"] if p["name"] == "avoid_obstacle")
    assert "w_avoid = 0.0; // stand still" in code
    revision = page.request.get(f"/api/models/{model_id}/revisions/{head}").json()
    assert revision["message"] == "comment the corner behavior"
    assert revision["parent"] == before
    # 2.0 in the YAML is a float parameter; a browser round trip must not make it the int 2.
    assert isinstance(document["parameters"]["H"], float)
    assert isinstance(next(s for s in document["states"] if s["name"] == "a_keep")["init"], float)  # 1.0


def test_a_concurrent_save_gives_a_conflict_that_keeps_the_draft_and_it_can_go_on_a_branch(signed_in):
    page = signed_in
    model_id = open_model(page)
    base, document = head_document(page, model_id)
    theirs = page.request.post(
        f"/api/models/{model_id}/revisions",
        data={"base": base, "document": {**document, "doc": "changed elsewhere"}, "message": "their change"},
    )
    assert theirs.status == 201, theirs.text()
    their_head = theirs.json()["id"]

    page.get_by_test_id("processor-avoid_obstacle").click()
    type_at_end_of(page, "w_avoid = 0.0;", " // mine")
    save(page, "my change")
    conflict = page.get_by_test_id("conflict")
    expect(conflict).to_contain_text(f"moved on to revision {their_head}")
    expect(conflict).to_contain_text("their change")
    expect(code_editor(page)).to_contain_text("w_avoid = 0.0; // mine")  # the draft is still there
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    assert head_document(page, model_id)[0] == their_head  # nothing was stored

    page.get_by_label("Branch name").fill("no spaces")  # refused, by the field's name
    page.get_by_role("button", name="Save as branch").click()
    expect(page.get_by_test_id("save-error")).to_contain_text("branch: String should match pattern")
    expect(conflict).to_be_visible()
    expect(code_editor(page)).to_contain_text("w_avoid = 0.0; // mine")
    page.get_by_label("Branch name").fill("keeper/mine")
    page.get_by_role("button", name="Save as branch").click()
    expect(conflict).to_have_count(0)
    expect(page.get_by_test_id("base")).to_contain_text("on branch keeper/mine")
    branches = {b["name"]: b["head"] for b in page.request.get(f"/api/models/{model_id}/branches").json()}
    mine = branches["keeper/mine"]
    revision = page.request.get(f"/api/models/{model_id}/revisions/{mine}").json()
    assert revision["parent"] == base and revision["branch"] == "keeper/mine"
    code = next(p["code"] for p in revision["document"]["processors"] if p["name"] == "avoid_obstacle")
    assert "// mine" in code
    assert head_document(page, model_id)[0] == their_head  # the default branch is theirs still

    # Saving again goes on the branch, after the revision just saved.
    type_at_end_of(page, "u_avoid = 0.0;", " // again")
    save(page, "more of mine")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    again = {b["name"]: b["head"] for b in page.request.get(f"/api/models/{model_id}/branches").json()}
    assert again["keeper/mine"] != mine
    assert (
        page.request.get(f"/api/models/{model_id}/revisions/{again['keeper/mine']}").json()["parent"] == mine
    )


def test_load_head_after_a_conflict_asks_first_and_then_replaces_the_draft(signed_in):
    page = signed_in
    model_id = open_model(page)
    base, document = head_document(page, model_id)
    processors = [
        {**p, "code": "u_avoid = 0.0; // theirs\nw_avoid = 0.0;\n"} if p["name"] == "avoid_obstacle" else p
        for p in document["processors"]
    ]
    theirs = page.request.post(
        f"/api/models/{model_id}/revisions",
        data={"base": base, "document": {**document, "processors": processors}, "message": "theirs"},
    )
    assert theirs.status == 201, theirs.text()
    page.get_by_test_id("processor-avoid_obstacle").click()
    type_at_end_of(page, "w_avoid = 0.0;", " // mine")
    save(page, "mine")
    page.get_by_role("button", name="Load head").click()
    page.get_by_role("button", name="Keep draft").click()
    expect(code_editor(page)).to_contain_text("// mine")
    page.get_by_role("button", name="Load head").click()
    page.get_by_role("button", name="Discard draft").click()
    expect(page.get_by_test_id("conflict")).to_have_count(0)
    expect(code_editor(page)).to_contain_text("u_avoid = 0.0; // theirs")
    expect(code_editor(page)).not_to_contain_text("// mine")
    expect(page.get_by_test_id("base")).to_have_text(f"revision {theirs.json()['id']}")


def drag(page, locator, dx, dy):
    box = locator.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx / 2, y + dy / 2, steps=5)
    page.mouse.move(x + dx, y + dy, steps=5)
    page.mouse.up()


def test_dragging_a_node_and_saving_stores_a_layout_only_change(signed_in):
    page = signed_in
    model_id = open_model(page)
    base, document = head_document(page, model_id)
    assert document["layout"]["goalie"] == [340, 200]
    drag(page, page.get_by_test_id("processor-goalie"), 0, 120)
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    save(page, "move the goalie down")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    head, stored = head_document(page, model_id)
    x, y = stored["layout"]["goalie"]
    assert abs(x - 340) <= 2 and y > 230, stored["layout"]["goalie"]
    diff = page.request.get(f"/api/models/{model_id}/diff?base={base}&head={head}").json()
    assert diff["layout_only"], diff
    # Nothing else moved: the other processors stay where they were, the states where they were drawn.
    assert {k: v for k, v in stored["layout"].items() if k in document["layout"] and k != "goalie"} == {
        k: v for k, v in document["layout"].items() if k != "goalie"
    }
    assert "f_keep" in stored["layout"]


def test_a_drawing_without_a_layout_stays_as_it_is_when_one_node_is_dragged(signed_in):
    page = signed_in
    model_id = open_model(page, "field_player")
    _, document = head_document(page, model_id)
    assert not document.get("layout")
    node = page.get_by_test_id(f"processor-{document['processors'][0]['name']}")
    other = page.get_by_test_id(f"processor-{document['processors'][-1]['name']}")
    before = other.bounding_box()
    drag(page, node, 0, 60)
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    after = other.bounding_box()
    assert abs(after["x"] - before["x"]) < 2 and abs(after["y"] - before["y"]) < 2, (before, after)
    save(page, "placed by hand")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    assert {p["name"] for p in document["processors"]} <= set(stored["layout"])


def connect(page, source, target):
    """Draw a connection from node `source`'s output handle to node `target`'s input handle."""
    drag_from = page.locator(f'.react-flow__node[data-id="{source}"] .react-flow__handle.source')
    drop_on = page.locator(f'.react-flow__node[data-id="{target}"] .react-flow__handle.target')
    a, b = drag_from.bounding_box(), drop_on.bounding_box()
    page.mouse.move(a["x"] + a["width"] / 2, a["y"] + a["height"] / 2)
    page.mouse.down()
    page.mouse.move(b["x"] + b["width"] / 2, b["y"] + b["height"] / 2, steps=10)
    page.mouse.up()


def test_connecting_handles_adds_reads_and_writes_and_removing_them_is_checked_live(signed_in):
    page = signed_in
    model_id = open_model(page)
    connect(page, "s:theta", "p:avoid_obstacle")
    page.get_by_test_id("processor-avoid_obstacle").click()
    panel = page.get_by_test_id("processor-panel")
    expect(panel.get_by_role("button", name="remove reads theta")).to_be_visible()
    # The checker got the new draft: the read of theta that no code uses is a warning.
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok, 1 warning")
    expect(page.get_by_test_id("diagnostic").filter(has_text="theta")).to_contain_text("warning")
    # A second writer of a_keep is an error the checker reports at once.
    connect(page, "p:avoid_obstacle", "s:a_keep")
    expect(panel.get_by_role("button", name="remove writes a_keep")).to_be_visible()
    expect(page.get_by_test_id("check-verdict")).to_have_text(re.compile(r"^\d+ errors?"))
    expect(page.get_by_test_id("diagnostic").filter(has_text="a_keep").first).to_contain_text("error")
    expect(page.get_by_test_id("processor-avoid_obstacle")).to_have_class(re.compile("has-errors"))
    panel.get_by_role("button", name="remove writes a_keep").click()
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok, 1 warning")
    save(page, "avoid reads theta")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    avoid = next(p for p in stored["processors"] if p["name"] == "avoid_obstacle")
    assert avoid["reads"] == ["theta"] and avoid["writes"] == ["u_avoid", "w_avoid"]


def test_a_dropped_connection_reconnects_and_sends_the_draft_again(signed_in):
    page = signed_in
    sockets = []  # the page's side of each live connection
    allowed = {"connect": True}

    def live(ws):
        sockets.append(ws)
        if allowed["connect"]:
            ws.connect_to_server()  # and pass every message through
        else:
            ws.close(code=1013, reason="try again later")

    page.route_web_socket(re.compile(r"/ws/models/\d+/live$"), live)
    open_model(page)
    page.get_by_test_id("processor-avoid_obstacle").click()
    code_editor(page).get_by_text("u_avoid = 0.0;").click()
    page.keyboard.press("End")
    page.keyboard.press("Backspace")
    page.keyboard.type(" +;")
    expect(page.get_by_test_id("diagnostic").filter(has_text="E100")).to_have_count(1)

    allowed["connect"] = False
    sockets[-1].close(code=1012, reason="service restart")
    expect(page.get_by_test_id("live-status")).to_contain_text("reconnecting")
    expect(page.get_by_test_id("live-status")).to_contain_text("attempt 2")  # the first retry was refused
    # Fixed while the service cannot be reached: nothing can check it yet ...
    for _ in " +;":
        page.keyboard.press("Backspace")
    page.keyboard.type(";")
    expect(page.get_by_test_id("diagnostic").filter(has_text="E100")).to_have_count(1)
    # ... and once the connection is back, the whole draft goes again and the error is gone.
    allowed["connect"] = True
    expect(page.get_by_test_id("live-status")).to_have_text("live")
    expect(page.get_by_test_id("diagnostic").filter(has_text="E100")).to_have_count(0)
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    assert len(sockets) >= 3


def test_adding_a_processor_a_state_and_a_parameter_and_deleting_a_node(signed_in):
    page = signed_in
    model_id = open_model(page)
    structure = page.get_by_test_id("structure-panel")
    structure.get_by_label("State name").fill("u_kick")
    structure.get_by_label("State class").select_option("target")
    structure.get_by_label("Target actuator").select_option("kick")
    structure.get_by_role("button", name="Add state").click()
    expect(page.get_by_test_id("state-u_kick")).to_be_visible()
    # u_kick has no writer yet: the checker says so.
    expect(page.get_by_test_id("diagnostic").filter(has_text="u_kick").first).to_be_visible()

    structure.get_by_label("Processor name").fill("kicker")
    structure.get_by_label("Processor kind").select_option("elementary_target")
    structure.get_by_role("button", name="Add processor").click()
    expect(page.get_by_test_id("processor-kicker")).to_be_visible()
    expect(page.get_by_test_id("processor-panel")).to_contain_text("kicker")
    structure.get_by_label("Processor name").fill("kicker")
    structure.get_by_role("button", name="Add processor").click()
    expect(structure.get_by_role("alert")).to_have_text("kicker is taken")

    structure.get_by_label("New parameter name").fill("KICK_POWER")
    structure.get_by_label("New parameter value").fill("1.0")
    structure.get_by_role("button", name="Add", exact=True).click()
    expect(page.get_by_test_id("parameter-KICK_POWER")).to_be_visible()
    page.get_by_label("value of GAMMA").fill("0.2")
    page.get_by_label("value of GAMMA").press("Enter")

    page.get_by_test_id("processor-kicker").click()
    # Delete removes what is selected: wait until the click has selected it (a busy machine is slow).
    expect(page.locator(".react-flow__node.selected").get_by_test_id("processor-kicker")).to_be_visible()
    page.keyboard.press("Delete")
    expect(page.get_by_test_id("processor-kicker")).to_have_count(0)
    save(page, "a kick target and a parameter")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    assert {"name": "u_kick", "class": "target", "actuator": "kick"} in stored["states"]
    assert "kicker" not in {p["name"] for p in stored["processors"]}
    assert stored["parameters"]["GAMMA"] == 0.2
    assert stored["parameters"]["KICK_POWER"] == 1.0 and isinstance(stored["parameters"]["KICK_POWER"], float)


def leaving_is_held_back(page):
    """Whether the page asks before it unloads (what a browser does when it closes or reloads)."""
    return page.evaluate(
        "() => { const e = new Event('beforeunload', {cancelable: true}); window.dispatchEvent(e);"
        " return e.defaultPrevented; }"
    )


def test_unsaved_changes_hold_back_leaving_the_page_until_saved(signed_in):
    page = signed_in
    open_model(page)
    assert not leaving_is_held_back(page)
    drag(page, page.get_by_test_id("processor-home"), 0, 80)
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    assert leaving_is_held_back(page)
    page.once("dialog", lambda dialog: dialog.dismiss())
    page.get_by_role("link", name="Models").click()  # a link of the app asks too; no: stay
    expect(page.get_by_test_id("editor")).to_be_visible()
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    save(page, "moved")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    assert not leaving_is_held_back(page)
    page.get_by_role("link", name="Models").click()
    expect(page.get_by_test_id("models")).to_be_visible()


def test_the_back_button_asks_too_and_stays_when_refused(signed_in):
    page = signed_in
    open_model(page)
    drag(page, page.get_by_test_id("processor-home"), 0, 80)
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    asked = []
    page.once("dialog", lambda dialog: (asked.append(dialog.message), dialog.dismiss()))
    page.go_back()
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")  # the draft is still there
    assert asked == ["Leave the editor? Your unsaved changes are lost."]
    expect(page).to_have_url(re.compile(r"#/models/\d+$"))
    page.once("dialog", lambda dialog: dialog.accept())
    page.go_back()
    expect(page.get_by_test_id("models")).to_be_visible()


def replace_code_line(page, text, new):
    """Replace the code line showing `text` with `new`, in one edit (one message to the checker)."""
    code_editor(page).get_by_text(text).click()
    page.keyboard.press("End")
    page.keyboard.press("Shift+Home")
    page.keyboard.insert_text(new)


def test_an_answer_overtaken_by_a_newer_edit_is_ignored(signed_in):
    page = signed_in
    held, sockets = [], []

    def live(ws):
        sockets.append(ws)
        server = ws.connect_to_server()

        def to_page(message):
            if '"E100"' in message and not held:
                held.append(message)  # the answer to the broken code arrives late ...
            else:
                ws.send(message)

        server.on_message(to_page)

    page.route_web_socket(re.compile(r"/ws/models/\d+/live$"), live)
    open_model(page)
    status = page.get_by_test_id("check-status")
    page.get_by_test_id("processor-avoid_obstacle").click()
    replace_code_line(page, "u_avoid = 0.0;", "u_avoid = 0.0 +;")
    expect(status).to_contain_text("checking…")
    replace_code_line(page, "u_avoid = 0.0 +;", "u_avoid = 0.0; // fixed")
    expect(status).not_to_contain_text("checking…")
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    assert len(held) == 1
    assert status.get_attribute("data-overtaken") == "0"
    sockets[-1].send(held[0])  # ... after the answer to the fix, which the page shows already
    expect(status).to_have_attribute("data-overtaken", "1")
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    expect(page.get_by_test_id("diagnostic").filter(has_text="E100")).to_have_count(0)
    expect(page.get_by_test_id("processor-avoid_obstacle")).to_have_attribute("data-errors", "0")


def test_an_edge_selected_and_deleted_with_the_keyboard_removes_the_read(signed_in):
    page = signed_in
    model_id = open_model(page)
    edge = page.get_by_role("group", name="keep_goal reads theta")
    edge.focus()
    page.keyboard.press("Enter")  # selects the focused edge
    page.keyboard.press("Delete")
    expect(edge).to_have_count(0)
    # keep_goal's code still uses theta, which it no longer reads: the checker says so at once.
    expect(page.get_by_test_id("processor-keep_goal")).to_have_class(re.compile("has-errors"))
    expect(page.get_by_test_id("diagnostic").filter(has_text="theta").first).to_contain_text("keep_goal")
    save(page, "keep_goal without theta")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    assert next(p for p in stored["processors"] if p["name"] == "keep_goal")["reads"] == ["phi", "dy"]


def test_a_broken_document_opens_with_its_diagnostics(signed_in):
    page = signed_in
    broken = {
        "dd": 1,
        "name": "broken",
        "platform": "gmd-robot",
        "parameters": [1, 2],
        "states": "none",
        "processors": [{"name": "p", "kind": "weird", "reads": ["nosuch", "ir"], "code": 5}, 7],
        "layout": "here",
    }
    response = page.request.post("/api/models", data={"document": broken})
    assert response.status == 201, response.text()
    page.goto(f"/#/models/{response.json()['id']}")
    expect(page.get_by_test_id("live-status")).to_have_text("live")
    expect(page.get_by_test_id("processor-p")).to_be_visible()
    expect(page.get_by_test_id("state-nosuch")).to_have_class(re.compile("class-unknown"))
    expect(page.get_by_test_id("state-ir")).to_have_class(re.compile("class-sensor"))
    expect(page.get_by_test_id("check-verdict")).to_have_text(re.compile(r"^\d+ errors?"))
    expect(page.get_by_test_id("diagnostic").first).to_be_visible()
    drag(page, page.get_by_test_id("processor-p"), 40, 40)
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")


def test_a_refused_save_shows_why_and_keeps_the_draft(signed_in, service):
    page = signed_in
    model_id = open_model(page)
    with service.db.session(write=True) as session:
        users.create_user(session, "vic", PASSWORD)
    member = page.request.put(f"/api/models/{model_id}/members/vic", data={"role": "viewer"})
    assert member.ok, member.text()
    login = page.request.post("/api/auth/login", data={"username": "vic", "password": PASSWORD})
    assert login.ok, login.text()
    page.reload()
    expect(page.get_by_test_id("user")).to_have_text("vic")
    expect(page.get_by_test_id("live-status")).to_have_text("live")  # a viewer may check drafts
    before, _ = head_document(page, model_id)
    page.get_by_test_id("processor-avoid_obstacle").click()
    type_at_end_of(page, "w_avoid = 0.0;", " // a viewer's idea")
    save(page, "not allowed")
    expect(page.get_by_test_id("save-error")).to_contain_text("not saved: your role (viewer) may not write")
    expect(code_editor(page)).to_contain_text("// a viewer's idea")
    expect(page.get_by_test_id("base")).to_contain_text("unsaved changes")
    assert head_document(page, model_id)[0] == before


def commit_field(panel, label, text, key="Enter"):
    """Type `text` into the panel's field `label` and commit it with `key` (one edit of the draft)."""
    field = panel.get_by_label(label, exact=True)
    field.fill(text)
    field.press(key)


def test_a_states_properties_are_edited_checked_live_and_saved_with_their_types(signed_in):
    page = signed_in
    model_id = open_model(page)
    page.get_by_test_id("state-a_avoid").click()
    panel = page.get_by_test_id("state-panel")
    expect(panel).to_contain_text("a_avoid")
    panel.get_by_label("Public").check()
    commit_field(panel, "Init", "1.0")
    commit_field(panel, "Range", "0, 1.0")
    commit_field(panel, "Unit", "1")
    panel.get_by_label("Doc").fill("activation of avoid obstacle, shared")
    panel.get_by_label("Unit").focus()  # the doc is committed when it is left
    expect(page.get_by_test_id("state-a_avoid")).to_contain_text("⇄")  # drawn as public
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")

    # An activation must be a float: the checker says so for an int, and again when it is fixed.
    commit_field(panel, "Type", "int")
    diagnostic = page.get_by_test_id("diagnostic").filter(has_text="E022")
    expect(diagnostic).to_contain_text("a_avoid")
    expect(page.get_by_test_id("check-verdict")).to_have_text(re.compile(r"^\d+ errors?"))
    commit_field(panel, "Type", "float[0]")  # no such type: the document's own check
    expect(page.get_by_test_id("diagnostic").filter(has_text="E001")).to_contain_text("array dimensions")
    commit_field(panel, "Type", "")
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    # Text that is no value at all is refused before the draft changes.
    commit_field(panel, "Init", "one")
    expect(panel.get_by_role("alert")).to_have_text("one is not a number, true or false")

    save(page, "share a_avoid")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    a_avoid = next(s for s in stored["states"] if s["name"] == "a_avoid")
    assert a_avoid == {
        "name": "a_avoid",
        "class": "activation",
        "init": 1.0,
        "public": True,
        "range": [0, 1.0],
        "unit": "1",
        "doc": "activation of avoid obstacle, shared",
    }
    assert isinstance(a_avoid["init"], float)  # 1.0 is not the int 1
    assert isinstance(a_avoid["range"][0], int) and isinstance(a_avoid["range"][1], float)


def test_unsetting_public_and_init_removes_them_from_the_document(signed_in):
    page = signed_in
    model_id = open_model(page)
    page.get_by_test_id("state-a_keep").click()
    panel = page.get_by_test_id("state-panel")
    expect(panel.get_by_label("Public")).to_be_checked()
    expect(panel.get_by_label("Init", exact=True)).to_have_value("1.0")
    panel.get_by_label("Public").uncheck()
    commit_field(panel, "Init", "")
    expect(page.get_by_test_id("state-a_keep")).not_to_contain_text("⇄")
    save(page, "a_keep private")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    a_keep = next(s for s in stored["states"] if s["name"] == "a_keep")
    assert "public" not in a_keep and "init" not in a_keep, a_keep


def test_renaming_a_state_renames_its_reads_writes_and_uses_in_code_and_nothing_similar(signed_in):
    page = signed_in
    model_id = open_model(page)
    _, before = head_document(page, model_id)
    page.get_by_test_id("state-dy").click()
    panel = page.get_by_test_id("state-panel")
    commit_field(panel, "Name", "y_error")
    expect(panel).to_have_attribute("aria-label", "state y_error")  # the selection follows
    expect(page.get_by_test_id("state-y_error")).to_be_visible()
    expect(page.get_by_test_id("state-dy")).to_have_count(0)
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")  # every use was renamed
    save(page, "dy is the y error")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    processors = {p["name"]: p for p in stored["processors"]}
    assert "dy" not in {s["name"] for s in stored["states"]}
    assert next(s for s in stored["states"] if s["name"] == "y_error")["unit"] == "m"
    assert processors["goal_line"]["writes"] == ["phi", "y_error", "corner_ahead", "corner_behind"]
    assert processors["keep_goal"]["reads"] == ["theta", "phi", "y_error"]
    assert "w_keep = -H * phi - y_error * u_keep * sinc(phi);" in processors["keep_goal"]["code"]
    assert "abs(y_error) < DISPLACED_DY" in processors["position"]["code"]
    # dyo (dy is a prefix of it), DISPLACED_DY and the other processors' code are as they were.
    old = {p["name"]: p for p in before["processors"]}
    assert processors["odometry_home"]["code"] == old["odometry_home"]["code"]
    assert "float dyo = -odo_y;" in processors["odometry_home"]["code"]
    unchanged = {"goalie", "keep_goal_act", "ball_bearing"}
    assert all(processors[n] == old[n] for n in unchanged)
    assert not re.search(r"\bdy\b", str(stored["processors"]))


def test_renaming_a_processor_moves_its_layout_and_schedule_entry(signed_in):
    page = signed_in
    model_id = open_model(page)
    page.get_by_test_id("processor-goalie").click()
    panel = page.get_by_test_id("processor-panel")
    commit_field(panel, "Name", "keeper_fsm")
    expect(panel).to_have_attribute("aria-label", "processor keeper_fsm")
    expect(code_editor(page)).to_contain_text("static int mode = 0;")
    schedule = page.get_by_test_id("schedule")
    expect(schedule.get_by_role("button", name="keeper_fsm")).to_be_visible()
    expect(schedule.get_by_role("button", name="goalie", exact=True)).to_have_count(0)
    expect(page.get_by_test_id("check-verdict")).to_have_text("ok")
    node = page.get_by_test_id("processor-keeper_fsm")
    expect(node).to_be_visible()
    commit_field(panel, "Doc", "The goal keeper's finite state machine.", key="Control+Enter")
    save(page, "goalie is keeper_fsm")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    head, stored = head_document(page, model_id)
    names = [p["name"] for p in stored["processors"]]
    assert "goalie" not in names and names[4] == "keeper_fsm"
    keeper = stored["processors"][4]
    assert keeper["behavior"] == "goalie"  # a behavior is a name of its own
    assert keeper["doc"] == "The goal keeper's finite state machine."
    assert stored["layout"]["keeper_fsm"] == [340, 200] and "goalie" not in stored["layout"]
    check = page.request.get(f"/api/models/{model_id}/revisions/{head}").json()["check"]
    assert "keeper_fsm" in [entry["processor"] for entry in check["schedule"]], check


def test_a_taken_or_invalid_name_is_refused_and_nothing_changes(signed_in):
    page = signed_in
    open_model(page)
    page.get_by_test_id("processor-goalie").click()
    panel = page.get_by_test_id("processor-panel")
    for name, why in [
        ("keep_goal", "keep_goal is taken"),  # another processor
        ("phi", "phi is taken"),  # a state
        ("ir", "ir is taken"),  # a sensor of the platform
        ("2nd", "2nd is not a name"),
        ("superposition", "superposition names the generated last step"),
        ("mates", "mates is a keyword"),
        ("wrap_angle", "wrap_angle is a function"),  # of the platform
    ]:
        commit_field(panel, "Name", name)
        expect(panel.get_by_role("alert")).to_contain_text(why)
    expect(panel).to_have_attribute("aria-label", "processor goalie")
    expect(page.get_by_test_id("processor-goalie")).to_be_visible()
    page.get_by_test_id("state-phi").click()
    state = page.get_by_test_id("state-panel")
    commit_field(state, "Name", "theta")
    expect(state.get_by_role("alert")).to_have_text("theta is taken")
    commit_field(state, "Name", "PI")
    expect(state.get_by_role("alert")).to_contain_text("PI is a built-in constant")
    commit_field(state, "Name", "sin")
    expect(state.get_by_role("alert")).to_have_text("sin is a function")
    expect(page.get_by_test_id("state-phi")).to_be_visible()
    expect(page.get_by_test_id("base")).not_to_contain_text("unsaved changes")  # the draft is as loaded


def test_renaming_a_public_state_renames_the_mates_reads_and_leaves_comments(signed_in):
    page = signed_in
    model_id = open_model(page)
    base, document = head_document(page, model_id)
    extra = "float best = max(mates.a_keep); // the a_keep of the best mate\n"
    processors = [
        {**p, "reads": [*p["reads"], "mates.a_keep"], "code": extra + p["code"]}
        if p["name"] == "goalie"
        else p
        for p in document["processors"]
    ]
    mine = page.request.post(
        f"/api/models/{model_id}/revisions",
        data={"base": base, "document": {**document, "processors": processors}, "message": "mates"},
    )
    assert mine.status == 201, mine.text()
    page.reload()
    expect(page.get_by_test_id("live-status")).to_have_text("live")
    page.get_by_test_id("state-a_keep").click()
    commit_field(page.get_by_test_id("state-panel"), "Name", "a_guard")
    expect(page.get_by_test_id("state-panel")).to_have_attribute("aria-label", "state a_guard")
    expect(page.get_by_test_id("check-verdict")).to_have_text(re.compile("^ok"))
    save(page, "a_keep is a_guard")
    expect(page.get_by_role("status")).to_contain_text("saved as revision")
    _, stored = head_document(page, model_id)
    processors = {p["name"]: p for p in stored["processors"]}
    assert processors["goalie"]["reads"][-1] == "mates.a_guard"
    assert processors["goalie"]["code"].startswith(
        "float best = max(mates.a_guard); // the a_keep of the best mate\n"
    )
    assert processors["keep_goal_act"]["writes"] == ["a_guard"]
    assert processors["keep_goal_act"]["code"] == "a_guard' = (-a_guard + f_keep) / GAMMA;\n"
    assert next(s for s in stored["states"] if s["name"] == "a_guard")["public"] is True
