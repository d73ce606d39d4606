"""Trace files: every state of every robot every cycle plus the world, as a numpy .npz file.

Arrays (readable with `numpy.load` alone, no pickles):
- `time` (C,), `poses` (C, R, 3) as x, y, phi, `ball` (C, 4) as x, y, vx, vy,
- `active` (C, R) bool, `score` (C, T) int64 in the order of `teams`,
- `states` (C, R, S) float64: `Controller.trace()` of each robot, NaN-padded to the widest team,
  `state_width` (R,) the real width per robot, `team_of_robot` (R,),
- `meta`: a JSON string with the scenario, team names, monitor descriptions and the outcome.
The zip entries carry a fixed date, so that a seeded run writes the same bytes every time.
"""

import io
import json
import zipfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, TypedDict

import numpy as np
import numpy.typing as npt

from sim.arrays import Bools, Floats, Ints

FIXED_DATE = (1980, 1, 1, 0, 0, 0)


class Trace(TypedDict):
    """A trace file as `read_trace` gives it (the arrays of the module docstring)."""

    time: Floats
    poses: Floats
    ball: Floats
    active: Bools
    score: Ints
    states: Floats
    state_width: Ints
    team_of_robot: Ints
    meta: dict[str, Any]  # Any: the JSON the engine wrote (scenario, field, monitors, ...)


class TraceWriter:
    """Collects cycles in preallocated arrays; `save` writes whatever has been collected."""

    def __init__(self, cycles: int, robots: int, widths: list[int], teams: int) -> None:
        self.capacity = cycles
        self.count = 0
        self.width = np.asarray(widths, dtype=np.int64)
        n_states = int(self.width.max()) if robots else 0
        self.time = np.zeros(cycles)
        self.poses = np.zeros((cycles, robots, 3))
        self.ball = np.zeros((cycles, 4))
        self.active = np.zeros((cycles, robots), dtype=bool)
        self.score = np.zeros((cycles, teams), dtype=np.int64)
        self.states = np.full((cycles, robots, n_states), np.nan)

    def record(
        self,
        time: float,
        poses: npt.ArrayLike,
        ball: npt.ArrayLike,
        active: npt.ArrayLike,
        score: npt.ArrayLike,
        states: Sequence[Sequence[float] | None],
    ) -> None:
        """Cycle `count`: the world's arrays and each robot's trace values (None: not recorded)."""
        k = self.count
        if k >= self.capacity:
            raise IndexError("trace is full")
        self.time[k] = time
        self.poses[k] = poses
        self.ball[k] = ball
        self.active[k] = active
        self.score[k] = score
        for i, values in enumerate(states):
            if values is not None:
                self.states[k, i, : len(values)] = values
        self.count += 1

    def save(self, path: str | Path, team_of_robot: Sequence[int], meta: Mapping[str, object]) -> Path:
        """The collected cycles as a trace file with `meta` as its JSON."""
        k = self.count
        arrays = {
            "time": self.time[:k],
            "poses": self.poses[:k],
            "ball": self.ball[:k],
            "active": self.active[:k],
            "score": self.score[:k],
            "states": self.states[:k],
            "state_width": self.width,
            "team_of_robot": np.asarray(team_of_robot, dtype=np.int64),
            "meta": np.array(json.dumps(meta, sort_keys=True, default=_jsonable)),
        }
        return write_npz(path, arrays)


def write_npz(path: str | Path, arrays: Mapping[str, npt.NDArray[np.generic]]) -> Path:
    """Like numpy.savez_compressed, but byte-identical for identical arrays (fixed entry dates)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name, array in arrays.items():
            buffer = io.BytesIO()
            np.lib.format.write_array(buffer, np.ascontiguousarray(array), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=FIXED_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            archive.writestr(info, buffer.getvalue())
    return path


def read_trace(path: str | Path) -> Trace:
    """The arrays of a trace file, with `meta` decoded from JSON."""
    with np.load(path, allow_pickle=False) as data:
        return Trace(
            time=data["time"],
            poses=data["poses"],
            ball=data["ball"],
            active=data["active"],
            score=data["score"],
            states=data["states"],
            state_width=data["state_width"],
            team_of_robot=data["team_of_robot"],
            meta=json.loads(data["meta"].item()),
        )


def _jsonable(value: object) -> object:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, tuple | set):
        return list(value)
    return str(value)
