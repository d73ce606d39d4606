"""The team blackboard: the Python reference (TeamBlackboard) and the native kernel's
(NativeBlackboard) pass the same tests and give the same vectors on random runs."""

import random

import numpy as np
import pytest

from sim.blackboard import NativeBlackboard, TeamBlackboard


@pytest.fixture(params=[TeamBlackboard, NativeBlackboard], ids=["python", "native"])
def board(request):
    """A maker of boards of one implementation (each test runs with both)."""

    def make(members=3, latency=0.0, loss=0.0, seed=0, stale=0.5):
        return request.param(members, 0.02, latency, loss, np.random.default_rng(seed), stale)

    return make


def exchange(b, cycle, values):
    b.deliver(cycle)
    seen = [b.mates(r, cycle) for r in range(b.members)]
    for r, v in enumerate(values):
        if v is not None:
            b.publish(cycle, r, v)
    return seen


def test_messages_arrive_after_the_latency_rounded_to_cycles(board):
    b = board(latency=0.1)  # 5 cycles
    exchange(b, 0, [{"x": 1.0}, None, None])
    for cycle in range(1, 5):
        assert exchange(b, cycle, [None, None, None])[1] == {"x": []}
    seen = exchange(b, 5, [None, None, None])
    assert seen[1] == {"x": [1.0]} and seen[2] == {"x": [1.0]}
    assert seen[0] == {"x": []}  # not its own


def test_without_latency_values_arrive_in_the_next_cycle_in_mate_order(board):
    b = board()
    assert exchange(b, 0, [{"x": 0.0}, {"x": 1.0}, {"x": 2.0}]) == [{}, {}, {}]
    seen = exchange(b, 1, [None, None, None])
    assert seen == [{"x": [1.0, 2.0]}, {"x": [0.0, 2.0]}, {"x": [0.0, 1.0]}]


def test_lost_messages_follow_the_loss_probability_and_the_seed(board):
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


def test_a_mate_whose_messages_stop_disappears_after_stale_seconds(board):
    b = board(members=2, stale=0.5)
    exchange(b, 0, [{"x": 7.0}, None])
    for cycle in range(1, 25):
        assert exchange(b, cycle, [None, None])[1] == {"x": [7.0]}
    assert exchange(b, 26, [None, None])[1] == {"x": []}


def test_leaving_and_joining(board):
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


def test_declared_states_have_empty_vectors_before_anything_arrives(board):
    b = board()
    b.declare(["ball_x", "ball_seen"])
    assert b.mates(0, 0) == {"ball_x": [], "ball_seen": []}


@pytest.mark.parametrize("seed", range(6))
def test_the_native_board_gives_the_reference_vectors_on_random_runs(seed):
    """Random latency, loss, staleness, partial messages, joins and leaves: both boards (drawing
    from generators with the same seed) give the same vectors and the same `heard` every cycle."""
    pick = random.Random(seed)
    members = pick.randint(1, 6)
    settings = (members, 0.02, pick.choice([0.0, 0.02, 0.1]), pick.choice([0.0, 0.05, 0.5]))
    stale = pick.choice([0.02, 0.1, 0.5])
    python = TeamBlackboard(*settings, np.random.default_rng(seed), stale)
    native = NativeBlackboard(*settings, np.random.default_rng(seed), stale)
    names = ["a", "b", "c", "d"]
    for b in (python, native):
        b.declare(names[:2])
    for cycle in range(300):
        for b in (python, native):
            b.deliver(cycle)
        for r in range(members):
            assert native.mates(r, cycle) == python.mates(r, cycle), (cycle, r)
            assert native.heard(r, cycle) == python.heard(r, cycle), (cycle, r)
        for s in range(members):
            if pick.random() < 0.2:
                continue  # silent this cycle
            values = {n: float(pick.randint(-9, 9)) for n in pick.sample(names, pick.randint(0, 4))}
            for b in (python, native):
                b.publish(cycle, s, values)
        if pick.random() < 0.05:
            robot = pick.randrange(members)
            for b in (python, native):
                (b.join if not b.present[robot] else b.leave)(robot)
    assert python.names == native.names
