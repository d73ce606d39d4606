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
from pathlib import Path

import numpy as np

FIXED_DATE = (1980, 1, 1, 0, 0, 0)


class TraceWriter:
    """Collects cycles in preallocated arrays; `save` writes whatever has been collected."""

    def __init__(self, cycles: int, robots: int, widths: list[int], teams: int):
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

    def record(self, time: float, poses, ball, active, score, states: list) -> None:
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

    def save(self, path: str | Path, team_of_robot, meta: dict) -> Path:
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


def write_npz(path: str | Path, arrays: dict[str, np.ndarray]) -> Path:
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


def read_trace(path: str | Path) -> dict:
    """The arrays of a trace file, with `meta` decoded from JSON."""
    with np.load(path, allow_pickle=False) as data:
        trace = {name: data[name] for name in data.files}
    trace["meta"] = json.loads(trace["meta"].item())
    return trace


def _jsonable(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, tuple | set):
        return list(value)
    return str(value)
