"""Team communication as the paper's blackboard (section 3.5): public states of team mates.

Each cycle every present robot publishes its public states; each mate receives the message
`latency` later (rounded to cycles, at least one: what is sent in a cycle is read in the next)
unless it is lost (probability `loss`, drawn per message and receiver; the draws of a cycle's
messages are made together when they are next looked at, in the order they were sent). A robot reads its mates'
latest values as dynamic vectors; a mate that left, or whose messages stopped arriving for
`stale` seconds, is simply not in them any more, and with no mates a vector is empty.
"""

from collections import deque
from collections.abc import Collection, Iterable, Mapping

import numpy as np
import numpy.typing as npt

# A message on its way: (arrival cycle, sender, receivers, values).
Message = tuple[int, int, list[int], dict[str, float]]


class _Settings:
    """What both blackboards are made of: the team's size, the latency in cycles, the loss
    probability and its generator, the staleness in cycles, who is present, the names seen."""

    def __init__(
        self,
        members: int,
        cycle: float,
        latency: float = 0.0,
        loss: float = 0.0,
        rng: np.random.Generator | None = None,
        stale: float = 0.5,
    ) -> None:
        self.members = members
        self.delay = max(1, round(latency / cycle))
        self.loss = loss
        self.stale_cycles = max(1, round(stale / cycle))
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.present = [True] * members
        self.names: list[str] = []  # every public state name seen, in first-seen order
        self._open()

    def _open(self) -> None:
        """The blackboard's own state, made once the settings are in place."""


class TeamBlackboard(_Settings):
    """The reference blackboard, in Python (any values a controller publishes)."""

    def _open(self) -> None:
        self._known: set[str] = set()
        self._others: list[list[int]] = []  # per sender, the receivers present (join/leave renew it)
        self._others_of: list[bool] = []  # the `present` the receivers were computed for
        self._in_flight: deque[Message] = deque()
        self._undrawn: list[Message] = []  # messages sent whose losses are not drawn yet, in sending order
        self._undrawn_count = 0  # their receivers, one draw each
        # Per receiver, per sender: (arrival cycle, values) of the latest message, or None.
        self._inbox: list[list[tuple[int, dict[str, float]] | None]] = [
            [None] * self.members for _ in range(self.members)
        ]

    def declare(self, names: Iterable[str]) -> None:
        """Public state names that exist before anything is sent (their vectors start empty)."""
        for name in names:
            if name not in self._known:
                self.names.append(name)
                self._known.add(name)

    def publish(self, cycle: int, sender: int, values: Mapping[str, float]) -> None:
        present = self.present
        if not present[sender] or not values:
            return
        values = dict(values)
        if not self._known.issuperset(values):
            self.declare(values)
        if self._others_of != present:
            self._others_of = list(present)
            self._others = [
                [r for r in range(self.members) if r != s and present[r]] for s in range(self.members)
            ]
        receivers = self._others[sender]
        if not receivers:
            return
        if self.loss > 0.0:
            # One draw per receiver, as sent; all of them in one call later (_draw_losses).
            self._undrawn.append((cycle + self.delay, sender, receivers, values))
            self._undrawn_count += len(receivers)
        else:
            self._in_flight.append((cycle + self.delay, sender, receivers, values))

    def _draw_losses(self) -> None:
        """The loss draws of the messages sent so far, in sending order (the same numbers as a draw
        per message: Generator.random(n) gives the next n of the same sequence)."""
        draws = self.rng.random(self._undrawn_count).tolist()
        loss = self.loss
        if min(draws) >= loss:  # nothing lost (the common case)
            self._in_flight.extend(self._undrawn)
        else:
            at = 0
            for arrival, sender, receivers, values in self._undrawn:
                kept = [
                    r for r, d in zip(receivers, draws[at : at + len(receivers)], strict=True) if d >= loss
                ]
                at += len(receivers)
                if kept:
                    self._in_flight.append((arrival, sender, kept, values))
        self._undrawn.clear()
        self._undrawn_count = 0

    def deliver(self, cycle: int) -> None:
        """Messages due by `cycle` arrive in the receivers' inboxes."""
        if self._undrawn:
            self._draw_losses()
        while self._in_flight and self._in_flight[0][0] <= cycle:
            arrival, sender, receivers, values = self._in_flight.popleft()
            if not self.present[sender]:
                continue
            for r in receivers:
                if self.present[r]:
                    self._inbox[r][sender] = (arrival, values)

    def heard(self, receiver: int, cycle: int) -> list[tuple[int, int, dict[str, float]]]:
        """What `receiver` knows of its mates at `cycle`: (sender, the cycle the message was sent,
        its values) for every mate present whose latest message is not stale, in mate order."""
        out = []
        for sender, entry in enumerate(self._inbox[receiver]):
            if entry is None:
                continue
            arrival, values = entry
            if cycle - arrival < self.stale_cycles and self.present[sender]:
                out.append((sender, arrival - self.delay, values))
        return out

    def mates(self, receiver: int, cycle: int) -> dict[str, list[float]]:
        """The dynamic vectors of `receiver`: per public state, the values of its mates in mate order
        (what `heard` gives, without building its list)."""
        vectors: dict[str, list[float]] = {name: [] for name in self.names}
        oldest, present = cycle - self.stale_cycles, self.present
        for sender, entry in enumerate(self._inbox[receiver]):
            if entry is not None and entry[0] > oldest and present[sender]:
                for name, value in entry[1].items():
                    vectors[name].append(value)
        return vectors

    def leave(self, robot: int) -> None:
        """The robot's states are not distributed any longer; what it sent is forgotten."""
        self.present[robot] = False
        for inbox in self._inbox:
            inbox[robot] = None
        self._inbox[robot] = [None] * self.members

    def join(self, robot: int) -> None:
        self.present[robot] = True
        self._inbox[robot] = [None] * self.members


class NativeBlackboard(_Settings):
    """TeamBlackboard in the native kernel (sim/native/board.cpp), the same messages, losses and
    vectors; the engine drives a team of compiled controllers through it in one call per cycle
    (`dds_team_cycle`). Public values are stored as float64 (what a compiled controller reads)."""

    def _open(self) -> None:
        from sim import native

        self._lib = lib = native.library()
        members = self.members
        self.index: dict[str, int] = {}  # name -> its column in the messages
        address = lib.dds_board_new(members, self.delay, self.loss, self.stale_cycles)
        if not address:
            raise MemoryError("dds_board_new failed")
        self.address: int = address  # 0 once freed
        self._free = lib.dds_board_free
        self._senders = np.zeros(max(1, members), dtype=np.int32)
        self._sent = np.zeros(max(1, members), dtype=np.int32)

    def __del__(self) -> None:
        if getattr(self, "address", None):
            self._free(self.address)
            self.address = 0

    def declare(self, names: Iterable[str]) -> None:
        for name in names:
            if name not in self.index:
                self.index[name] = len(self.names)
                self.names.append(name)
        self._lib.dds_board_names(self.address, len(self.names))

    def columns(self, names: Collection[str]) -> npt.NDArray[np.int32]:
        """The message columns of `names` (declared now if new), as the int32 array the kernel takes."""
        self.declare(names)
        return np.array([self.index[name] for name in names], dtype=np.int32)

    def publish(self, cycle: int, sender: int, values: Mapping[str, float]) -> None:
        if not self.present[sender] or not values:
            return
        columns = self.columns(values)
        row = np.array([float(v) for v in values.values()])
        self._lib.dds_board_publish(
            self.address, cycle, sender, columns.ctypes.data, row.ctypes.data, len(row)
        )

    def deliver(self, cycle: int) -> None:
        """Messages due by `cycle` arrive (with the loss draws of what was sent, made here)."""
        count = self._lib.dds_board_undrawn(self.address)
        draws = self.rng.random(count) if count else None
        self._lib.dds_board_deliver(self.address, cycle, None if draws is None else draws.ctypes.data)

    def mates(self, receiver: int, cycle: int) -> dict[str, list[float]]:
        n, cap = len(self.names), max(1, self.members)
        columns = np.arange(n, dtype=np.int32)
        values = np.zeros((max(1, n), cap))
        counts = np.zeros(max(1, n), dtype=np.int32)
        self._lib.dds_board_mates(
            self.address, receiver, cycle, columns.ctypes.data, n, cap, values.ctypes.data, counts.ctypes.data
        )
        return {name: values[i, : counts[i]].tolist() for i, name in enumerate(self.names)}

    def heard(self, receiver: int, cycle: int) -> list[tuple[int, int, dict[str, float]]]:
        lib, n = self._lib, len(self.names)
        count = lib.dds_board_heard(
            self.address, receiver, cycle, self._senders.ctypes.data, self._sent.ctypes.data
        )
        values, has = np.zeros(max(1, n)), np.zeros(max(1, n), dtype=np.uint8)
        out = []
        for sender, sent in zip(self._senders[:count].tolist(), self._sent[:count].tolist(), strict=True):
            lib.dds_board_message(self.address, receiver, sender, values.ctypes.data, has.ctypes.data, n)
            out.append(
                (sender, sent, {name: float(values[i]) for i, name in enumerate(self.names) if has[i]})
            )
        return out

    def leave(self, robot: int) -> None:
        self.present[robot] = False
        self._lib.dds_board_leave(self.address, robot)

    def join(self, robot: int) -> None:
        self.present[robot] = True
        self._lib.dds_board_join(self.address, robot)
