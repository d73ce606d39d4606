"""`dd-designer bench editor`: frame statistics, and a small model measured in real chromium."""

import pytest

from backend.bench.editor import CHROMIUM, FRONTEND, frame_figures, measure
from backend.bench.server import Service
from codegen.model.synthetic import synthetic_model


def test_frame_figures_count_the_long_frames():
    figures = frame_figures([16.0, 17.0, 16.5, 80.0])
    assert figures == {"n": 4, "median_ms": 16.5, "p95_ms": 80.0, "max_ms": 80.0, "long_frames": 1}
    assert frame_figures([])["n"] == 0


def test_a_small_model_is_opened_panned_and_dragged_in_chromium():
    if not (FRONTEND / "index.html").is_file() or not CHROMIUM.exists():
        pytest.fail("frontend/dist and chromium are needed: run `make frontend browser` (make test does)")
    document = synthetic_model(12)
    with Service() as service:
        created = service.http.post("/api/models", json={"name": "small", "document": document})
        created.raise_for_status()
        figures = measure(service, created.json()["id"], len(document["processors"]))
    assert figures["processors"] == len(document["processors"]) and figures["nodes"] > figures["processors"]
    assert figures["open_ms"] > 0
    for phase in ("open", "pan", "drag"):
        assert figures[phase]["n"] > 10, (phase, figures[phase])
