// A time plot of some states of one robot over the rolling window: a uPlot chart made once per
// choice of states (and theme), fed with setData (the chart is never rebuilt for new frames).
import { useEffect, useRef } from "react";
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import type { PlotData } from "./history";
import { PLOT_HEIGHT, plotColors, plotOptions } from "./plotOptions";
import type { TracedState } from "./states";
import { useThemeChanges } from "./themeChanges";
import styles from "./StatePlot.module.css";

interface Props {
  /** The states to draw, in order. */
  series: readonly TracedState[];
  /** uPlot data for them: [times, ...values]. */
  data: PlotData;
  /** What the plot shows, for a screen reader. */
  label: string;
}

export default function StatePlot({ series, data, label }: Props) {
  const box = useRef<HTMLDivElement>(null);
  const chart = useRef<uPlot | null>(null);
  const latest = useRef(data);
  const plotted = useRef(series);
  const theme = useThemeChanges();
  const key = series.map((s) => `${s.name}:${s.cls ?? ""}`).join("|");

  useEffect(() => {
    latest.current = data;
    plotted.current = series;
  });

  useEffect(() => {
    const element = box.current;
    if (element === null) return undefined;
    const style = getComputedStyle(element);
    const colors = plotColors((token) => style.getPropertyValue(token));
    const made = new uPlot(plotOptions(plotted.current, element.clientWidth || 400, colors), latest.current, element);
    chart.current = made;
    const resize = new ResizeObserver(() => {
      const width = element.clientWidth;
      if (width > 0 && width !== made.width) made.setSize({ width, height: PLOT_HEIGHT });
    });
    resize.observe(element);
    return () => {
      resize.disconnect();
      made.destroy();
      chart.current = null;
    };
    // made again only when the choice of states (key) or the theme changes, never for new data
  }, [key, theme]);

  useEffect(() => {
    chart.current?.setData(data);
  }, [data]);

  return (
    <div
      className={styles.plot}
      ref={box}
      role="img"
      aria-label={label}
      data-testid="plot"
      data-series={series.map((s) => s.name).join(",")}
      data-points={data[0].length}
    />
  );
}
