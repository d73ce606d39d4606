"""The sensor readings of one cycle for all robots (`SensorFrame`), and the native kernel's output
buffers they live in (`FramePool`, laid out as `BlockPlaces` says).

A frame gives per-sensor arrays (`arrays`), per-robot dictionaries (`robot`, `robots`) for the
generic controllers, and the flat float64 input rows of the compiled controllers (`pack_into`:
one gather from the frame's block for a native frame). sim/sensors.py makes the frames.
"""

from typing import Literal

import numpy as np
import numpy.typing as npt

from sim.arrays import Floats

VISION_TARGETS = ("ball", "goal_opp", "goal_own", "robot")
# A native frame's float block (a pool row): the kernel's laser (n x beams), ir (n x n_ir) and
# these scalars (rows of n); then these flags as 0/1 and the robot ids (rows of n), and a zero.
# Its bools: the kernel's seen flags, then the bumper (rows of n).
NATIVE_SCALARS = (
    *(f"{t}_angle" for t in VISION_TARGETS), *(f"{t}_dist" for t in VISION_TARGETS), "odo_x", "odo_y", "odo_phi"
)  # fmt: skip
NATIVE_FLAGS = (*(f"{t}_seen" for t in VISION_TARGETS), "bumper")

# The sensors as one flat float64 row: (name, offset, size) per sensor.
InputLayout = tuple[tuple[str, int, int], ...]
# A sensor's values for all robots: (N,) of floats, bools or ints, (N, length) for vectors.
SensorArray = npt.NDArray[np.float64 | np.bool_ | np.int64]
# What a reading of one robot holds: a Python bool, int or float, or a vector (a float64 array,
# or a list of floats when asked for lists).
SensorValue = bool | int | float | list[float] | Floats
Reading = dict[str, SensorValue]
# One entry of a packing plan (see _pack_plan).
PackStep = tuple[Literal["run"], int, int, tuple[str, ...]] | tuple[Literal["one"], str, int, int]


class SensorFrame:
    """Readings of all robots in one cycle: arrays (N, length) for vectors, (N,) for scalars.

    A frame of the native kernel is row `row` of a `FramePool`, which holds all its values in one
    float64 block: `pack_into` gathers the controllers' inputs from it in one call, and `arrays`
    is made on first use (the engine's compiled controllers never need it).
    """

    __slots__ = ("_arrays", "_packed", "_pool", "_row", "kinds")

    def __init__(
        self,
        arrays: dict[str, SensorArray] | None = None,
        kinds: dict[str, type] | None = None,
        pool: "FramePool | None" = None,
        row: int = 0,
    ) -> None:
        if arrays is None and pool is None:
            arrays = {}
        self._arrays = arrays  # None: made from the pool's row on first use
        self.kinds = {} if kinds is None else kinds
        self._pool, self._row = pool, row
        self._packed: dict[tuple[InputLayout, int], Floats] = {}

    @property
    def arrays(self) -> dict[str, SensorArray]:
        """Per sensor, the values of all robots."""
        arrays = self._arrays
        if arrays is None:
            # __init__ has a pool whenever it has no arrays.
            assert self._pool is not None
            arrays = self._arrays = self._pool.arrays(self._row)
        return arrays

    def packed(self, layout: InputLayout, width: int) -> Floats:
        """`pack_into` a new (N, width) matrix, made once per layout, width and frame."""
        key = (layout, width)
        out = self._packed.get(key)
        if out is None:
            if self._pool is not None:
                n = self._pool.places.n
            else:
                n = len(next(iter(self.arrays.values()), ()))
            out = self._packed[key] = np.empty((n, width))
            self.pack_into(layout, out)
        return out

    def pack_into(self, layout: InputLayout, out: Floats) -> None:
        """Write all robots' readings into `out`, a C-contiguous float64 matrix (N, width): sensor
        `name` in columns offset .. offset + size of each row (a vector cut or padded with zeros
        to size, bools as 0/1), every other column zero. The engine's fast path packs into the
        same buffer every cycle: each compiled controller reads its row in place."""
        pool = self._pool
        if pool is not None:
            # mode="clip" writes straight into out ("raise" goes through a copy); the indices are
            # in range by construction.
            pool.blocks[self._row].take(pool.places.gather(layout, out.shape), out=out, mode="clip")
            return
        out.fill(0.0)
        arrays = self.arrays
        for step in _pack_plan(layout):
            if step[0] == "run":  # scalar sensors in consecutive columns: one copy for all of them
                _, start, stop, names = step
                group = [arrays[name] for name in names]
                if all(values.ndim == 1 for values in group):
                    out[:, start:stop].T[:] = np.array(group, dtype=np.float64)
                    continue
                for k, name in enumerate(names):
                    _pack_one(out, arrays[name], start + k, 1)
            else:
                _, name, offset, size = step
                _pack_one(out, arrays[name], offset, size)

    def robot(self, i: int) -> Reading:
        """The readings of robot `i`: float64 arrays, Python bools, ints and floats."""
        return {name: self._value(name, i) for name in self.arrays}

    def _value(self, name: str, i: int) -> SensorValue:
        value = self.arrays[name][i]
        kind = self.kinds[name]  # np.ndarray (a vector, kept as it is), bool, int or float
        converted: SensorValue = value if kind is np.ndarray else kind(value)
        return converted

    def robots(self, lists: bool = False) -> list[Reading]:
        """One dictionary per robot: float64 arrays (lists of floats with `lists`), Python bools,
        ints and floats. The engine takes lists: the controllers convert them element by element,
        and a Python float converts several times faster than a numpy scalar."""
        columns = {}
        for name, values in self.arrays.items():
            columns[name] = list(values) if self.kinds[name] is np.ndarray and not lists else values.tolist()
        names = list(columns)
        return [dict(zip(names, row, strict=True)) for row in zip(*columns.values(), strict=True)]


class BlockPlaces:
    """Where each sensor of a native frame sits in the frame's float block, as (start, step from
    one robot to the next, step from one element to the next, elements per robot), and the index
    of a zero; with the gather index of each input layout packed so far."""

    def __init__(self, n: int, places: dict[str, tuple[int, int, int, int]], zero: int) -> None:
        self.n, self.places, self.zero = n, places, zero
        self._gathers: dict[tuple[InputLayout, tuple[int, ...]], npt.NDArray[np.intp]] = {}

    def gather(self, layout: InputLayout, shape: tuple[int, ...]) -> npt.NDArray[np.intp]:
        """Indices into the block shaped as the packed matrix: `block.take(index)` packs a frame."""
        key = (layout, shape)
        index = self._gathers.get(key)
        if index is None:
            index = self._gathers[key] = self._index(layout, shape)
        return index

    def _index(self, layout: InputLayout, shape: tuple[int, ...]) -> npt.NDArray[np.intp]:
        if len(shape) != 2 or shape[0] != self.n:
            raise ValueError(
                f"the readings of {self.n} robots are packed into a matrix ({self.n}, width), not {shape}"
            )
        index = np.full(shape, self.zero, dtype=np.intp)
        robots = np.arange(self.n)[:, None]
        for name, offset, size in layout:
            if offset + size > shape[1]:
                raise ValueError(
                    f"sensor {name} in columns {offset}..{offset + size} of a {shape[1]}-column row"
                )
            start, robot_step, element_step, length = self.places[name]
            m = min(size, length)
            index[:, offset : offset + m] = start + robot_step * robots + element_step * np.arange(m)
            index[:, offset + m : offset + size] = self.zero  # (also over an earlier, overlapping entry)
        return index


class FramePool:
    """The native kernel's output buffers for `rows` cycles, one allocation, never reused (a frame
    kept by a caller stays as it was). Row r is one frame: a float block laid out as `places` says
    (see NATIVE_SCALARS) and its bools, the kernel's seen flags and the bumper."""

    def __init__(
        self,
        places: BlockPlaces,
        names: list[str],
        robot_id: npt.NDArray[np.int64],
        beams: int,
        n_ir: int,
        rows: int = 64,
    ) -> None:
        n = places.n
        floats = n * (beams + n_ir)  # the laser and ir ranges come first
        scalars, flags = len(NATIVE_SCALARS), len(NATIVE_FLAGS)
        self.places = places
        block = np.empty((rows, places.zero + 1))
        block[:, floats + (scalars + flags) * n : -1] = robot_id  # fixed for the Sensors' life
        block[:, -1] = 0.0
        bits = np.empty((rows, flags, n), dtype=bool)
        values = block[:, floats : floats + scalars * n].reshape(rows, scalars, n)
        # Per sensor, its values of every row: an array with the rows first, or a list of rows.
        columns: dict[str, SensorArray | list[SensorArray]] = {
            "laser": block[:, : n * beams].reshape(rows, n, beams),
            "ir": block[:, n * beams : floats].reshape(rows, n, n_ir),
            **{name: values[:, k] for k, name in enumerate(NATIVE_SCALARS)},
            **{name: bits[:, k] for k, name in enumerate(NATIVE_FLAGS)},
            "robot_id": [robot_id] * rows,  # the Sensors' own array, as the numpy path gives it
        }
        self._columns = {name: columns[name] for name in names}
        self.blocks = list(block)
        bits_as_floats = block[:, floats + scalars * n : floats + (scalars + flags) * n].reshape(
            rows, flags, n
        )
        # Per row: the kernel's two output addresses, then what read() copies after the call.
        self.slots = list(
            zip(
                (block.ctypes.data + block.strides[0] * np.arange(rows)).tolist(),
                (bits.ctypes.data + bits.strides[0] * np.arange(rows)).tolist(),
                list(bits[:, -1]),
                list(bits),
                list(bits_as_floats),
                strict=True,
            )
        )

    def arrays(self, row: int) -> dict[str, SensorArray]:
        """The `SensorFrame.arrays` of row `row`."""
        return {name: column[row] for name, column in self._columns.items()}


_PACK_PLANS: dict[InputLayout, list[PackStep]] = {}


def _pack_plan(layout: InputLayout) -> list[PackStep]:
    """The layout as ("run", start, stop, names) for each run of two or more size-1 entries in
    consecutive columns, and ("one", name, offset, size) for the other entries."""
    plan = _PACK_PLANS.get(layout)
    if plan is None:
        plan = _PACK_PLANS[layout] = []
        run: list[str] = []  # the size-1 entries of the present run, from column `start` on
        start = 0
        for name, offset, size in layout:
            if size == 1 and run and start + len(run) == offset:
                run.append(name)
                continue
            _end_run(plan, run, start)
            if size == 1:
                run, start = [name], offset
            else:
                run = []
                plan.append(("one", name, offset, size))
        _end_run(plan, run, start)
    return plan


def _end_run(plan: list[PackStep], run: list[str], start: int) -> None:
    """The run of size-1 entries from column `start` on as the next step of `plan`, if any."""
    if len(run) == 1:
        plan.append(("one", run[0], start, 1))
    elif run:
        plan.append(("run", start, start + len(run), tuple(run)))


def _pack_one(out: Floats, values: SensorArray, offset: int, size: int) -> None:
    shape = values.shape
    if len(shape) == 2 and shape[1] == size:
        out[:, offset : offset + size] = values
        return
    if values.ndim == 1:
        if size == 1:
            out[:, offset] = values
            return
        values = values[:, None]
    elif values.ndim > 2:
        values = values.reshape(len(values), -1)
    m = min(size, values.shape[1])
    out[:, offset : offset + m] = values[:, :m]
    if m < size:
        out[:, offset + m : offset + size] = 0.0
