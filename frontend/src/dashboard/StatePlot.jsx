// A time plot of some states of one robot over the rolling window: a uPlot chart made once per
// choice of states, fed with setData (the chart is never rebuilt for new frames).
import { useEffect, useRef } from "react";
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { WINDOW_SECONDS } from "./history";
import "./dashboard.css";

export const COLORS = [
  "#6a1b9a",
  "#2f6fde",
  "#ef6c00",
  "#2e7d32",
  "#c62828",
  "#00838f",
  "#8d6e63",
  "#ad1457",
];
const HEIGHT = 180;

/** The x range: [0, window] until the run is longer than the window, then the last window. */
function rolling(_u, min, max) {
  if (min === null || max === null) return [0, WINDOW_SECONDS];
  const low = max - WINDOW_SECONDS;
  return low < min ? [min, min + WINDOW_SECONDS] : [low, max];
}

function options(series, width) {
  const hasActivation = series.some((s) => s.cls === "activation");
  const hasOther = series.some((s) => s.cls !== "activation");
  const axes = [{ label: "simulated time (s)", size: 36 }];
  if (hasActivation) axes.push({ scale: "activation", label: "activation", size: 44 });
  if (hasOther) {
    // beside the activations' 0..1 the other states get their own axis on the right
    axes.push({ scale: "y", side: hasActivation ? 1 : 3, grid: { show: !hasActivation }, size: 50 });
  }
  return {
    width,
    height: HEIGHT,
    legend: { show: false }, // StatePlot's parent shows the newest values itself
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
        stroke: COLORS[i % COLORS.length],
        width: 1.5,
      })),
    ],
  };
}

/** `series`: the states to draw ({name, cls}); `data`: uPlot data for them ([times, ...values]). */
export default function StatePlot({ series, data, label }) {
  const box = useRef(null);
  const chart = useRef(null);
  const latest = useRef(data);
  latest.current = data;
  const key = series.map((s) => `${s.name}:${s.cls}`).join("|");

  useEffect(() => {
    const element = box.current;
    const made = new uPlot(options(series, element.clientWidth || 400), latest.current, element);
    chart.current = made;
    const resize = new ResizeObserver(() => {
      const width = element.clientWidth;
      if (width > 0 && width !== made.width) made.setSize({ width, height: HEIGHT });
    });
    resize.observe(element);
    return () => {
      resize.disconnect();
      made.destroy();
      chart.current = null;
    };
    // made again only when the choice of states changes (key), never for new data
  }, [key]);

  useEffect(() => {
    chart.current?.setData(data);
  }, [data]);

  return (
    <div
      className="dd-plot"
      ref={box}
      role="img"
      aria-label={label}
      data-testid="plot"
      data-series={series.map((s) => s.name).join(",")}
      data-points={data[0].length}
    />
  );
}
