"""`dd-designer bench editor`: frame times of the node editor in real chromium at 1,000 processors.

The service runs in a child process (see server.py) with the built frontend (frontend/dist); a
synthetic model (`codegen.model.synthetic.synthetic_model`) is stored, and Debian's chromium,
driven by Playwright, opens it, pans the canvas and drags a node, while a requestAnimationFrame
loop in the page records the time between frames. A frame longer than 50 ms is a long frame
(the RAIL budget for a response); the figures per phase are the frame count, the median, p95 and
longest frame, and the long frames. Opening also reports the time from the route change to the
drawn graph.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from backend.bench.server import Service, percentile
from backend.core.config import REPO_ROOT

CHROMIUM = Path("/usr/bin/chromium")
FRONTEND = REPO_ROOT / "frontend" / "dist"
LONG_FRAME_MS = 50.0
STEPS = 40  # mouse moves per pan and per drag

START_FRAMES = """() => {
  window.__frames = [];
  window.__recording = true;
  let last = performance.now();
  const tick = (now) => {
    window.__frames.push(now - last);
    last = now;
    if (window.__recording) requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}"""
STOP_FRAMES = "() => { window.__recording = false; return window.__frames; }"

# Drawn: a node is shown (React Flow keeps nodes hidden until it has measured them).
DRAWN = """() => [...document.querySelectorAll('.react-flow__node')].some(
  (n) => getComputedStyle(n).visibility === 'visible')"""

# A point of the canvas with nothing drawn on it, for panning: the first of a grid that hits the pane.
EMPTY_POINT = """() => {
  const box = document.querySelector('[data-testid=graph]').getBoundingClientRect();
  for (let y = box.top + 80; y < box.bottom - 200; y += 20)
    for (let x = box.left + 40; x < box.right - 40; x += 20) {
      const hit = document.elementFromPoint(x, y);
      if (hit && hit.classList.contains('react-flow__pane')) return [x, y];
    }
  return null;
}"""


def frame_figures(frames_ms: list[float]) -> dict:
    """Frame statistics: frame_figures([16, 17, 80]) has n 3, long_frames 1, max_ms 80."""
    if not frames_ms:
        return {"n": 0, "median_ms": 0.0, "p95_ms": 0.0, "max_ms": 0.0, "long_frames": 0}
    return {
        "n": len(frames_ms),
        "median_ms": percentile(frames_ms, 50),
        "p95_ms": percentile(frames_ms, 95),
        "max_ms": max(frames_ms),
        "long_frames": sum(f > LONG_FRAME_MS for f in frames_ms),
    }


def _drag(page, start: tuple[float, float], by: tuple[float, float]) -> None:
    page.mouse.move(*start)
    page.mouse.down()
    for k in range(1, STEPS + 1):
        page.mouse.move(start[0] + by[0] * k / STEPS, start[1] + by[1] * k / STEPS)
    page.mouse.up()


def measure(service: Service, model_id: int, processors: int) -> dict:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path=str(CHROMIUM), headless=True, args=["--no-sandbox"]
        )
        context = browser.new_context(
            base_url=f"http://127.0.0.1:{service.port}",
            viewport={"width": 1400, "height": 900},
            extra_http_headers={"Authorization": f"Bearer {service.token}"},
        )
        page = context.new_page()
        page.set_default_timeout(120_000)
        page.goto("/")
        page.get_by_test_id("models").wait_for()
        figures: dict = {"processors": processors}

        page.evaluate(START_FRAMES)
        start = time.perf_counter()
        page.evaluate(f"() => {{ location.hash = '#/models/{model_id}'; }}")
        page.wait_for_function(DRAWN)
        page.wait_for_function(
            "() => document.querySelector('[data-testid=live-status]')?.textContent === 'live'"
        )
        figures["open_ms"] = (time.perf_counter() - start) * 1e3
        page.wait_for_timeout(1000)  # the frames right after: the first check answer is drawn
        figures["nodes"] = page.locator(".react-flow__node").count()
        figures["open"] = frame_figures(page.evaluate(STOP_FRAMES))

        point = page.evaluate(EMPTY_POINT)
        if point is None:
            raise RuntimeError("no empty point on the canvas to pan from")
        page.evaluate(START_FRAMES)
        _drag(page, tuple(point), (-300, -200))
        figures["pan"] = frame_figures(page.evaluate(STOP_FRAMES))

        node = page.locator(".react-flow__node-processor").filter(visible=True).first.bounding_box()
        if node is None:
            raise RuntimeError("no processor on the screen to drag")
        page.evaluate(START_FRAMES)
        _drag(page, (node["x"] + node["width"] / 2, node["y"] + node["height"] / 2), (120, 80))
        page.wait_for_timeout(300)  # the drop: the draft and the next drawing
        figures["drag"] = frame_figures(page.evaluate(STOP_FRAMES))
        browser.close()
    return figures


def register(subparsers) -> None:
    p = subparsers.add_parser("editor", help="frame times of the node editor in chromium (open, pan, drag)")
    p.add_argument("--processors", type=int, default=1000, help="size of the synthetic model (default 1000)")
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    from codegen.model.synthetic import synthetic_model

    if not (FRONTEND / "index.html").is_file():
        print("frontend/dist is not built: run `make frontend`", file=sys.stderr)
        return 2
    if not CHROMIUM.exists():
        print(f"{CHROMIUM} is missing: run `make browser`", file=sys.stderr)
        return 2
    document = synthetic_model(args.processors)
    with Service() as service:
        created = service.http.post("/api/models", json={"name": "bench_editor", "document": document})
        created.raise_for_status()
        print(f"editor: {len(document['processors'])} processors in chromium ...", file=sys.stderr)
        figures = measure(service, created.json()["id"], len(document["processors"]))
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    print(f"opening: {figures['open_ms']:.0f} ms to the drawn graph ({figures['nodes']} nodes drawn)")
    print(f"{'phase':<6} {'frames':>6} {'median':>10} {'p95':>10} {'max':>10} {'> 50 ms':>8}")
    for phase in ("open", "pan", "drag"):
        f = figures[phase]
        print(
            f"{phase:<6} {f['n']:>6} {f['median_ms']:>7.1f} ms {f['p95_ms']:>7.1f} ms"
            f" {f['max_ms']:>7.1f} ms {f['long_frames']:>8}"
        )
    print("target: panning and dragging without long frames (> 50 ms)")
    return 0
