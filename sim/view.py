"""The 3D view of DDSim in viser: the field, the robots with their heading, the ball, laser rays and
a bar per behavior activation over each robot.

`LiveView` runs a scenario and draws every cycle (play, pause, step, speed, reset, robot, rays);
`ReplayView` plays a trace file with a time slider. Both only draw on a `viser.ViserServer` they
are given; `serve(view)` is the wall-clock loop that the `dd-designer view` command runs.
"""

import math
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ParamSpec, TypedDict

import numpy as np
import viser

from sim.arrays import Bools, Floats
from sim.engine import Engine
from sim.field import Field
from sim.platform import RobotPlatform, load_platform
from sim.sensors import Sensors
from sim.teams import ControllerFactory
from sim.trace import read_trace
from sim.world import World

ROBOT_HEIGHT = 0.4  # m, drawn height of a robot body
BAR_HEIGHT = 0.5  # m, drawn height of an activation of 1
BAR_COLOURS = [(230, 60, 60), (60, 200, 90), (70, 120, 240), (240, 170, 40), (180, 80, 220), (40, 200, 210)]
Colour = tuple[int, int, int]
Args = ParamSpec("Args")


class RobotLabel(TypedDict):
    """A robot as the view names it: its team and its index in the team."""

    team: str
    index: int


class ViewMeta(TypedDict):
    """What a view needs of a run besides the frames (a trace file's meta has it)."""

    teams: list[str]
    robots: list[RobotLabel]
    monitors: list[Any]  # Any: each controller's monitor, JSON of its own shape (see activations)


def rgb(text: str) -> Colour:
    """ "#1f4fd8" -> (31, 79, 216)."""
    text = text.lstrip("#")
    return (int(text[0:2], 16), int(text[2:4], 16), int(text[4:6], 16))


def heading(phi: float) -> tuple[float, float, float, float]:
    """The quaternion (w, x, y, z) of a rotation by phi about the vertical axis."""
    return (math.cos(phi / 2), 0.0, 0.0, math.sin(phi / 2))


def activations(monitor: Any) -> list[tuple[str, int]]:
    """(name, offset in the trace vector) of the states of class "activation" in a monitor
    description: {"states": [entry, ...]} or a plain list of entries with "name", "class" and
    optionally "offset" (default: the entry's position)."""
    # Any: a monitor is JSON of the controller's own shape; what does not fit is skipped.
    entries = monitor.get("states", []) if isinstance(monitor, Mapping) else monitor or []
    found = []
    for i, entry in enumerate(entries):
        if isinstance(entry, Mapping) and entry.get("class") == "activation":
            found.append((str(entry["name"]), int(entry.get("offset", i))))
    return found


@dataclass
class Frame:
    """What one cycle shows: poses (R, 3), ball (4,), active (R,), states (R, S), score by team."""

    time: float
    poses: Floats
    ball: Floats
    active: Bools
    states: Floats
    score: dict[str, int]


class RayCaster:
    """Exact (noise-free) laser ranges for drawing, from a world of its own, so that drawing
    rays never draws from the simulation's noise streams."""

    def __init__(
        self, field: Field, platform: RobotPlatform, poses: Floats, team: list[int], names: list[str]
    ) -> None:
        self.world = World(field, platform, poses, team, names)
        self.sensors = Sensors(self.world, None)
        p = platform
        self.beams = p.laser_mount[2] - p.laser_fov / 2 + np.linspace(0.0, p.laser_fov, p.laser_beams)
        self.mount = p.laser_mount

    def segments(self, frame: Frame, robots: list[int]) -> Floats:
        """(robots x beams, 2, 3) line segments from each laser to its echo."""
        w = self.world
        w.pose[:] = frame.poses
        w.ball[:] = frame.ball
        w.active[:] = frame.active
        ranges = self.sensors.read().arrays["laser"]
        out = []
        for j in robots:
            x, y, phi = frame.poses[j]
            c, s = math.cos(phi), math.sin(phi)
            ox, oy = x + c * self.mount[0] - s * self.mount[1], y + s * self.mount[0] + c * self.mount[1]
            angle = phi + self.beams
            seg = np.zeros((len(angle), 2, 3))
            seg[:, :, 2] = 0.15
            seg[:, 0, 0], seg[:, 0, 1] = ox, oy
            seg[:, 1, 0] = ox + ranges[j] * np.cos(angle)
            seg[:, 1, 1] = oy + ranges[j] * np.sin(angle)
            out.append(seg)
        return np.concatenate(out) if out else np.zeros((0, 2, 3))


class FieldScene:
    """The static scene: carpet, markings, walls, goals with posts and back walls."""

    def __init__(self, scene: viser.SceneApi, field: Field) -> None:
        colours = {"carpet": "#2e7d32", "lines": "#ffffff", "walls": "#ffffff", **field.colours}
        margin = 0.5
        scene.add_box(
            "/field/carpet",
            color=rgb(colours["carpet"]),
            dimensions=(field.length + 2 * margin, field.width + 2 * margin, 0.02),
            position=(0.0, 0.0, -0.011),
        )
        lines = [[(x1, y1, 0.002), (x2, y2, 0.002)] for x1, y1, x2, y2 in field.lines.segments]
        for cx, cy, r in field.lines.circles:
            a = np.linspace(0.0, 2 * math.pi, 49)
            pts = np.stack([cx + r * np.cos(a), cy + r * np.sin(a), np.full_like(a, 0.002)], axis=1)
            lines += [[tuple(pts[k]), tuple(pts[k + 1])] for k in range(48)]
        if lines:
            scene.add_line_segments("/field/lines", np.array(lines), rgb(colours["lines"]), thickness=0.05)
        for k, (x1, y1, x2, y2) in enumerate(field.walls):
            self._wall(scene, f"/field/walls/{k}", (x1, y1, x2, y2), rgb(colours["walls"]))
        for goal in field.goals:
            colour = rgb(goal.colour)
            for k, wall in enumerate(goal.box_walls()):
                self._wall(scene, f"/field/goals/{goal.name}/wall{k}", wall, colour)
            for k, (x, y) in enumerate(goal.posts()):
                scene.add_cylinder(
                    f"/field/goals/{goal.name}/post{k}",
                    radius=max(field.post_radius, 0.03),
                    height=0.6,
                    color=colour,
                    wxyz=(math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0),  # the cylinder's axis is y
                    position=(x, y, 0.3),
                )

    @staticmethod
    def _wall(
        scene: viser.SceneApi,
        name: str,
        segment: tuple[float, float, float, float],
        colour: Colour,
        height: float = 0.3,
        thickness: float = 0.04,
    ) -> None:
        x1, y1, x2, y2 = segment
        length = math.hypot(x2 - x1, y2 - y1)
        scene.add_box(
            name,
            color=colour,
            dimensions=(length, thickness, height),
            wxyz=heading(math.atan2(y2 - y1, x2 - x1)),
            position=((x1 + x2) / 2, (y1 + y2) / 2, height / 2),
        )


class TeamScene:
    """Robots (cylinder, heading marker, label), activation bars, the ball and the laser rays."""

    def __init__(
        self,
        scene: viser.SceneApi,
        field: Field,
        platform: RobotPlatform,
        robots: list[RobotLabel],
        monitors: Sequence[object],
    ) -> None:
        self.scene, self.radius = scene, float(platform.body.radius)
        team_colour = {g.defended_by: rgb(g.colour) for g in field.goals}
        self.robots: list[viser.FrameHandle] = []
        self.bars: list[tuple[viser.FrameHandle, list[viser.BoxHandle]]] = []
        self.slots: list[list[tuple[str, int]]] = []
        for j, robot in enumerate(robots):
            frame = scene.add_frame(f"/robots/{j}", show_axes=False)
            colour = team_colour.get(robot["team"], (200, 200, 200))
            scene.add_cylinder(
                f"/robots/{j}/body",
                radius=self.radius,
                height=ROBOT_HEIGHT,
                color=colour,
                wxyz=(math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0),
                position=(0.0, 0.0, ROBOT_HEIGHT / 2),
            )
            scene.add_box(
                f"/robots/{j}/heading",
                color=(250, 250, 250),
                dimensions=(self.radius * 0.9, 0.06, 0.03),
                position=(self.radius * 0.5, 0.0, ROBOT_HEIGHT + 0.015),
            )
            scene.add_label(f"/robots/{j}/label", f"{robot['team']} {robot['index']}", position=(0, 0, 1.1))
            self.robots.append(frame)
            slots = activations(monitors[j] if j < len(monitors) else None)
            self.slots.append(slots)
            bars = []
            for k, (name, _) in enumerate(slots):
                x = (k - (len(slots) - 1) / 2) * 0.09
                bars.append(
                    scene.add_box(
                        f"/bars/{j}/{name}",
                        color=BAR_COLOURS[k % len(BAR_COLOURS)],
                        dimensions=(0.07, 0.07, 0.001),
                        position=(x, 0.0, ROBOT_HEIGHT + 0.1),
                    )
                )
            self.bars.append((scene.add_frame(f"/bars/{j}", show_axes=False), bars))
        self.ball = scene.add_icosphere("/ball", radius=0.11, color=rgb(field.colours.get("ball", "#ff7f00")))
        self.rays = scene.add_line_segments("/rays", np.zeros((1, 2, 3)), (255, 60, 60), thickness=0.01)
        self.rays.visible = False

    def show(self, frame: Frame, rays: Floats | None = None) -> None:
        """Robots, bars and ball as in `frame`; the laser rays (segments) when given."""
        for j, node in enumerate(self.robots):
            x, y, phi = frame.poses[j]
            node.position = (x, y, 0.0)
            node.wxyz = heading(phi)
            node.visible = bool(frame.active[j])
            bar_frame, bars = self.bars[j]
            bar_frame.position = (x, y, 0.0)
            bar_frame.visible = bool(frame.active[j])
            for bar, (_, offset) in zip(bars, self.slots[j], strict=True):
                a = frame.states[j, offset] if offset < frame.states.shape[1] else math.nan
                h = BAR_HEIGHT * min(max(a, 0.0), 1.0) if math.isfinite(a) else 0.0
                bar.dimensions = (0.07, 0.07, max(h, 0.001))
                bar.position = (bar.position[0], 0.0, ROBOT_HEIGHT + 0.1 + h / 2)
        self.ball.position = (frame.ball[0], frame.ball[1], 0.11)
        if rays is not None and len(rays):
            self.rays.points = rays.astype(np.float32)  # what viser sends (it would cast the same)
            self.rays.visible = True
        else:
            self.rays.visible = False

    def describe(self, frame: Frame, j: int) -> str:
        """Markdown: the activations of robot j."""
        rows = [f"- **{name}** {_shown(frame.states[j, offset])}" for name, offset in self.slots[j]]
        return "\n".join(rows) or "_no activations in this robot's monitor_"


def _shown(value: float) -> str:
    return f"{value:.3f}" if math.isfinite(value) else "-"


class _View(ABC):
    """What the live and the replay view share: the scene, the robot picker and the rays switch."""

    dt: float  # simulated seconds per cycle

    def __init__(
        self, server: viser.ViserServer, field: Field, platform: RobotPlatform, meta: ViewMeta
    ) -> None:
        self.server, self.field, self.platform = server, field, platform
        self.robot_names = [f"{r['team']} {r['index']}" for r in meta["robots"]]
        self.field_scene = FieldScene(server.scene, field)
        self.team_scene = TeamScene(server.scene, field, platform, meta["robots"], meta["monitors"])
        team_ids = {name: t for t, name in enumerate(meta["teams"])}
        self.caster = RayCaster(
            field,
            platform,
            np.zeros((len(meta["robots"]), 3)),
            [team_ids[r["team"]] for r in meta["robots"]],
            meta["teams"],
        )
        self.playing = False
        self.speed = 1.0
        self._due = 0.0
        # GUI callbacks run on viser's threads, `tick` on the caller's: one at a time.
        self.lock = threading.RLock()

    def add_common_controls(self) -> None:
        gui = self.server.gui
        self.speed_slider = gui.add_slider("speed", min=0.1, max=20.0, step=0.1, initial_value=1.0)
        self.speed_slider.on_update(lambda _: setattr(self, "speed", float(self.speed_slider.value)))
        self.robot_picker = gui.add_dropdown("robot", options=tuple(self.robot_names))
        self.rays_box = gui.add_checkbox("show rays", initial_value=False)
        self.status = gui.add_markdown("")
        self.details = gui.add_markdown("")
        self.robot_picker.on_update(lambda _: self.locked(self.redraw))
        self.rays_box.on_update(lambda _: self.locked(self.redraw))

    def locked(self, action: Callable[Args, None], *args: Args.args, **named: Args.kwargs) -> None:
        """`action(*args)` while no other thread draws."""
        with self.lock:
            action(*args, **named)

    @property
    def selected(self) -> int:
        """The index of the robot the picker shows."""
        return self.robot_names.index(self.robot_picker.value)

    @abstractmethod
    def advance(self, steps: int = 1) -> None:
        """`steps` cycles on (or to the end)."""

    @abstractmethod
    def redraw(self) -> None:
        """Draw the present cycle again."""

    def draw(self, frame: Frame) -> None:
        rays = self.caster.segments(frame, [self.selected]) if self.rays_box.value else None
        self.team_scene.show(frame, rays)
        score = ", ".join(f"{team} {goals}" for team, goals in frame.score.items())
        self.status.content = f"t = {frame.time:.2f} s · score {score}"
        self.details.content = self.team_scene.describe(frame, self.selected)

    def tick(self, wall_seconds: float) -> None:
        """Advance by `wall_seconds` of wall-clock time times the speed, when playing."""
        if not self.playing:
            return
        self._due += wall_seconds * self.speed
        steps = int(self._due / self.dt)
        self._due -= steps * self.dt
        if steps:
            self.locked(self.advance, steps)


class LiveView(_View):
    """A scenario simulated as it is drawn."""

    def __init__(self, server: viser.ViserServer, make_engine: Callable[[], Engine]) -> None:
        self.make_engine = make_engine
        self.engine: Engine = make_engine()
        self.dt = self.engine.dt
        super().__init__(server, self.engine.field, self.engine.platform, self._meta())
        gui = server.gui
        self.play_button = gui.add_button("play")
        self.pause_button = gui.add_button("pause")
        self.step_button = gui.add_button("step")
        self.reset_button = gui.add_button("reset")
        self.play_button.on_click(lambda _: setattr(self, "playing", True))
        self.pause_button.on_click(lambda _: setattr(self, "playing", False))
        self.step_button.on_click(lambda _: self.locked(self.advance, 1))
        self.reset_button.on_click(lambda _: self.locked(self.reset))
        self.add_common_controls()
        self.redraw()

    def _meta(self) -> ViewMeta:
        e = self.engine
        return ViewMeta(
            teams=[t.name for t in e.scenario.teams],
            robots=[RobotLabel(team=e.scenario.teams[t].name, index=i) for t, i, _ in e.robots],
            monitors=[getattr(c, "monitor", None) for c in e.controllers],
        )

    def frame(self) -> Frame:
        e, w = self.engine, self.engine.world
        k = e.writer.count - 1
        if k >= 0:
            states = e.writer.states[k]
        else:  # nothing recorded yet: the states as the controllers start (their reset values)
            states = np.full(e.writer.states.shape[1:], np.nan)
            for j, controller in enumerate(e.controllers):
                row = np.asarray(controller.trace(), dtype=np.float64)[: states.shape[1]]
                states[j, : len(row)] = row
        return Frame(
            e.cycle * e.dt, w.pose.copy(), w.ball.copy(), w.active.copy(), states, dict(e.referee.score)
        )

    def advance(self, steps: int = 1) -> None:
        for _ in range(steps):
            if not self.engine.step():
                self.playing = False
                break
        self.redraw()

    def reset(self) -> None:
        self.engine = self.make_engine()
        self.playing = False
        self.redraw()

    def redraw(self) -> None:
        self.draw(self.frame())
        if self.engine.fault is not None:
            self.status.content += f"\n\n**stopped**: {self.engine.fault}"
        elif self.engine.finished:
            self.status.content += "\n\n**finished**"


class ReplayView(_View):
    """A trace file played back with a time slider."""

    def __init__(
        self, server: viser.ViserServer, trace_path: str | Path, platform: RobotPlatform | None = None
    ) -> None:
        self.trace = read_trace(trace_path)
        meta = self.trace["meta"]
        self.dt = float(meta["cycle"])
        self.cycles = len(self.trace["time"])
        shown = ViewMeta(teams=meta["teams"], robots=meta["robots"], monitors=meta["monitors"])
        super().__init__(server, Field.model_validate(meta["field"]), platform or load_platform(), shown)
        gui = server.gui
        self.slider = gui.add_slider("cycle", min=0, max=max(self.cycles - 1, 1), step=1, initial_value=0)
        self.play_button = gui.add_button("play")
        self.pause_button = gui.add_button("pause")
        self.play_button.on_click(lambda _: setattr(self, "playing", True))
        self.pause_button.on_click(lambda _: setattr(self, "playing", False))
        self.slider.on_update(lambda _: self.locked(self.redraw))
        self.add_common_controls()
        self.redraw()

    def frame(self, k: int) -> Frame:
        t = self.trace
        score = dict(zip(t["meta"]["score_teams"], t["score"][k].tolist(), strict=True))
        return Frame(float(t["time"][k]), t["poses"][k], t["ball"][k], t["active"][k], t["states"][k], score)

    def advance(self, steps: int = 1) -> None:
        k = min(int(self.slider.value) + steps, self.cycles - 1)
        if k == self.cycles - 1:
            self.playing = False
        # viser's `value` has a setter (taking T | ndarray); mypy takes it as read-only because the
        # setter's type differs from the getter's.
        self.slider.value = k  # type: ignore[misc]  # its update callback redraws
        self.redraw()

    def redraw(self) -> None:
        if self.cycles:
            self.draw(self.frame(min(int(self.slider.value), self.cycles - 1)))


def live_engine(
    scenario_file: str | Path, controller: str | None = None, factory: ControllerFactory | None = None
) -> Callable[[], Engine]:
    """A function giving a fresh engine of the scenario each call (the view's reset)."""
    from sim.controllers import controller_factory
    from sim.scenario import load_scenario

    scenario, field = load_scenario(scenario_file)
    make_factory = factory or controller_factory(scenario, scenario_file, controller)
    return lambda: Engine(scenario, field, make_factory)


def serve(view: _View, period: float = 0.02) -> None:
    """Run the view against the wall clock until interrupted."""
    last = time.perf_counter()
    while True:
        time.sleep(period)
        now = time.perf_counter()
        view.tick(now - last)
        last = now
