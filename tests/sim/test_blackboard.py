import numpy as np
import pytest

from sim.blackboard import TeamBlackboard


def board(members=3, latency=0.0, loss=0.0, seed=0, stale=0.5):
    return TeamBlackboard(members, 0.02, latency, loss, np.random.default_rng(seed), stale)


def exchange(b, cycle, values):
    b.deliver(cycle)
    seen = [b.mates(r, cycle) for r in range(b.members)]
    for r, v in enumerate(values):
        if v is not None:
            b.publish(cycle, r, v)
    return seen


def test_messages_arrive_after_the_latency_rounded_to_cycles():
    b = board(latency=0.1)  # 5 cycles
    exchange(b, 0, [{"x": 1.0}, None, None])
    for cycle in range(1, 5):
        assert exchange(b, cycle, [None, None, None])[1] == {"x": []}
    seen = exchange(b, 5, [None, None, None])
    assert seen[1] == {"x": [1.0]} and seen[2] == {"x": [1.0]}
    assert seen[0] == {"x": []}  # not its own


def test_without_latency_values_arrive_in_the_next_cycle_in_mate_order():
    b = board()
    assert exchange(b, 0, [{"x": 0.0}, {"x": 1.0}, {"x": 2.0}]) == [{}, {}, {}]
    seen = exchange(b, 1, [None, None, None])
    assert seen == [{"x": [1.0, 2.0]}, {"x": [0.0, 2.0]}, {"x": [0.0, 1.0]}]


def test_lost_messages_follow_the_loss_probability_and_the_seed():
    def delivered(seed):
        b = board(members=2, loss=0.3, seed=seed, stale=0.02)
        got = 0
        for cycle in range(2000):
            seen = exchange(b, cycle, [{"x": float(cycle)}, None])
            got += bool(seen[1]["x"]) if cycle else 0
        return got

    assert delivered(1) == delivered(1)
    assert delivered(1) / 1999 == pytest.approx(0.7, abs=0.04)
    b = board(members=2, loss=1.0)
    exchange(b, 0, [{"x": 1.0}, None])
    for cycle in range(1, 10):
        assert exchange(b, cycle, [{"x": 1.0}, None])[1] == {"x": []}


def test_a_mate_whose_messages_stop_disappears_after_stale_seconds():
    b = board(members=2, stale=0.5)
    exchange(b, 0, [{"x": 7.0}, None])
    for cycle in range(1, 25):
        assert exchange(b, cycle, [None, None])[1] == {"x": [7.0]}
    assert exchange(b, 26, [None, None])[1] == {"x": []}


def test_leaving_and_joining():
    b = board()
    exchange(b, 0, [{"x": 0.0}, {"x": 1.0}, {"x": 2.0}])
    b.leave(2)
    seen = exchange(b, 1, [{"x": 0.0}, {"x": 1.0}, {"x": 2.0}])
    assert seen[0] == {"x": [1.0]} and seen[1] == {"x": [0.0]}
    assert seen[2] == {"x": []}
    b.join(2)
    exchange(b, 2, [{"x": 0.0}, {"x": 1.0}, {"x": 2.0}])
    seen = exchange(b, 3, [None, None, None])
    assert seen[0] == {"x": [1.0, 2.0]} and seen[2] == {"x": [0.0, 1.0]}


def test_declared_states_have_empty_vectors_before_anything_arrives():
    b = board()
    b.declare(["ball_x", "ball_seen"])
    assert b.mates(0, 0) == {"ball_x": [], "ball_seen": []}
