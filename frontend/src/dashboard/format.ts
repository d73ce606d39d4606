// How the monitor writes a state's value: for a test and a screen reader, and for the eye.

/** Three decimals: what a test and a screen reader need, without float noise: round(0.1 + 0.2) -> 0.3. */
export function round(v: number): number {
  return Math.round(v * 1000) / 1000;
}

/** A value for the legend: three decimals, or exponent form with two for the very
 * large and the very small: 1.5 -> "1.500", 12345 -> "1.23e+4", 0.0001 -> "1.00e-4". */
export function formatValue(v: number): string {
  return Math.abs(v) >= 1000 || (v !== 0 && Math.abs(v) < 0.001) ? v.toExponential(2) : v.toFixed(3);
}
