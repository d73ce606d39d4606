import { describe, expect, it } from "vitest";
import { boundsOf, openingViewport, READABLE_ZOOM, visibleRect } from "./viewport";

const pane = { width: 1000, height: 700 };

describe("openingViewport", () => {
  it("fits a drawing that fits at a readable zoom, centred", () => {
    const { viewport, fits } = openingViewport({ x: 100, y: 50, width: 800, height: 400 }, pane);
    expect(fits).toBe(true);
    expect(viewport.zoom).toBeGreaterThanOrEqual(READABLE_ZOOM);
    const shown = visibleRect(viewport, pane);
    expect(shown.x).toBeLessThanOrEqual(100);
    expect(shown.x + shown.width).toBeGreaterThanOrEqual(900);
    expect(shown.y + shown.height / 2).toBeCloseTo(250); // centred
  });

  it("does not blow a small drawing up beyond 1.5", () => {
    expect(openingViewport({ x: 0, y: 0, width: 100, height: 50 }, pane).viewport.zoom).toBe(1.5);
  });

  it("opens a drawing too big to fit readably at the readable zoom on its top-left corner", () => {
    // the goalkeeper's drawing is about 1,500 px wide: fitting it would take a zoom of 0.65
    const { viewport, fits } = openingViewport({ x: -40, y: 10, width: 1500, height: 900 }, pane);
    expect(fits).toBe(false);
    expect(viewport.zoom).toBe(READABLE_ZOOM);
    const shown = visibleRect(viewport, pane);
    expect(shown.x).toBeCloseTo(-40 - 24);
    expect(shown.y).toBeCloseTo(10 - 56); // below the toolbar
  });
});

describe("boundsOf", () => {
  it("spans the nodes with their measured or assumed sizes", () => {
    const bounds = boundsOf([
      { type: "processor", position: { x: 0, y: 0 } },
      { type: "state", position: { x: 300, y: 100 }, measured: { width: 80, height: 26 } },
    ]);
    expect(bounds).toEqual({ x: 0, y: 0, width: 380, height: 126 });
    expect(boundsOf([])).toEqual({ x: 0, y: 0, width: 0, height: 0 });
  });
});
