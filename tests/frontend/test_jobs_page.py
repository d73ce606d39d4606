"""The jobs page of a model (frontend/src/jobs/) in a real browser against the real service, with
real jobs on the service's worker processes: generated files listed, shown and downloaded, the
diagnostics of a model with an error, a long simulation cancelled from the list, parameters the
service refuses, a C++ build, a simulation's metrics and a benchmark's intervals."""

from __future__ import annotations

import copy
import io
import re
import zipfile

from playwright.sync_api import expect

JOB_MS = 30_000  # a job on a shared machine: the checker, the generator, a compile, a simulation


def model_id(page, name="goalkeeper") -> int:
    response = page.request.get("/api/models")
    assert response.ok, response.text()
    return next(m["id"] for m in response.json() if m["name"] == name)


def open_jobs(page, name="goalkeeper") -> int:
    """The model's jobs page, with the start form ready (its revisions read); answers the model's id."""
    mid = model_id(page, name)
    page.goto(f"/#/models/{mid}/jobs")
    expect(page.get_by_role("button", name=re.compile("^Start"))).to_be_enabled()
    return mid


def start(page, kind: str) -> int:
    """Press start for a `kind` job with the form as it is; answers the new job's id from the URL."""
    page.get_by_role("button", name=f"Start {kind}").click()
    expect(page).to_have_url(re.compile(r"#/models/\d+/jobs/\d+$"))
    return int(page.url.rsplit("/", 1)[1])


def job(page, job_id: int) -> dict:
    response = page.request.get(f"/api/jobs/{job_id}")
    assert response.ok, response.text()
    return response.json()


def test_generated_python_and_cpp_are_listed_shown_and_downloaded(signed_in):
    page = signed_in
    open_jobs(page)
    page.get_by_label("Kind").select_option("generate")
    targets = page.get_by_role("group", name="Targets")
    targets.get_by_label("python").check()  # ticking one target drops "all"
    targets.get_by_label("cpp").check()
    expect(targets.get_by_label("all")).not_to_be_checked()
    job_id = start(page, "generate")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    assert job(page, job_id)["params"] == {"targets": ["python", "cpp"]}

    files = page.get_by_test_id("artifacts")
    for name in ("goalkeeper.py", "goalkeeper.cpp", "goalkeeper.hpp", "main.cpp", "CMakeLists.txt"):
        expect(files.get_by_role("link", name=name, exact=True)).to_be_visible()
    expect(files.get_by_role("link", name="index.html")).to_have_count(0)  # docs were not asked for
    expect(page.get_by_test_id("generated-summary")).to_contain_text("for python, cpp")

    link = files.get_by_role("link", name="goalkeeper.py", exact=True)
    download = page.request.get(link.get_attribute("href"))
    assert download.ok, download.text()
    source = download.text()
    for processor in ("goal_line", "ball_bearing", "goalie", "keep_goal"):
        assert processor in source

    files.locator('[data-name="goalkeeper.py"]').get_by_role("button", name="show").click()
    shown = page.get_by_test_id("artifact-text")
    expect(shown).to_contain_text("keep_goal_act")
    expect(page.get_by_test_id("artifact-truncated")).to_have_count(0)  # 30 KB is shown whole

    archive = page.request.get(page.get_by_test_id("artifacts-zip").get_attribute("href"))
    assert archive.ok and archive.headers["content-type"] == "application/zip"
    names = zipfile.ZipFile(io.BytesIO(archive.body())).namelist()
    assert "goalkeeper.py" in names and "main.cpp" in names and "index.html" not in names


def broken_revision(page, mid: int) -> int:
    """A new head of the model whose goal_line code does not parse; answers its id."""
    detail = page.request.get(f"/api/models/{mid}").json()
    document = copy.deepcopy(detail["document"])
    processor = next(p for p in document["processors"] if p["name"] == "goal_line")
    processor["code"] = "phi = 0.0 +;\n"
    saved = page.request.post(
        f"/api/models/{mid}/revisions",
        data={"base": detail["revision"]["id"], "document": document, "message": "broken goal_line"},
    )
    assert saved.status == 201, saved.text()
    return saved.json()["id"]


def test_a_check_of_a_model_with_an_error_shows_the_diagnostics(signed_in):
    page = signed_in
    mid = model_id(page)
    revision = broken_revision(page, mid)
    open_jobs(page)
    page.get_by_label("Kind").select_option("check")
    picker = page.get_by_role("combobox", name="Revision", exact=True)
    expect(picker).to_have_value("")  # the head by default, as the service finds it when the job starts
    expect(picker.locator("option").first).to_have_text(f"head of main (now #{revision})")
    job_id = start(page, "check")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    assert job(page, job_id)["revision_id"] == revision
    expect(page.get_by_test_id("check-verdict")).to_contain_text("does not pass")
    expected = page.request.get(f"/api/models/{mid}/revisions/{revision}").json()["check"]["diagnostics"]
    errors = [d for d in expected if d["severity"] == "error"]
    assert errors
    rows = page.get_by_test_id("diagnostic")
    expect(rows).to_have_count(len(expected))
    row = rows.and_(page.locator(f'[data-code="{errors[0]["code"]}"]')).first
    expect(row).to_contain_text(errors[0]["code"])
    expect(row).to_contain_text("goal_line")
    expect(row).to_contain_text(errors[0]["message"])

    # a generate job of the same revision fails, and says why with the same diagnostics
    page.get_by_role("link", name="all jobs of this model").click()
    page.get_by_label("Kind").select_option("generate")
    start(page, "generate")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "failed", timeout=JOB_MS)
    expect(page.get_by_test_id("job-error")).to_contain_text("does not pass the checker")
    expect(page.get_by_test_id("diagnostic").first).to_contain_text(errors[0]["code"])
    assert "revision" not in job(page, int(page.url.rsplit("/", 1)[1]))["params"]

    # the revision before it, picked in the form, passes
    page.get_by_role("link", name="all jobs of this model").click()
    page.get_by_label("Kind").select_option("check")
    before = page.request.get(f"/api/models/{mid}/revisions/{revision}").json()["parent"]
    page.get_by_role("combobox", name="Revision", exact=True).select_option(str(before))
    job_id = start(page, "check")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    expect(page.get_by_test_id("check-verdict")).to_contain_text("The model passes the checker: 0 errors")
    assert job(page, job_id)["revision_id"] == before


def test_a_long_simulation_is_cancelled_from_the_list(signed_in):
    page = signed_in
    mid = open_jobs(page)
    page.get_by_label("Kind").select_option("simulate")
    page.get_by_label("Scenario").select_option("penalty")
    page.get_by_label("Seconds").fill("120")
    page.get_by_label("Speed").fill("1")
    expect(page.get_by_label("stream (watch it live)")).to_be_checked()
    job_id = start(page, "simulate")
    expect(page.get_by_test_id("watch-live")).to_have_attribute("href", f"#/monitor/job-{job_id}")
    page.get_by_role("link", name="all jobs of this model").click()
    expect(page).to_have_url(re.compile(rf"#/models/{mid}/jobs$"))
    row = page.get_by_test_id(f"job-{job_id}")
    expect(row).to_have_attribute("data-state", "running", timeout=JOB_MS)
    expect(row.get_by_role("progressbar")).to_be_visible()
    expect(row.get_by_test_id("job-message")).to_contain_text(re.compile(r"cycle \d+ of 6000"))
    expect(row.get_by_role("link", name="watch live")).to_have_attribute("href", f"#/monitor/job-{job_id}")
    row.get_by_role("button", name=f"cancel job {job_id}").click()
    expect(row).to_have_attribute("data-state", "cancelled")
    expect(row.get_by_role("button", name=f"cancel job {job_id}")).to_have_count(0)
    ended = job(page, job_id)
    assert ended["state"] == "cancelled" and ended["error"] == "cancelled by ada"
    row.get_by_role("link", name=f"#{job_id}").click()
    expect(page.get_by_test_id("job-error")).to_have_text("cancelled by ada")


def test_refused_parameters_name_their_field(signed_in):
    page = signed_in
    mid = open_jobs(page)
    page.get_by_label("Kind").select_option("simulate")
    page.get_by_label("Seconds").fill("-1")
    page.get_by_role("button", name="Start simulate").click()
    refusal = page.get_by_test_id("start-error")
    expect(refusal).to_contain_text("seconds: Input should be greater than 0")
    expect(refusal).to_have_attribute("data-field", "seconds")
    expect(page.get_by_label("Seconds")).to_have_attribute("aria-invalid", "true")

    page.get_by_label("Kind").select_option("generate")
    page.get_by_role("group", name="Targets").get_by_label("all").uncheck()
    page.get_by_role("button", name="Start generate").click()
    expect(refusal).to_contain_text("targets: List should have at least 1 item")
    expect(refusal).to_have_attribute("data-field", "targets")
    expect(page).to_have_url(re.compile(rf"#/models/{mid}/jobs$"))  # nothing started, we stay
    assert page.request.get(f"/api/models/{mid}/jobs").json() == []
    expect(page.get_by_text("No jobs yet.")).to_be_visible()

    page.goto(f"/#/models/{mid}/jobs/999")
    expect(page.get_by_test_id("job-error")).to_have_text("Job 999 cannot be read: no job 999")


def test_a_build_shows_its_compile_times_and_binaries(signed_in):
    page = signed_in
    open_jobs(page)
    page.get_by_label("Kind").select_option("build")
    job_id = start(page, "build")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    seconds = job(page, job_id)["result"]["compile_s"]
    compile_times = page.get_by_test_id("compile-seconds")
    expect(compile_times).to_contain_text(f"compile robot{seconds['robot']:.1f} s")
    expect(compile_times).to_contain_text(f"compile libmodel.so{seconds['libmodel.so']:.1f} s")
    files = page.get_by_test_id("artifacts")
    expect(files.get_by_role("link", name="robot", exact=True)).to_be_visible()
    library = page.request.get(files.get_by_role("link", name="libmodel.so").get_attribute("href"))
    assert library.body()[:4] == b"\x7fELF"
    expect(files.get_by_role("button", name="show")).to_have_count(0)  # binaries are not shown as text


def test_a_simulation_shows_its_metrics_and_the_list_its_jobs_newest_first(signed_in):
    page = signed_in
    mid = open_jobs(page)
    page.get_by_label("Kind").select_option("simulate")
    page.get_by_label("Seconds").fill("12")
    page.get_by_label("Seed").fill("3")
    page.get_by_label("stream (watch it live)").uncheck()
    job_id = start(page, "simulate")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    metrics = job(page, job_id)["result"]
    assert metrics["shots"]["total"] > 0
    expect(page.get_by_test_id("shots-total")).to_have_text(str(metrics["shots"]["total"]))
    expect(page.get_by_test_id("shots-on-target")).to_have_text(str(metrics["shots"]["on_target"]))
    expect(page.get_by_test_id("shots-saved")).to_have_text(str(metrics["shots"]["saved"]))
    expect(page.get_by_test_id("shots-goals")).to_have_text(str(metrics["shots"]["goals"]))
    expect(page.get_by_test_id("realtime-factor")).to_have_text(f"{metrics['realtime_factor']:.1f}")
    expect(page.get_by_test_id("watch-live")).to_have_count(0)  # not streamed
    expect(page.get_by_test_id("artifacts").get_by_role("link", name="metrics.json")).to_be_visible()

    page.get_by_role("link", name="all jobs of this model").click()
    page.get_by_label("Kind").select_option("check")
    check_id = start(page, "check")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    page.goto(f"/#/models/{mid}/jobs")
    rows = page.get_by_test_id("jobs").locator("tbody tr")
    expect(rows).to_have_count(2)
    expect(rows.nth(0)).to_have_attribute("data-testid", f"job-{check_id}")
    expect(rows.nth(0)).to_contain_text("check")
    expect(rows.nth(1)).to_contain_text("simulate")
    expect(rows.nth(1)).to_have_attribute("data-state", "succeeded")


def test_a_benchmark_shows_means_and_intervals_of_both_revisions(signed_in):
    page = signed_in
    mid = model_id(page)
    head = page.request.get(f"/api/models/{mid}").json()["revision"]["id"]
    open_jobs(page)
    page.get_by_label("Kind").select_option("benchmark")
    expect(page.get_by_role("combobox", name="Against")).to_have_value(str(head))  # the only revision
    page.get_by_label("Seconds").fill("10")
    page.get_by_label("Seeds").fill("3")
    job_id = start(page, "benchmark")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    result = job(page, job_id)["result"]
    assert result["seeds"] == [0, 1, 2]
    table = page.get_by_test_id("benchmark")
    expect(table.locator("thead")).to_contain_text(f"revision #{head}")
    expect(table.locator("thead")).to_contain_text(f"against #{head}")
    # The page shows the service's figures (their arithmetic is tested in tests/backend/api/routes/test_jobs.py).
    rates = [m["shots"]["saved"] / m["shots"]["on_target"] for m in result["runs"]["revision"]]
    figure = result["summary"]["revision"]["metrics"]["save rate (saved / on target)"]
    assert figure["values"] == rates
    (low, high), mean = figure["ci95"], figure["mean"]
    save_rate = table.get_by_role("row", name=re.compile(r"^save rate \(saved"))
    expect(save_rate.get_by_role("cell").first).to_have_text(f"{mean:.3f} [{low:.3f}, {high:.3f}]")
    # Both sides are the same revision: the seed-by-seed difference is exactly 0.
    expect(save_rate.get_by_role("cell").last).to_have_text("0.000 [0.000, 0.000]")


def test_a_long_text_file_is_shown_up_to_its_first_200_kb(signed_in):
    page = signed_in
    mid = model_id(page)
    detail = page.request.get(f"/api/models/{mid}").json()
    document = copy.deepcopy(detail["document"])
    for processor in document["processors"][:5]:  # 300 KB of comments, which the documentation shows
        processor["code"] += "// a long story\n" * 3_900
    saved = page.request.post(
        f"/api/models/{mid}/revisions",
        data={"base": detail["revision"]["id"], "document": document, "message": "long doc"},
    )
    assert saved.status == 201, saved.text()
    open_jobs(page)
    page.get_by_label("Kind").select_option("generate")
    targets = page.get_by_role("group", name="Targets")
    targets.get_by_label("docs").check()
    job_id = start(page, "generate")
    expect(page.get_by_test_id("job-page")).to_have_attribute("data-state", "succeeded", timeout=JOB_MS)
    model_md = next(a for a in job(page, job_id)["artifacts"] if a["name"] == "model.md")
    assert model_md["size"] > 300_000
    page.get_by_test_id("artifacts").locator('[data-name="model.md"]').get_by_role(
        "button", name="show"
    ).click()
    expect(page.get_by_test_id("artifact-truncated")).to_contain_text("The first 200.0 KB of")
    shown = page.get_by_test_id("artifact-text").locator("pre")
    expect(shown).to_contain_text("// a long story")
    length = shown.evaluate("pre => new TextEncoder().encode(pre.textContent).length")
    assert 200 * 1024 - 4 <= length <= 200 * 1024
