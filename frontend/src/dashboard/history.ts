// The recent past of a run: a ring buffer of rows per robot, so that a long run keeps a bounded
// amount of memory (the last WINDOW_SECONDS of simulated time, give or take a cycle).

export const WINDOW_SECONDS = 10;
const MIN_ROWS = 64;
const MAX_ROWS = 5000; // a run that claims a tiny cycle still costs at most this many rows
const DEFAULT_CYCLE = 0.02; // seconds; what a run that does not say its cycle is taken to have

/** uPlot's data for one plot: the times, then one array per series (null: no value there). */
export type PlotData = [number[], ...(number | null)[][]];

/** Rows enough for `seconds` of a stream with `cycle` seconds per frame: rowsFor(0.02) -> 501. */
export function rowsFor(cycle: number | null | undefined, seconds = WINDOW_SECONDS): number {
  const per = typeof cycle === "number" && Number.isFinite(cycle) && cycle > 0 ? cycle : DEFAULT_CYCLE;
  return Math.min(MAX_ROWS, Math.max(MIN_ROWS, Math.ceil(seconds / per) + 1));
}

export class StateHistory {
  /** Values per robot and frame. */
  readonly widths: readonly number[];
  /** Frames kept; the oldest goes when one more comes. */
  readonly capacity: number;
  readonly times: Float64Array;
  /** Per robot, `capacity` rows of its width, one after the other. */
  readonly rows: Float64Array[];
  /** Per robot and row: 1 if it was on the field in that frame, 0 if not. */
  readonly present: Uint8Array[];
  /** Where the next frame goes. */
  head = 0;
  /** Frames kept so far (at most `capacity`). */
  length = 0;

  constructor(widths: readonly number[], capacity: number) {
    this.widths = widths;
    this.capacity = capacity;
    this.times = new Float64Array(capacity);
    this.rows = widths.map((w) => new Float64Array(capacity * w));
    this.present = widths.map(() => new Uint8Array(capacity));
  }

  /** Keep one frame: its simulated time and one row (or null) per robot; `null` for all of them
   * is a gap (no robot has values there). A row of the wrong width counts as not on the field. */
  push(time: number, states: readonly (readonly number[] | null)[] | null): void {
    const i = this.head;
    this.times[i] = time;
    this.widths.forEach((w, r) => {
      const row = states?.[r] ?? null;
      const fits = Array.isArray(row) && row.length === w;
      this.present[r][i] = fits ? 1 : 0;
      if (fits) this.rows[r].set(row, i * w);
    });
    this.head = (i + 1) % this.capacity;
    this.length = Math.min(this.length + 1, this.capacity);
  }

  /** The index of the newest frame, or -1 before the first. */
  newest(): number {
    return this.length ? (this.head - 1 + this.capacity) % this.capacity : -1;
  }

  /** Whether robot `r` was on the field in the newest frame (false before the first). */
  onField(r: number): boolean {
    const i = this.newest();
    return i >= 0 && this.present[r][i] === 1;
  }

  /** Robot `r`'s value in `column` in the newest frame; null if it was not on the field. */
  latest(r: number, column: number): number | null {
    const i = this.newest();
    if (i < 0 || !this.present[r][i]) return null;
    return this.rows[r][i * this.widths[r] + column];
  }

  /**
   * uPlot data for robot `r`: [times, ...one array per column], oldest first, the frames of the
   * last `seconds` of simulated time; null where the robot was not on the field.
   */
  series(r: number, columns: readonly number[], seconds = WINDOW_SECONDS): PlotData {
    const n = this.length;
    const start = (this.head - n + this.capacity) % this.capacity;
    const last = n ? this.times[this.newest()] : 0;
    let skip = 0;
    while (skip < n && this.times[(start + skip) % this.capacity] < last - seconds) skip++;
    const count = n - skip;
    const times = new Array<number>(count);
    const values = columns.map(() => new Array<number | null>(count));
    const w = this.widths[r];
    const rows = this.rows[r];
    const present = this.present[r];
    for (let k = 0; k < count; k++) {
      const i = (start + skip + k) % this.capacity;
      times[k] = this.times[i];
      const here = present[i] === 1;
      for (let c = 0; c < columns.length; c++) values[c][k] = here ? rows[i * w + columns[c]] : null;
    }
    return [times, ...values];
  }
}
