"""Team review in a real browser against the real service: the history of a model's revisions,
the structural diff of two of them, comments anchored to what they are about, and verdicts."""

from __future__ import annotations

import copy
import re

from playwright.sync_api import expect

from backend.crud import users
from tests.frontend.conftest import PASSWORD, TIMEOUT_MS

OLD_LINE = "dy = 0.5 * (ir[6] + ir[7]) * cos(phi) + IR_OFFSET - Y_REF;"
NEW_LINE = "dy = 0.5 * (ir[6] + ir[7]) * cos(phi) + IR_OFFSET - Y_REF - 0.01;"


def model_id(page, name="goalkeeper"):
    response = page.request.get("/api/models")
    assert response.ok, response.text()
    return next(m["id"] for m in response.json() if m["name"] == name)


def head_document(page, mid):
    response = page.request.get(f"/api/models/{mid}")
    assert response.ok, response.text()
    detail = response.json()
    return detail["revision"]["id"], detail["document"]


def save(page, mid, base, document, message):
    response = page.request.post(
        f"/api/models/{mid}/revisions", data={"base": base, "document": document, "message": message}
    )
    assert response.status == 201, response.text()
    return response.json()["id"]


def change_behavior(document):
    """The goal line filter's second line, the heading gain H (2.0 to 2.5), and one more state."""
    changed = copy.deepcopy(document)
    goal_line = next(p for p in changed["processors"] if p["name"] == "goal_line")
    assert OLD_LINE in goal_line["code"]
    goal_line["code"] = goal_line["code"].replace(OLD_LINE, NEW_LINE)
    changed["parameters"]["H"] = 2.5
    changed["states"].append({"name": "f_spare", "class": "activation", "doc": "for a fourth behavior"})
    return changed


def move_nodes(document):
    moved = copy.deepcopy(document)
    moved["layout"]["goal_line"] = [90, 70]
    moved["layout"]["goalie"] = [360, 210]
    return moved


def review(page, mid, *revisions):
    page.goto("/#/models/" + "/".join(str(part) for part in (mid, "review", *revisions)))
    expect(page.get_by_test_id("review-page")).to_be_visible()


def changed_goalkeeper(page):
    """The goalkeeper with a behavior change on top of the seeded revision: (model, seeded, changed)."""
    mid = model_id(page)
    seeded, document = head_document(page, mid)
    changed = save(page, mid, seeded, change_behavior(document), "tune the goal line and H")
    return mid, seeded, changed


def test_the_history_lists_the_revisions_and_the_diff_shows_exactly_what_changed(signed_in):
    page = signed_in
    mid, seeded, changed = changed_goalkeeper(page)
    _, document = head_document(page, mid)
    moved = save(page, mid, changed, move_nodes(document), "tidy the graph")

    review(page, mid)
    history = page.get_by_test_id("history")
    expect(history.locator("tbody tr")).to_have_count(3)
    row = history.get_by_test_id(f"revision-{changed}")
    for text in ("tune the goal line and H", "ada", "main"):
        expect(row).to_contain_text(text)
    # Nothing writes the new activation: the checker's error is stored with the revision.
    expect(row.get_by_test_id("check-cell")).to_have_text("errors")
    expect(history.get_by_test_id(f"revision-{seeded}").get_by_test_id("check-cell")).to_have_text("ok")
    expect(row.get_by_test_id("review-cell")).to_have_text("open")
    expect(history.get_by_test_id(f"revision-{moved}")).to_contain_text("head")

    # The head against its parent: a layout-only change.
    expect(page.get_by_test_id("compare-head")).to_contain_text(f"revision {moved}")
    expect(page.get_by_test_id("compare-base")).to_contain_text(f"revision {changed}")
    expect(page.get_by_test_id("diff-summary")).to_have_attribute("data-layout-only", "true")
    expect(page.get_by_test_id("diff-summary")).to_contain_text("Layout only")
    expect(page.get_by_test_id("processors-diff")).to_have_count(0)

    # The behavior change against the seeded revision, picked from the history by its number.
    history.get_by_role("link", name=str(changed), exact=True).click()
    expect(page).to_have_url(re.compile(rf"#/models/{mid}/review/{changed}$"))
    expect(page.get_by_test_id("compare-base")).to_contain_text(f"revision {seeded}")
    expect(page.get_by_test_id("compare-base")).to_contain_text("check ok")
    expect(page.get_by_test_id("compare-head")).to_contain_text("check 1 error")
    summary = page.get_by_test_id("diff-summary")
    expect(summary).to_have_attribute("data-layout-only", "false")
    processors = page.get_by_test_id("processors-diff").locator("article")
    expect(processors).to_have_count(1)
    goal_line = page.get_by_test_id("processor-goal_line")
    expect(goal_line).to_have_attribute("data-status", "changed")
    expect(goal_line.get_by_test_id("line-del")).to_have_count(1)
    expect(goal_line.get_by_test_id("line-del")).to_contain_text(OLD_LINE)
    expect(goal_line.get_by_test_id("line-add")).to_have_count(1)
    expect(goal_line.get_by_test_id("line-add")).to_contain_text(NEW_LINE)
    expect(goal_line.get_by_test_id("line-add")).to_have_css("background-color", "rgb(230, 255, 236)")
    parameters = page.get_by_test_id("parameters-diff").locator("tbody tr")
    expect(parameters).to_have_count(1)
    h = page.get_by_test_id("parameter-H")
    expect(h.locator("td").nth(1)).to_have_text("2.0")  # a float stays a float
    expect(h.locator("td").nth(2)).to_have_text("2.5")
    expect(page.get_by_test_id("states-diff").locator("article")).to_have_count(1)
    spare = page.get_by_test_id("state-f_spare")
    expect(spare).to_have_attribute("data-status", "added")
    expect(spare).to_contain_text("activation")
    expect(page.get_by_test_id("layout-changed")).to_have_count(0)

    # Any two revisions: the seeded one against the head has both changes.
    history.get_by_label(f"head {moved}").click()
    expect(page).to_have_url(re.compile(rf"#/models/{mid}/review/{seeded}/{moved}$"))
    expect(history.get_by_label(f"head {moved}")).to_be_checked()
    expect(history.get_by_label(f"base {seeded}")).to_be_checked()
    expect(page.get_by_test_id("compare-head")).to_contain_text(f"revision {moved}")
    expect(page.get_by_test_id("layout-changed")).to_be_visible()
    expect(page.get_by_test_id("parameter-H").locator("td").nth(2)).to_have_text("2.5")


def test_a_revision_saved_meanwhile_shows_on_refresh(signed_in):
    page = signed_in
    mid, _seeded, changed = changed_goalkeeper(page)
    review(page, mid)
    expect(page.get_by_test_id("compare-head")).to_contain_text(f"revision {changed}")
    _, document = head_document(page, mid)
    moved = save(page, mid, changed, move_nodes(document), "tidy the graph")
    page.get_by_role("button", name="Refresh").click()
    expect(page.get_by_test_id(f"revision-{moved}")).to_contain_text("tidy the graph")
    expect(page.get_by_test_id("compare-head")).to_contain_text(f"revision {moved}")
    expect(page.get_by_test_id("diff-summary")).to_have_attribute("data-layout-only", "true")


def test_the_history_of_one_branch(signed_in):
    page = signed_in
    mid, seeded, _changed = changed_goalkeeper(page)
    _, document = head_document(page, mid)
    response = page.request.post(
        f"/api/models/{mid}/revisions",
        data={"base": seeded, "document": move_nodes(document), "message": "try", "branch": "experiment"},
    )
    assert response.status == 201, response.text()
    tried = response.json()["id"]
    review(page, mid)
    history = page.get_by_test_id("history")
    expect(history.locator("tbody tr")).to_have_count(3)
    history.get_by_label("Branch").select_option("experiment")
    expect(history.locator("tbody tr")).to_have_count(1)
    expect(history.get_by_test_id(f"revision-{tried}")).to_contain_text("experiment head")
    history.get_by_role("link", name=str(tried), exact=True).click()
    expect(page.get_by_test_id("compare-base")).to_contain_text(f"revision {seeded}")
    expect(page.get_by_test_id("state-f_spare")).to_have_attribute("data-status", "added")
    expect(page.get_by_test_id("layout-changed")).to_be_visible()


def test_a_broken_connection_says_so(signed_in):
    page = signed_in
    mid, _seeded, changed = changed_goalkeeper(page)
    page.route("**/api/models/*/diff*", lambda route: route.abort())
    review(page, mid, changed)
    expect(page.get_by_test_id("review-error")).to_have_text(
        "The comparison cannot be loaded: the service cannot be reached"
    )
    expect(page.get_by_test_id(f"revision-{changed}")).to_be_visible()  # the history still is there


def test_a_comment_on_a_processor_and_one_on_a_code_line_show_where_they_belong(signed_in):
    page = signed_in
    mid, _seeded, changed = changed_goalkeeper(page)
    review(page, mid, changed)
    goal_line = page.get_by_test_id("processor-goal_line")
    goal_line.get_by_role("button", name="Comment on processor goal_line").click()
    goal_line.get_by_label("Comment on processor goal_line").fill("why a centimetre?")
    goal_line.get_by_role("button", name="Post comment").click()
    comment = goal_line.get_by_test_id("comment")
    expect(comment).to_have_count(1)
    expect(comment).to_contain_text("why a centimetre?")
    expect(comment).to_contain_text("ada")

    code = page.get_by_test_id("code-diff-goal_line")
    code.get_by_test_id("line-add").get_by_role("button").click()  # its line number
    code.get_by_label("Comment on processor goal_line, line 2").fill("Y_REF would be clearer")
    code.get_by_role("button", name="Post comment").click()
    expect(code.get_by_test_id("comment")).to_contain_text("Y_REF would be clearer")
    expect(code.get_by_test_id("comment")).to_contain_text("line 2")
    expect(page.get_by_test_id("comments").get_by_test_id("comment")).to_have_count(0)

    stored = page.request.get(f"/api/models/{mid}/revisions/{changed}/comments").json()
    assert [(c["body"], c["processor"], c["line"], c["author"]) for c in stored] == [
        ("why a centimetre?", "goal_line", None, "ada"),
        ("Y_REF would be clearer", "goal_line", 2, "ada"),
    ]
    page.reload()  # read back from the service, in their places
    expect(page.get_by_test_id("processor-goal_line").get_by_test_id("comment")).to_have_count(2)


def test_a_comment_on_an_unchanged_state_goes_to_the_panel(signed_in):
    page = signed_in
    mid, _seeded, changed = changed_goalkeeper(page)
    review(page, mid, changed)
    panel = page.get_by_test_id("comments")
    panel.get_by_label("Comment anchor").select_option("state:a_keep")
    panel.get_by_label("Comment on state a_keep").fill("keep the init at 1.0")
    panel.get_by_role("button", name="Post comment").click()
    expect(panel.get_by_test_id("comment")).to_contain_text("on state a_keep")
    # A line the processor's code does not have: the service's reason, and nothing stored.
    panel.get_by_label("Comment anchor").select_option("processor:goalie")
    panel.get_by_label("Code line").fill("99")
    panel.get_by_label("Comment on processor goalie, line 99").fill("this line?")
    panel.get_by_role("button", name="Post comment").click()
    expect(panel.get_by_test_id("comment-error")).to_contain_text("processor 'goalie' has")
    stored = page.request.get(f"/api/models/{mid}/revisions/{changed}/comments").json()
    assert [(c["body"], c["state"], c["processor"]) for c in stored] == [
        ("keep the init at 1.0", "a_keep", None)
    ]


def test_approving_a_revision_shows_and_stores_the_verdict(signed_in):
    page = signed_in
    mid, _seeded, changed = changed_goalkeeper(page)
    review(page, mid)
    verdict = page.get_by_test_id("verdict")
    expect(verdict.get_by_test_id("review-state")).to_have_text("open")
    expect(verdict.get_by_test_id("review-by")).to_have_text("no verdict yet")
    verdict.get_by_label("Verdict comment").fill("looks right")
    verdict.get_by_role("button", name="Approve").click()
    expect(verdict.get_by_test_id("review-state")).to_have_text("approved")
    expect(verdict.get_by_test_id("review-by")).to_contain_text("set by ada")
    expect(verdict).to_contain_text("looks right")
    expect(page.get_by_test_id(f"revision-{changed}").get_by_test_id("review-cell")).to_have_text("approved")
    stored = page.request.get(f"/api/models/{mid}/revisions/{changed}/review").json()
    assert stored["state"] == "approved"
    assert [(r["reviewer"], r["comment"]) for r in stored["history"]] == [("ada", "looks right")]

    verdict.get_by_role("button", name="Request changes").click()
    expect(verdict.get_by_test_id("review-state")).to_have_text("changes requested")
    page.reload()
    expect(page.get_by_test_id("review-state")).to_have_text("changes requested")


def test_a_viewer_is_refused_a_verdict_and_a_comment_with_the_services_reason(signed_in, browser, service):
    page = signed_in
    mid, _seeded, changed = changed_goalkeeper(page)
    with service.db.session(write=True) as session:
        users.create_user(session, "vic", PASSWORD)
    member = page.request.put(f"/api/models/{mid}/members/vic", data={"role": "viewer"})
    assert member.ok, member.text()

    context = browser.new_context(base_url=service.http, viewport={"width": 1400, "height": 900})
    context.set_default_timeout(TIMEOUT_MS)
    try:
        viewer = context.new_page()
        errors: list[str] = []
        viewer.on("pageerror", lambda error: errors.append(str(error)))
        login = viewer.request.post("/api/auth/login", data={"username": "vic", "password": PASSWORD})
        assert login.ok, login.text()
        review(viewer, mid)
        expect(viewer.get_by_test_id("user")).to_have_text("vic")
        verdict = viewer.get_by_test_id("verdict")
        expect(verdict).to_contain_text("yours is viewer")
        verdict.get_by_role("button", name="Approve").click()
        expect(verdict.get_by_test_id("verdict-error")).to_contain_text(
            "your role (viewer) may not review on this model"
        )
        expect(verdict.get_by_test_id("review-state")).to_have_text("open")
        panel = viewer.get_by_test_id("comments")
        panel.get_by_label("Comment on the revision").fill("I would like to")
        panel.get_by_role("button", name="Post comment").click()
        expect(panel.get_by_test_id("comment-error")).to_contain_text("your role (viewer) may not comment")
        expect(panel.get_by_label("Comment on the revision")).to_have_value("I would like to")
        assert not errors, f"the viewer's page raised: {errors}"
    finally:
        context.close()
    assert page.request.get(f"/api/models/{mid}/revisions/{changed}/review").json()["state"] == "open"
    assert page.request.get(f"/api/models/{mid}/revisions/{changed}/comments").json() == []


def test_an_unknown_revision_says_which_one_is_missing(signed_in):
    page = signed_in
    mid = model_id(page)
    review(page, mid, 999, 1000)
    missing = page.get_by_test_id("review-missing")
    expect(missing).to_contain_text("Revision 999 is missing")
    expect(missing).to_contain_text("Revision 1000 is missing")
    expect(missing).to_contain_text(f"no revision 1000 of model {mid}")
    expect(page.get_by_test_id("history").locator("tbody tr")).to_have_count(1)  # still there to pick from
    seeded = page.request.get(f"/api/models/{mid}").json()["head"]
    review(page, mid, seeded)
    expect(page.get_by_test_id("diff-summary")).to_have_text(
        f"Revision {seeded} is the first of the model: it has no parent to compare with."
    )
    review(page, mid, "latest")
    expect(page.get_by_test_id("review-missing")).to_contain_text("“latest” is not a revision number")
    page.goto(f"/#/models/{mid + 1000}/review")
    expect(page.get_by_role("alert")).to_contain_text(f"no model {mid + 1000}")
