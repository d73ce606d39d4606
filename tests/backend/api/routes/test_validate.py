"""POST /api/validate answers what `dd-designer check --json` prints; saves store the same answer."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
from concurrent.futures import ThreadPoolExecutor

import pytest
import yaml

import codegen.check
from backend.checking import CHECKER_CRASH
from backend.core.config import REPO_ROOT

EXAMPLES = sorted(REPO_ROOT.glob("examples/*.yaml"))
DIAGNOSTIC_KEYS = {"severity", "code", "message", "processor", "state", "line", "column"}


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_validate_matches_check_json(admin, path):
    document = yaml.safe_load(path.read_text())
    answer = admin.post("/api/validate", json={"document": document})
    assert answer.status_code == 200
    cli = subprocess.run(
        [sys.executable, "-m", "backend", "check", str(path), "--json"],
        capture_output=True,
        text=True,
        cwd=REPO_ROOT,
        timeout=60,
    )
    assert answer.json() == json.loads(cli.stdout)
    assert answer.json()["ok"] is True, answer.json()["diagnostics"]
    assert all(set(entry) == {"processor", "kind", "level"} for entry in answer.json()["schedule"])


def test_a_bad_document_is_a_200_with_diagnostics(admin):
    answer = admin.post(
        "/api/validate", json={"document": {"dd": 1, "name": "x", "processors": [{"kind": "?"}]}}
    )
    assert answer.status_code == 200
    result = answer.json()
    assert result["ok"] is False
    assert result["diagnostics"] and all(set(d) == DIAGNOSTIC_KEYS for d in result["diagnostics"])


def test_saving_stores_the_same_answer_as_validate(admin):
    document = yaml.safe_load(EXAMPLES[0].read_text())
    validated = admin.post("/api/validate", json={"document": document}).json()
    created = admin.post("/api/models", json={"document": document}).json()
    assert created["check"] == validated
    assert created["revision"]["ok"] is validated["ok"]


def test_a_checker_crash_is_a_diagnostic_not_a_500(admin, monkeypatch):
    def crash(self, document, **kwargs):
        raise ZeroDivisionError("boom")

    monkeypatch.setattr(codegen.check.Checker, "check", crash)
    answer = admin.post("/api/validate", json={"document": {"name": "x"}})
    assert answer.status_code == 200
    [diagnostic] = answer.json()["diagnostics"]
    assert diagnostic["code"] == CHECKER_CRASH and "boom" in diagnostic["message"]
    saved = admin.post("/api/models", json={"document": {"name": "x"}})
    assert saved.status_code == 201 and saved.json()["revision"]["ok"] is False


def test_concurrent_checks_answer_as_sequential_ones(admin, monkeypatch):
    """A Checker keeps caches and its last run, so it serves one check at a time (backend/checking.py
    lends one per check). Every check here waits for a second one to start, so that checks overlap
    on every round; one Checker in two checks at once fails the test, whatever the answers say."""
    documents = [yaml.safe_load(p.read_text()) for p in EXAMPLES]
    documents.append({"dd": 1, "name": "broken", "processors": [{"name": "p", "kind": "sensor_filter"}]})
    expected = [admin.post("/api/validate", json={"document": d}).json() for d in documents]

    real = codegen.check.Checker.check
    partner = threading.Barrier(2, timeout=30)  # pairs of checks run at once
    lock, busy, shared = threading.Lock(), set(), []

    def overlapping(self, document, **kwargs):
        with lock:
            if id(self) in busy:
                shared.append(id(self))
            busy.add(id(self))
        try:
            partner.wait()
            return real(self, document, **kwargs)
        finally:
            with lock:
                busy.discard(id(self))

    monkeypatch.setattr(codegen.check.Checker, "check", overlapping)
    jobs = [i % len(documents) for i in range(48)]  # an even number: every check finds its partner
    with ThreadPoolExecutor(8) as pool:
        answers = list(
            pool.map(lambda i: admin.post("/api/validate", json={"document": documents[i]}).json(), jobs)
        )
    assert shared == [], "a Checker served two checks at once"
    for i, answer in zip(jobs, answers, strict=True):
        assert answer == expected[i]
