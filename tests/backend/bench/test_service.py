"""`dd-designer bench service`: a short run of its fan-out and request figures against a real
service in a child process (the figures themselves depend on the machine)."""

from __future__ import annotations

import pytest
import yaml

from backend.bench.fanout import fanout
from backend.bench.server import Service, percentile
from backend.bench.service import requests
from tests.backend.conftest import examples_dir


def test_percentile_is_nearest_rank():
    assert percentile([4, 1, 3, 2], 50) == 2
    assert percentile(list(range(1, 101)), 99) == 99
    assert percentile([7.0], 99) == 7.0


@pytest.mark.slow
def test_a_short_fanout_and_request_round_deliver_every_frame_and_figure():
    with Service() as service:
        figures = fanout(service, clients=2, seconds=1.0, hz=50)
        keeper = yaml.safe_load((examples_dir() / "goalkeeper.yaml").read_text())
        rows = requests(service, "keeper", keeper, 2)
    assert figures["frames"] == 50 and figures["received_per_client"] == [50, 50]
    assert (
        figures["dropped_per_client"] == [0, 0] and figures["unaccounted_frames"] == 0 and figures["in_order"]
    )
    assert 0 < figures["latency_p50_ms"] <= figures["latency_p99_ms"] <= figures["latency_max_ms"]
    assert figures["robots"] == 8
    assert [r["operation"] for r in rows] == ["save", "load", "validate", "live edit"]
    assert all(r["n"] >= 2 and 0 < r["median_ms"] <= r["p99_ms"] for r in rows)
