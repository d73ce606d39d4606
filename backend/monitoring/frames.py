"""The monitoring stream on the wire. All messages are JSON text frames.

Into the service (`/ws/ingest/{name}`, from a source):
1. first the monitor description, an object with at least `robots`, one entry per robot:
   `{"cycle": 0.02, "robots": [{"name": "blue-0", "team": "blue", "monitor": MONITOR, "width": 42}]}`.
   MONITOR is the code generator's monitor description (`{"states": [{"name", ...}, ...]}`);
   `width`, the number of values per robot and cycle, defaults to `len(monitor["states"])`.
2. then trace frames, one per cycle, `{"cycle": K, "time": T, "states": [[...], null, ...], "sent": S}`
   (one list of `width` finite numbers per robot, or null for a robot not on the field; `sent`,
   optional, is the source's wall clock (Unix seconds) at the simulation step), or several at once
   as `{"frames": [FRAME, ...]}`. A malformed message gets `{"type": "error", "error": TEXT}` back
   and is skipped; the stream goes on.

Into the service over TCP (DD_INGEST_PORT, the C++ robot program's `--monitor` stream): see tcp.py.

Out of the service (`/ws/runs/{name}`, to each client):
1. `{"type": "describe", "run": NAME, "description": DESCRIPTION}` (the source's description),
2. batches `{"type": "frames", "run": NAME, "dropped": D, "dropped_total": DT, "frames": [FRAME, ...]}`,
   FRAME = `{"seq", "cycle", "time", "sent", "hub", "states"}`: `seq` counts the frames of the run
   from 0 with no gaps, so a client sees exactly which ones it missed; `hub` is the service's wall
   clock when the frame arrived. `dropped` is how many frames were dropped for this client since
   its previous batch (its queue was full: it reads too slowly), `dropped_total` since it joined.
   A batch holds what queued up for the client since its previous one (one frame for a client
   that keeps up), so batching costs a fast client no latency.
3. `{"type": "end", "run": NAME, "frames": N}` when the source stops; then the server closes.
"""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np

MAX_ROBOTS = 64
MAX_WIDTH = 100_000
MAX_FRAMES_PER_MESSAGE = 1_000


class FrameError(ValueError):
    """A malformed ingest message; the text names what is wrong."""


def robot_widths(description: Any) -> list[int]:
    """The number of values per robot that `description` announces."""
    if not isinstance(description, dict):
        raise FrameError("the first message must be the monitor description, a JSON object with `robots`")
    robots = description.get("robots")
    if not isinstance(robots, list) or not 1 <= len(robots) <= MAX_ROBOTS:
        raise FrameError(f"description.robots must be a list of 1 to {MAX_ROBOTS} robots")
    widths = []
    for i, robot in enumerate(robots):
        if not isinstance(robot, dict):
            raise FrameError(f"description.robots[{i}] must be an object")
        width = robot.get("width")
        if width is None:
            states = (
                (robot.get("monitor") or {}).get("states") if isinstance(robot.get("monitor"), dict) else None
            )
            if not isinstance(states, list):
                raise FrameError(f"description.robots[{i}] needs `width` or `monitor.states`")
            width = len(states)
        if not isinstance(width, int) or isinstance(width, bool) or not 0 <= width <= MAX_WIDTH:
            raise FrameError(f"description.robots[{i}].width must be an integer 0..{MAX_WIDTH}")
        widths.append(width)
    return widths


def _number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


FRAME_MEMBERS = frozenset({"cycle", "time", "states", "sent"})


def parse_frames(message: Any, widths: list[int], text: str | None = None) -> list[dict[str, Any]]:
    """The frames of one ingest message, checked against the description's widths.

    `text`, the message as received, lets a single frame with all four members be forwarded
    as the source wrote it (encode_frame), instead of encoding its states again."""
    if isinstance(message, dict) and "frames" in message:
        frames = message["frames"]
        if not isinstance(frames, list) or len(frames) > MAX_FRAMES_PER_MESSAGE:
            raise FrameError(f"frames must be a list of at most {MAX_FRAMES_PER_MESSAGE} frames")
        return [_frame(f, widths, f"frames[{i}]") for i, f in enumerate(frames)]
    frame = _frame(message, widths, "frame")
    if text is not None and len(message) == len(FRAME_MEMBERS):
        frame["text"] = text.strip()
    return [frame]


def _frame(frame: Any, widths: list[int], where: str) -> dict[str, Any]:
    if not isinstance(frame, dict):
        raise FrameError(f"{where} must be a JSON object with cycle, time and states")
    unknown = sorted(set(frame) - FRAME_MEMBERS)
    if unknown:
        raise FrameError(f"{where} has unknown members {unknown}; a frame has {sorted(FRAME_MEMBERS)}")
    cycle, time, states = frame.get("cycle"), frame.get("time"), frame.get("states")
    if not isinstance(cycle, int) or isinstance(cycle, bool) or cycle < 0:
        raise FrameError(f"{where}.cycle must be a non-negative integer")
    if not _number(time):
        raise FrameError(f"{where}.time must be a finite number")
    if not isinstance(states, list) or len(states) != len(widths):
        raise FrameError(f"{where}.states must be a list of {len(widths)} robots")
    for r, (row, width) in enumerate(zip(states, widths, strict=True)):
        if row is None:
            continue
        if not isinstance(row, list) or len(row) != width:
            raise FrameError(f"{where}.states[{r}] must be null or a list of {width} numbers")
        # numpy checks a row in microseconds (a Python loop over 8 x 230 values costs milliseconds
        # at 50 Hz); a string, null, list or huge integer in the row gives a non-numeric dtype.
        try:
            values = np.array(row)
            good = values.dtype.kind in "fiub" and values.ndim == 1 and bool(np.isfinite(values).all())
        except (ValueError, TypeError):  # ragged: a list inside the row
            good = False
        if not good:
            bad = next((v for v in row if not _number(v) or abs(v) > 2**63), "?")
            raise FrameError(f"{where}.states[{r}] holds {bad!r}, not a finite number")
    sent = frame.get("sent")
    if sent is not None and not _number(sent):
        raise FrameError(f"{where}.sent must be a number (Unix seconds) when given")
    return {"cycle": cycle, "time": time, "sent": sent, "states": states}


def encode_frame(seq: int, frame: dict[str, Any], hub_time: float) -> str:
    """One outgoing FRAME as JSON text, encoded once and shared by every client.

    A frame that came as its own message is the source's text with `seq` and `hub` put in front:
    re-encoding 8 x 230 floats was most of the service's work per frame. That text was parsed
    and checked whole (only the four frame members, finite numbers), so it is valid JSON as is.
    """
    text = frame.get("text")
    if text is not None:
        return f'{{"seq":{seq},"hub":{hub_time!r},{text[1:]}'
    return json.dumps(
        {
            "seq": seq,
            "cycle": frame["cycle"],
            "time": frame["time"],
            "sent": frame["sent"],
            "hub": hub_time,
            "states": frame["states"],
        },
        separators=(",", ":"),
    )


def batch_message(run: str, fragments: list[str], dropped: int, dropped_total: int) -> str:
    return (
        f'{{"type":"frames","run":{json.dumps(run)},"dropped":{dropped},'
        f'"dropped_total":{dropped_total},"frames":[{",".join(fragments)}]}}'
    )
