import { describe, expect, it } from "vitest";
import { PLOT_HEIGHT, SERIES_TOKENS, plotColors, plotOptions, rolling, seriesColor, type PlotColors } from "./plotOptions";

const COLORS: PlotColors = { text: "T", axis: "A", grid: "G", series: ["s1", "s2", "s3"] };

describe("rolling", () => {
  it("shows the first window until the run is longer", () => {
    expect(rolling(null, null, null)).toEqual([0, 10]);
    expect(rolling(null, 0, 4)).toEqual([0, 10]);
    expect(rolling(null, 2, 6)).toEqual([2, 12]);
  });

  it("then the last window", () => {
    expect(rolling(null, 0, 25)).toEqual([15, 25]);
  });
});

describe("plotColors", () => {
  it("reads the tokens for text, axes, grid and each series", () => {
    const read = (token: string) => ` ${token.slice(2)} `; // getPropertyValue keeps the spaces
    const colors = plotColors(read);
    expect(colors.text).toBe("muted");
    expect(colors.axis).toBe("line-strong");
    expect(colors.grid).toBe("line");
    expect(colors.series).toEqual(SERIES_TOKENS.map((t) => t.slice(2)));
  });
});

describe("seriesColor", () => {
  it("names a token, the same for the legend as for the line, in turn", () => {
    expect(seriesColor(0)).toBe("var(--series-1)");
    expect(seriesColor(1)).toBe("var(--series-2)");
    expect(seriesColor(SERIES_TOKENS.length)).toBe(seriesColor(0));
  });
});

describe("plotOptions", () => {
  it("puts activations on a 0..1 axis and the other states on their own on the right", () => {
    const options = plotOptions(
      [
        { name: "a_keep", cls: "activation" },
        { name: "u", cls: "actuator" },
      ],
      420,
      COLORS,
    );
    expect(options.width).toBe(420);
    expect(options.height).toBe(PLOT_HEIGHT);
    expect(options.scales?.activation.range).toEqual([0, 1]);
    expect(options.axes?.map((a) => [a.scale, a.side, a.grid?.show])).toEqual([
      [undefined, undefined, true],
      ["activation", undefined, true],
      ["y", 1, false],
    ]);
    expect(options.series.slice(1).map((s) => [s.label, s.scale, s.stroke])).toEqual([
      ["a_keep", "activation", "s1"],
      ["u", "y", "s2"],
    ]);
  });

  it("gives states without activations one axis on the left, with the grid", () => {
    const options = plotOptions([{ name: "u", cls: "actuator" }], 300, COLORS);
    expect(options.axes?.map((a) => [a.scale, a.side, a.grid?.show])).toEqual([
      [undefined, undefined, true],
      ["y", 3, true],
    ]);
  });

  it("draws text, grid and ticks in the theme's colours", () => {
    const options = plotOptions([{ name: "a", cls: "activation" }], 300, COLORS);
    for (const axis of options.axes ?? []) {
      expect(axis.stroke).toBe("T");
      expect(axis.grid?.stroke).toBe("G");
      expect(axis.ticks?.stroke).toBe("A");
    }
  });

  it("takes the series colours in turn", () => {
    const series = ["a", "b", "c", "d"].map((name) => ({ name, cls: null }));
    expect(plotOptions(series, 300, COLORS).series.slice(1).map((s) => s.stroke)).toEqual(["s1", "s2", "s3", "s1"]);
  });
});
