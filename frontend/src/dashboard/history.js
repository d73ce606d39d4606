// The recent past of a run: a ring buffer of rows per robot, so that a long run keeps a bounded
// amount of memory (the last WINDOW_SECONDS of simulated time, give or take a cycle).

export const WINDOW_SECONDS = 10;
const MIN_ROWS = 64;
const MAX_ROWS = 5000; // a run that claims a tiny cycle still costs at most this many rows

/** Rows enough for `seconds` of a stream with `cycle` seconds per frame. */
export function rowsFor(cycle, seconds = WINDOW_SECONDS) {
  const per = Number.isFinite(cycle) && cycle > 0 ? cycle : 0.02;
  return Math.min(MAX_ROWS, Math.max(MIN_ROWS, Math.ceil(seconds / per) + 1));
}

export class StateHistory {
  /** `widths`: values per robot and frame; `capacity`: frames kept. */
  constructor(widths, capacity) {
    this.widths = widths;
    this.capacity = capacity;
    this.times = new Float64Array(capacity);
    this.rows = widths.map((w) => new Float64Array(capacity * w));
    this.present = widths.map(() => new Uint8Array(capacity)); // 0: the robot was not on the field
    this.head = 0; // where the next frame goes
    this.length = 0;
  }

  /** Keep one frame: its simulated time and one row (or null) per robot. */
  push(time, states) {
    const i = this.head;
    this.times[i] = time;
    this.widths.forEach((w, r) => {
      const row = states?.[r];
      const ok = Array.isArray(row) && row.length === w;
      this.present[r][i] = ok ? 1 : 0;
      if (ok) this.rows[r].set(row, i * w);
    });
    this.head = (i + 1) % this.capacity;
    this.length = Math.min(this.length + 1, this.capacity);
  }

  /** The index of the newest frame, or -1 before the first. */
  newest() {
    return this.length ? (this.head - 1 + this.capacity) % this.capacity : -1;
  }

  /** Robot `r`'s value in `column` in the newest frame; null if it was not on the field. */
  latest(r, column) {
    const i = this.newest();
    if (i < 0 || !this.present[r][i]) return null;
    return this.rows[r][i * this.widths[r] + column];
  }

  /**
   * uPlot data for robot `r`: [times, ...one array per column], oldest first, the frames of the
   * last `seconds` of simulated time; null where the robot was not on the field.
   */
  series(r, columns, seconds = WINDOW_SECONDS) {
    const n = this.length;
    const start = (this.head - n + this.capacity) % this.capacity;
    const last = this.times[this.newest()];
    let skip = 0;
    while (skip < n && this.times[(start + skip) % this.capacity] < last - seconds) skip++;
    const count = n - skip;
    const times = new Array(count);
    const values = columns.map(() => new Array(count));
    const w = this.widths[r];
    const rows = this.rows[r];
    const present = this.present[r];
    for (let k = 0; k < count; k++) {
      const i = (start + skip + k) % this.capacity;
      times[k] = this.times[i];
      const here = present[i];
      for (let c = 0; c < columns.length; c++) values[c][k] = here ? rows[i * w + columns[c]] : null;
    }
    return [times, ...values];
  }
}
