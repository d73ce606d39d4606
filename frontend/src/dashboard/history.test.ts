import { describe, expect, it } from "vitest";
import { StateHistory, WINDOW_SECONDS, rowsFor } from "./history";

describe("rowsFor", () => {
  it("keeps the window and one frame more", () => {
    expect(rowsFor(0.02)).toBe(501); // 10 s / 0.02 s + 1
    expect(rowsFor(0.5)).toBe(64); // 21 rows, raised to the least
    expect(rowsFor(0.1, 20)).toBe(201);
  });

  it("takes 0.02 s for a cycle that is missing or no number of seconds", () => {
    for (const cycle of [null, undefined, 0, -1, Number.NaN, Number.POSITIVE_INFINITY]) expect(rowsFor(cycle)).toBe(501);
  });

  it("bounds a tiny cycle and a long one", () => {
    expect(rowsFor(0.0001)).toBe(5000);
    expect(rowsFor(60)).toBe(64);
  });
});

/** A history of one robot of width 2 and one of width 1, with room for `capacity` frames. */
function twoRobots(capacity: number): StateHistory {
  return new StateHistory([2, 1], capacity);
}

describe("StateHistory", () => {
  it("has nothing before the first frame", () => {
    const h = twoRobots(4);
    expect(h.newest()).toBe(-1);
    expect(h.latest(0, 0)).toBeNull();
    expect(h.onField(0)).toBe(false);
    expect(h.series(0, [0, 1])).toEqual([[], [], []]);
  });

  it("keeps a frame's rows per robot and reads the newest", () => {
    const h = twoRobots(4);
    h.push(0.0, [[1, 2], [3]]);
    h.push(0.1, [[4, 5], [6]]);
    expect(h.length).toBe(2);
    expect(h.newest()).toBe(1);
    expect(h.latest(0, 0)).toBe(4);
    expect(h.latest(0, 1)).toBe(5);
    expect(h.latest(1, 0)).toBe(6);
    expect(h.series(0, [1, 0])).toEqual([
      [0.0, 0.1],
      [2, 5],
      [1, 4],
    ]);
  });

  it("wraps around: the oldest frames go, the series stays oldest first", () => {
    const h = twoRobots(3);
    for (let k = 0; k < 5; k++) h.push(k, [[k, 10 * k], [100 * k]]);
    expect(h.length).toBe(3);
    expect(h.head).toBe(2); // 5 frames into 3 rows: the next goes to row 2
    expect(h.newest()).toBe(1);
    expect(h.latest(0, 1)).toBe(40);
    expect(h.series(0, [0, 1])).toEqual([
      [2, 3, 4],
      [2, 3, 4],
      [20, 30, 40],
    ]);
    expect(h.series(1, [0])).toEqual([
      [2, 3, 4],
      [200, 300, 400],
    ]);
  });

  it("keeps no values for a robot that is not on the field, or whose row has the wrong width", () => {
    const h = twoRobots(4);
    h.push(0, [[1, 2], [3]]);
    h.push(1, [null, [4]]);
    h.push(2, [[5], [6]]); // one value where two belong
    expect(h.onField(0)).toBe(false);
    expect(h.onField(1)).toBe(true);
    expect(h.latest(0, 0)).toBeNull();
    expect(h.series(0, [0])).toEqual([
      [0, 1, 2],
      [1, null, null],
    ]);
  });

  it("takes a frame without rows as a gap for every robot", () => {
    const h = twoRobots(4);
    h.push(0, [[1, 2], [3]]);
    h.push(0.5, null);
    h.push(1, [[4, 5], [6]]);
    expect(h.series(0, [1])).toEqual([
      [0, 0.5, 1],
      [2, null, 5],
    ]);
    expect(h.series(1, [0])).toEqual([
      [0, 0.5, 1],
      [3, null, 6],
    ]);
  });

  it("reads a wrapped gap back in its place", () => {
    const h = new StateHistory([1], 2);
    h.push(0, [[1]]);
    h.push(1, null);
    h.push(2, [[3]]); // the first row goes
    expect(h.series(0, [0])).toEqual([
      [1, 2],
      [null, 3],
    ]);
  });

  it("gives the frames of the last WINDOW_SECONDS of simulated time only", () => {
    // 60 frames half a second apart, as the browser test pushes them: 21 of them are in 10 s
    const h = new StateHistory([1], rowsFor(0.5));
    for (let k = 0; k < 60; k++) h.push(0.2 + k * 0.5, [[k]]);
    const [times, values] = h.series(0, [0]);
    expect(times).toHaveLength(21);
    expect(times[0]).toBeCloseTo(19.7);
    expect(times[20]).toBeCloseTo(29.7);
    expect(values[0]).toBe(39);
    expect(values[20]).toBe(59);
    expect(WINDOW_SECONDS).toBe(10);
  });

  it("gives a shorter window when asked", () => {
    const h = new StateHistory([1], 10);
    for (let k = 0; k < 10; k++) h.push(k, [[k]]);
    expect(h.series(0, [0], 2)).toEqual([
      [7, 8, 9],
      [7, 8, 9],
    ]);
  });
});
