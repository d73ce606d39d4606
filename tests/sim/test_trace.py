import numpy as np

from sim.trace import TraceWriter, read_trace, write_npz


def test_identical_arrays_give_identical_files(tmp_path):
    arrays = {"time": np.arange(5) * 0.02, "meta": np.array('{"a": 1}')}
    a, b = write_npz(tmp_path / "a.npz", arrays), write_npz(tmp_path / "b.npz", arrays)
    assert a.read_bytes() == b.read_bytes()


def test_a_trace_stopped_early_has_only_the_recorded_cycles(tmp_path):
    writer = TraceWriter(cycles=100, robots=2, widths=[3, 1], teams=2)
    for k in range(4):
        writer.record(
            k * 0.02, np.full((2, 3), k), np.zeros(4), [True, k < 2], [0, k], [[1.0, 2.0, 3.0], [k]]
        )
    path = writer.save(tmp_path / "t.npz", team_of_robot=[0, 1], meta={"scenario": {"seed": 3}})
    trace = read_trace(path)
    assert trace["time"].shape == (4,) and trace["poses"].shape == (4, 2, 3)
    assert trace["states"].shape == (4, 2, 3)
    assert trace["states"][3, 1, 0] == 3.0 and np.isnan(trace["states"][3, 1, 1:]).all()
    assert trace["state_width"].tolist() == [3, 1] and trace["active"][:, 1].tolist() == [
        True,
        True,
        False,
        False,
    ]
    assert trace["score"][:, 1].tolist() == [0, 1, 2, 3] and trace["meta"] == {"scenario": {"seed": 3}}
