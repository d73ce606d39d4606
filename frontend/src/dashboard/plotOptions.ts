// What a robot's time plot looks like (uPlot options): the rolling window of simulated time, the
// activations on a 0..1 axis of their own, and the colours of the present theme, which the page
// reads from the design tokens (theme/tokens.css) when it makes the plot.
import type uPlot from "uplot";
import { WINDOW_SECONDS } from "./history";
import type { TracedState } from "./states";

export const PLOT_HEIGHT = 180;
// uPlot's Axis.Side is an ambient const enum, whose members isolatedModules cannot read (and the
// built code could not either: uPlot has no runtime object for it), so its numbers are written here.
// eslint-disable-next-line @typescript-eslint/no-unsafe-enum-assignment -- Side.Right, see above
const RIGHT = 1 as uPlot.Axis.Side;
// eslint-disable-next-line @typescript-eslint/no-unsafe-enum-assignment -- Side.Left, see above
const LEFT = 3 as uPlot.Axis.Side;

/** The tokens the series are drawn in, in turn (a ninth series takes the first again). */
export const SERIES_TOKENS: readonly string[] = [
  "--series-1",
  "--series-2",
  "--series-3",
  "--series-4",
  "--series-5",
  "--series-6",
  "--series-7",
  "--series-8",
];

/** The token of the `i`-th series, as a CSS value: seriesColor(0) -> "var(--series-1)". */
export function seriesColor(i: number): string {
  return `var(${SERIES_TOKENS[i % SERIES_TOKENS.length]})`;
}

/** The colours a canvas needs (it cannot resolve var(--...) itself). */
export interface PlotColors {
  /** Axis labels and tick values. */
  text: string;
  /** Axis lines and ticks. */
  axis: string;
  grid: string;
  series: string[];
}

/** The plot's colours from `read(token)`, e.g. getComputedStyle(element).getPropertyValue. */
export function plotColors(read: (token: string) => string): PlotColors {
  const value = (token: string) => read(token).trim();
  return {
    text: value("--muted"),
    axis: value("--line-strong"),
    grid: value("--line"),
    series: SERIES_TOKENS.map(value),
  };
}

/** The x range: [0, window] until the run is longer than the window, then the last window. */
export function rolling(_u: unknown, min: number | null, max: number | null): uPlot.Range.MinMax {
  if (min === null || max === null) return [0, WINDOW_SECONDS];
  const low = max - WINDOW_SECONDS;
  return low < min ? [min, min + WINDOW_SECONDS] : [low, max];
}

type PlottedState = Pick<TracedState, "name" | "cls">;

/** uPlot's options for `series` at `width` pixels, drawn in `colors`. */
export function plotOptions(series: readonly PlottedState[], width: number, colors: PlotColors): uPlot.Options {
  const hasActivation = series.some((s) => s.cls === "activation");
  const hasOther = series.some((s) => s.cls !== "activation");
  const themed = (grid: boolean): uPlot.Axis => ({
    stroke: colors.text,
    grid: { show: grid, stroke: colors.grid, width: 1 },
    ticks: { stroke: colors.axis, width: 1 },
  });
  const axes: uPlot.Axis[] = [{ ...themed(true), label: "simulated time (s)", size: 36 }];
  if (hasActivation) axes.push({ ...themed(true), scale: "activation", label: "activation", size: 44 });
  if (hasOther) {
    // beside the activations' 0..1 the other states get their own axis on the right
    axes.push({ ...themed(!hasActivation), scale: "y", side: hasActivation ? RIGHT : LEFT, size: 50 });
  }
  return {
    width,
    height: PLOT_HEIGHT,
    legend: { show: false }, // the plot's parent shows the newest values itself
    cursor: { drag: { x: false, y: false } },
    scales: {
      x: { time: false, range: rolling },
      activation: { range: [0, 1] },
      y: {},
    },
    axes,
    series: [
      {},
      ...series.map((s, i) => ({
        label: s.name,
        scale: s.cls === "activation" ? "activation" : "y",
        stroke: colors.series[i % colors.series.length],
        width: 1.5,
      })),
    ],
  };
}
