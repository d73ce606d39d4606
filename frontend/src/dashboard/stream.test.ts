import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { NO_FRAMES, closeText, describeRun, gapBefore, parseRunMessage, takeBatch, type RunCounters } from "./stream";
import { StateHistory } from "./history";

/** A frame of seq `seq` at `time`, with one robot of width 1 whose value is `value`. */
function frame(seq: number, time: number, value: number | null, sent: number | null = null): Schemas["Frame"] {
  return { seq, cycle: seq, time, hub: 0, sent, states: [value === null ? null : [value]] };
}

function batch(frames: Schemas["Frame"][], droppedTotal = 0, dropped = 0): Schemas["RunFrames"] {
  return { type: "frames", run: "r", dropped, dropped_total: droppedTotal, frames };
}

describe("closeText", () => {
  it("says why the service refused, with the code", () => {
    expect(closeText("late", 4404, "no live run late")).toBe("Run late: no live run late (code 4404).");
  });

  it("names the HTTP status of a refusal without a reason", () => {
    expect(closeText("r", 4403, "")).toBe("Run r: refused with HTTP status 403 (code 4403).");
  });

  it("says the connection was lost for any other code", () => {
    expect(closeText("r", 1006, "")).toBe("The connection to run r was lost (code 1006).");
    expect(closeText("r", 1011, "server error")).toBe("The connection to run r was lost: server error (code 1011).");
    expect(closeText("r", 5000, "")).toBe("The connection to run r was lost (code 5000).");
  });
});

describe("parseRunMessage", () => {
  it("reads the three messages of the run socket", () => {
    expect(parseRunMessage('{"type": "end", "run": "r", "frames": 3}')).toEqual({ type: "end", run: "r", frames: 3 });
    expect(parseRunMessage('{"type": "frames", "run": "r", "dropped": 0, "dropped_total": 0, "frames": []}')?.type).toBe("frames");
    expect(parseRunMessage('{"type": "describe", "run": "r", "description": {"robots": []}}')?.type).toBe("describe");
  });

  it("takes anything else for nothing", () => {
    for (const text of ["not json", "null", "3", '"end"', "{}", '{"type": "hello"}', '{"type": 1}']) {
      expect(parseRunMessage(text)).toBeNull();
    }
  });
});

describe("describeRun", () => {
  it("makes the robots and a history sized for their widths and the cycle", () => {
    const { robots, cycle, history } = describeRun({
      cycle: 0.02,
      robots: [
        { name: "keeper", team: "blue", width: null, monitor: { states: [{ name: "a_keep", class: "activation", offset: null, size: null, range: null }] } },
        { name: null, team: null, width: 2, monitor: null },
      ],
    });
    expect(cycle).toBe(0.02);
    expect(robots).toEqual([
      { name: "keeper", team: "blue", states: [{ name: "a_keep", cls: "activation", column: 0, range: null }] },
      {
        name: "robot-1",
        team: null,
        states: [
          { name: "s0", cls: null, column: 0, range: null },
          { name: "s1", cls: null, column: 1, range: null },
        ],
      },
    ]);
    expect(history.widths).toEqual([1, 2]);
    expect(history.capacity).toBe(501);
  });

  it("takes a run that does not say its cycle as one of 0.02 s", () => {
    const { cycle, history } = describeRun({ cycle: null, robots: [] });
    expect(cycle).toBeNull();
    expect(history.capacity).toBe(501);
  });
});

describe("gapBefore", () => {
  const after = (frames: number, time: number): RunCounters => ({ ...NO_FRAMES, frames, received: frames, time });

  it("is halfway between the newest frame and one that follows dropped ones", () => {
    expect(gapBefore(after(10, 0.18), frame(15, 0.3, 1))).toBeCloseTo(0.24);
  });

  it("is none for the next frame in order", () => {
    expect(gapBefore(after(10, 0.18), frame(10, 0.2, 1))).toBeNull();
  });

  it("is none for the first frame a page gets, whatever its seq (it joined late)", () => {
    expect(gapBefore(NO_FRAMES, frame(70, 1.4, 1))).toBeNull();
  });
});

describe("takeBatch", () => {
  it("keeps every frame and counts them", () => {
    const history = new StateHistory([1], 64);
    const counters = takeBatch(history, NO_FRAMES, batch([frame(0, 0, 1), frame(1, 0.02, 2), frame(2, 0.04, 3)]), 100);
    expect(counters).toEqual({ frames: 3, received: 3, droppedTotal: 0, time: 0.04, latency: null });
    expect(history.series(0, [0])).toEqual([
      [0, 0.02, 0.04],
      [1, 2, 3],
    ]);
  });

  it("leaves a gap where the service dropped frames for this page, and says how many in all", () => {
    const history = new StateHistory([1], 64);
    let counters = takeBatch(history, NO_FRAMES, batch([frame(0, 0, 1), frame(1, 1, 2)]), 0);
    counters = takeBatch(history, counters, batch([frame(5, 5, 6), frame(6, 6, 7)], 3, 3), 0);
    expect(counters.frames).toBe(7);
    expect(counters.received).toBe(4);
    expect(counters.droppedTotal).toBe(3);
    expect(history.series(0, [0])).toEqual([
      [0, 1, 3, 5, 6],
      [1, 2, null, 6, 7],
    ]);
  });

  it("starts without a gap when the page joins a run under way", () => {
    const history = new StateHistory([1], 64);
    const counters = takeBatch(history, NO_FRAMES, batch([frame(70, 1.4, 1), frame(71, 1.42, 2)]), 0);
    expect(counters.frames).toBe(72);
    expect(history.length).toBe(2);
  });

  it("measures the latency from the newest frame the source stamped", () => {
    const history = new StateHistory([1], 64);
    const counters = takeBatch(history, NO_FRAMES, batch([frame(0, 0, 1, 99.5), frame(1, 0.02, 1, null)]), 100.25);
    expect(counters.latency).toBeCloseTo(0.75);
    const later = takeBatch(history, counters, batch([frame(2, 0.04, 1, 100.2)]), 100.25);
    expect(later.latency).toBeCloseTo(0.05);
  });

  it("keeps a robot not on the field as a gap of its own", () => {
    const history = new StateHistory([1], 64);
    takeBatch(history, NO_FRAMES, batch([frame(0, 0, 1), frame(1, 0.02, null)]), 0);
    expect(history.onField(0)).toBe(false);
    expect(history.latest(0, 0)).toBeNull();
  });

  it("counts an empty batch's drops and leaves the rest as it was", () => {
    const history = new StateHistory([1], 64);
    const before: RunCounters = { frames: 5, received: 5, droppedTotal: 1, time: 0.1, latency: 0.2 };
    expect(takeBatch(history, before, batch([], 4), 0)).toEqual({ ...before, droppedTotal: 4 });
    expect(history.length).toBe(0);
  });
});
