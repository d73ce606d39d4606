from sim.bench import bench_world


def test_bench_world_reports_microseconds_per_cycle():
    report = bench_world(0.4)
    assert report["cycles"] == 20 and report["robots"] == 8 and report["laser_beams"] == 181
    assert report["physics_us"] > 0 and report["sensors_us"] > 0
    assert report["total_us"] >= report["physics_us"] + report["sensors_us"]
    assert report["realtime_factor"] > 0
