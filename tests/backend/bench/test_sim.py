"""`dd-designer bench sim --speed`: the figures and their split add up, for each controller target."""

import pytest

from backend.bench.sim import cpp_available, measure


@pytest.mark.parametrize("controller", ["python", "cpp"])
def test_speed_of_the_match_splits_a_cycle_into_its_parts(controller):
    if controller == "cpp" and not cpp_available():
        pytest.skip("no C++ controller wrapper")
    r = measure(controller, seconds=0.4)
    assert r["cycles"] == 20 and r["robots"] == 8 and r["laser_beams"] == 181
    for part in ("world_us", "sensors_us", "readings_us", "controllers_us"):
        assert r[part] > 0, part
    parts = r["world_us"] + r["sensors_us"] + r["readings_us"] + r["controllers_us"] + r["engine_us"]
    assert parts == pytest.approx(r["split_us_per_cycle"])
    assert r["native_teams"] == (2 if controller == "cpp" else 0)
    assert r["engine_us"] > 0
    assert r["realtime_factor"] == pytest.approx(20e3 / r["us_per_cycle"])
    assert r["cpu_s"] > 0 and r["realtime_factor_cpu"] == pytest.approx(0.4 / r["cpu_s"])
