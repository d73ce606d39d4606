"""The shell of the browser IDE: signing in and out, the list of models, importing a file."""

import re

from playwright.sync_api import expect

from backend.core.config import REPO_ROOT as REPO
from tests.frontend.conftest import PASSWORD, USER


def test_signing_in_shows_the_seeded_models_and_signing_out_returns_to_the_form(page):
    page.goto("/")
    page.get_by_label("User").fill(USER)
    page.get_by_label("Password").fill("wrong")
    page.get_by_role("button", name="Sign in").click()
    expect(page.get_by_role("alert")).to_have_text("wrong user name or password")
    page.get_by_label("Password").fill(PASSWORD)
    page.get_by_role("button", name="Sign in").click()
    expect(page.get_by_test_id("user")).to_have_text(USER)
    models = page.get_by_test_id("models")
    for name in ("goalkeeper", "field_player", "standing_keeper"):
        expect(models.get_by_role("link", name=name)).to_be_visible()
    page.reload()  # the session cookie keeps the user signed in
    expect(page.get_by_test_id("user")).to_have_text(USER)
    page.get_by_role("button", name="Sign out").click()
    expect(page.get_by_role("button", name="Sign in")).to_be_visible()


def test_importing_a_model_file_opens_it_and_a_broken_file_is_refused_by_name(signed_in, tmp_path):
    page = signed_in
    broken = tmp_path / "broken.yaml"
    broken.write_text("dd: 1\nname: [unclosed\n")
    page.locator("input[type=file]").set_input_files(str(broken))
    expect(page.get_by_role("alert")).to_contain_text("broken.yaml")
    good = tmp_path / "tiny.yaml"
    good.write_text(
        (REPO / "examples" / "standing_keeper.yaml").read_text().replace("standing_keeper", "tiny")
    )
    page.locator("input[type=file]").set_input_files(str(good))
    expect(page).to_have_url(re.compile(r"#/models/\d+$"))
