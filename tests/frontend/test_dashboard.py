"""The monitoring dashboard (frontend/src/dashboard/) in a real browser against the real service:
a simulation job started from the form and watched to its end, a run pushed through /ws/ingest
with known values (bars, plot, window, drops, end), runs and jobs that do not exist, a job that
fails, parameters the service refuses."""

import re

import yaml
from playwright.sync_api import expect

from backend.core.config import REPO_ROOT as REPO
from backend.monitoring.source import MonitorSource
from tests.backend.live_server import token_for, wait_for
from tests.frontend.conftest import TIMEOUT_MS

KEEPER = {
    "name": "keeper",
    "team": "blue",
    "monitor": {
        "states": [
            {"name": "ball_angle", "class": "sensor"},
            {"name": "a_keep", "class": "activation"},
            {"name": "a_home", "class": "activation"},
            {"name": "u", "class": "actuator"},
            {"name": "w", "class": "actuator"},
        ]
    },
}
DESCRIPTION = {"cycle": 0.02, "robots": [KEEPER, {"name": "striker", "width": 2}]}


def frame(k: int, time: float, keeper: list[float]) -> dict:
    return {"cycle": k, "time": time, "states": [keeper, [float(k), 0.0]]}


def pushed_run(service, name: str) -> MonitorSource:
    """A run of our own on the service's ingest socket, described but without frames yet."""
    source = MonitorSource(f"{service.ws}/ws/ingest/{name}", token=token_for(service.db, f"pia-{name}"))
    source.describe(DESCRIPTION)
    return source


def test_a_simulation_started_from_the_form_streams_its_run_to_the_end(signed_in):
    page = signed_in
    page.goto("/#/monitor")
    page.get_by_label("Model").select_option(label="field_player")
    page.get_by_label("Scenario").select_option("penalty")
    page.get_by_label("Controller").select_option("python")
    page.get_by_label("Seconds").fill("4")
    page.get_by_label("Speed").fill("1")
    page.get_by_role("button", name="Start simulation").click()
    expect(page).to_have_url(re.compile(r"#/monitor/job-\d+$"))
    robot = page.get_by_test_id("robot-blue-0")
    # the field player's three behaviors: their f (which one is chosen) and their activations
    expect(robot.get_by_role("meter")).to_have_count(6, timeout=TIMEOUT_MS)
    expect(robot.get_by_test_id("plot")).to_have_attribute(
        "data-series", "f_go,f_push,f_avoid,a_go,a_push,a_avoid,u,w"
    )
    frames = page.get_by_test_id("run-frames")
    expect(frames).not_to_have_text("0")
    expect(frames).not_to_have_text(frames.inner_text())  # it counts on
    bars = robot.get_by_role("list", name="activations")
    values = bars.get_attribute("data-values")
    expect(bars).not_to_have_attribute("data-values", values, timeout=TIMEOUT_MS)  # the behaviors hand over
    expect(page.get_by_test_id("run-status")).to_have_text("ended", timeout=TIMEOUT_MS)
    expect(page.get_by_test_id("run-end")).to_have_text(re.compile(r"has ended after 200 frames"))
    expect(page.get_by_test_id("job-state")).to_have_text("succeeded", timeout=TIMEOUT_MS)


def test_a_pushed_run_shows_the_values_it_was_sent(signed_in, service):
    page = signed_in
    page.goto("/#/monitor")
    expect(page.get_by_text("No live runs.")).to_be_visible()
    source = pushed_run(service, "pushed")
    try:
        # the list is read again every few seconds
        link = page.get_by_test_id("runs").get_by_role("link", name="pushed")
        expect(link).to_be_visible(timeout=TIMEOUT_MS)
        link.click()
        expect(page).to_have_url(re.compile(r"#/monitor/pushed$"))
        keeper = page.get_by_test_id("robot-keeper")
        expect(page.get_by_test_id("robot-striker")).to_contain_text("no activations")
        expect(page.get_by_test_id("run-status")).to_have_text("live")
        # the page now watches: everything from here on reaches it
        source.frames([frame(k, k * 0.02, [0.1, 0.25, 0.75, 1.5, -0.5]) for k in range(10)])
        expect(page.get_by_test_id("run-frames")).to_have_text("10")
        expect(page.get_by_test_id("run-time")).to_have_text("0.18 s")
        expect(keeper.get_by_role("meter", name="a_keep")).to_have_attribute("aria-valuenow", "0.25")
        expect(keeper.get_by_role("meter", name="a_home")).to_have_attribute("aria-valuenow", "0.75")
        expect(keeper.get_by_test_id("series-u")).to_have_attribute("data-value", "1.5")
        expect(keeper.get_by_test_id("series-w")).to_have_attribute("data-value", "-0.5")
        plot = keeper.get_by_test_id("plot")
        expect(plot).to_have_attribute("data-series", "a_keep,a_home,u,w")
        expect(plot).to_have_attribute("data-points", "10")

        # a state picked is plotted too
        keeper.get_by_text("States plotted").click()
        keeper.get_by_role("checkbox", name="ball_angle").check()
        expect(plot).to_have_attribute("data-series", "a_keep,a_home,u,w,ball_angle")
        expect(keeper.get_by_test_id("series-ball_angle")).to_have_attribute("data-value", "0.1")

        # 60 frames half a second apart: the plot keeps the last 10 s of simulated time (21 frames)
        source.frames([frame(10 + k, 0.2 + k * 0.5, [0.0, 1.0, 0.0, 0.5, 2.0]) for k in range(60)])
        expect(page.get_by_test_id("run-frames")).to_have_text("70")
        expect(page.get_by_test_id("run-dropped")).to_have_text("0")  # 60 fit into the page's queue
        expect(plot).to_have_attribute("data-points", "21")
        expect(keeper.get_by_role("meter", name="a_keep")).to_have_attribute("aria-valuenow", "1")
        expect(keeper.get_by_role("list", name="activations")).to_have_attribute("data-values", "1 0")

        # a robot not on the field (null) has no values
        source.frames([{"cycle": 70, "time": 30.0, "states": [None, [1.0, 2.0]]}])
        expect(keeper).to_contain_text("not on the field")
        expect(keeper.get_by_role("meter", name="a_keep")).not_to_have_attribute(
            "aria-valuenow", re.compile(".")
        )
        expect(keeper.get_by_test_id("series-u")).to_have_attribute("data-value", "")

        # a burst of 800 frames in one message overflows the page's queue of 64 in the service:
        # 736 are dropped for it, and it is told so
        source.frames([frame(71 + k, 30.02 + k * 0.02, [0.0, 0.5, 0.5, 0.0, 0.0]) for k in range(800)])
        expect(page.get_by_test_id("run-frames")).to_have_text("871")
        expect(page.get_by_test_id("run-dropped")).to_have_text("736")
        expect(keeper.get_by_role("list", name="activations")).to_have_attribute("data-values", "0.5 0.5")
    finally:
        source.close()
    expect(page.get_by_test_id("run-status")).to_have_text("ended")
    expect(page.get_by_test_id("run-end")).to_have_text("The run pushed has ended after 871 frames.")


def test_a_run_that_does_not_exist_says_so_by_name_and_reconnect_finds_it_once_it_does(signed_in, service):
    page = signed_in
    page.goto("/#/monitor/job-999")  # the run of a job that does not exist either
    expect(page.get_by_test_id("run-error")).to_have_text("Run job-999: no live run job-999 (code 4404).")
    expect(page.get_by_test_id("job-status")).to_have_text("Job 999: no job 999")
    page.goto("/#/monitor/late")
    expect(page.get_by_role("alert")).to_have_text("Run late: no live run late (code 4404).")
    expect(page.get_by_test_id("run-status")).to_have_text("closed")
    source = pushed_run(service, "late")
    try:
        page.get_by_role("button", name="Reconnect").click()
        expect(page.get_by_test_id("robot-keeper")).to_be_visible()
        expect(page.get_by_role("alert")).to_have_count(0)
        expect(page.get_by_test_id("run-status")).to_have_text("live")
    finally:
        source.close()


def test_a_job_that_fails_shows_why(signed_in):
    page = signed_in
    broken = yaml.safe_load((REPO / "examples" / "goalkeeper.yaml").read_text())
    broken["processors"][0]["code"] = "phi = atan2(;\n"
    response = page.request.post("/api/models", data={"name": "broken", "document": broken})
    assert response.status == 201, response.text()
    page.goto("/#/monitor")
    page.get_by_label("Model").select_option(label="broken")
    page.get_by_label("Seconds").fill("2")
    page.get_by_role("button", name="Start simulation").click()
    expect(page).to_have_url(re.compile(r"#/monitor/job-\d+$"))
    expect(page.get_by_test_id("job-state")).to_have_text("failed", timeout=TIMEOUT_MS)
    expect(page.get_by_test_id("job-error")).to_contain_text("processor goal_line, line 1:13: E100")


def test_a_running_simulation_is_cancelled_from_its_run_view(signed_in):
    page = signed_in
    page.goto("/#/monitor")
    page.get_by_label("Model").select_option(label="goalkeeper")
    page.get_by_label("Seconds").fill("120")
    page.get_by_label("Speed").fill("1")
    page.get_by_role("button", name="Start simulation").click()
    expect(page.get_by_test_id("run-status")).to_have_text("live", timeout=TIMEOUT_MS)
    expect(page.get_by_test_id("run-frames")).not_to_have_text("0")
    page.get_by_role("button", name="Cancel job").click()
    expect(page.get_by_test_id("job-state")).to_have_text("cancelled", timeout=TIMEOUT_MS)
    expect(page.get_by_test_id("job-error")).to_have_text("cancelled by ada")
    expect(page.get_by_test_id("run-status")).to_have_text("ended")  # the job closed its stream
    expect(page.get_by_role("button", name="Cancel job")).to_have_count(0)


def test_bad_parameters_are_refused_naming_the_field(signed_in):
    page = signed_in
    page.goto("/#/monitor")
    expect(page.get_by_label("Model")).not_to_have_value("")
    page.get_by_label("Speed").fill("5000")  # the service allows at most 1000 times real time
    page.get_by_label("Speed").evaluate("input => input.removeAttribute('max')")
    page.get_by_role("button", name="Start simulation").click()
    expect(page.get_by_role("alert")).to_contain_text("params.speed")
    expect(page).to_have_url(re.compile(r"#/monitor$"))


def test_a_run_without_its_source_yet_waits_and_says_so_if_it_ends_before_it_starts(signed_in, service):
    page = signed_in
    hub = service.app.state.hub
    hub.open("quiet", source="job", with_key=True)  # as a simulation job opens its run
    page.goto("/#/monitor/quiet")
    expect(page.get_by_test_id("run-status")).to_have_text("waiting for the run to start")
    expect(page.get_by_test_id("run-frames")).to_have_text("0")
    wait_for(lambda: hub.get("quiet").subscribers)  # the page's socket is open before it subscribes
    hub.close_soon("quiet")  # as the run of a job that failed before streaming goes
    expect(page.get_by_test_id("run-end")).to_have_text("The run quiet ended before it started.")
    expect(page.get_by_test_id("run-status")).to_have_text("ended")
