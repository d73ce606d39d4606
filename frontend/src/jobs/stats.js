// Means and 95 % intervals over a benchmark's seeds (Student's t, since a benchmark runs a few
// seeds: 5 by default). The service's summary has the means only; the per-seed metrics it sends
// along (`result.runs`) give the spread.

// t quantiles at 0.975 for 1..30 degrees of freedom; above 30 the normal's 1.96 is close enough
// (t(0.975, 60) = 2.000, t(0.975, 100) = 1.984).
const T975 = [
  12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.16, 2.145, 2.131,
  2.12, 2.11, 2.101, 2.093, 2.086, 2.08, 2.074, 2.069, 2.064, 2.06, 2.056, 2.052, 2.048, 2.045, 2.042,
];

function tQuantile(df) {
  return df <= T975.length ? T975[df - 1] : 1.96;
}

/** {mean, low, high, n} of the numbers in `values` (nulls left out); low/high null for n < 2. */
export function meanInterval(values) {
  const xs = values.filter((v) => typeof v === "number" && Number.isFinite(v));
  const n = xs.length;
  if (!n) return { mean: null, low: null, high: null, n };
  const mean = xs.reduce((a, b) => a + b, 0) / n;
  if (n < 2) return { mean, low: null, high: null, n };
  const variance = xs.reduce((a, x) => a + (x - mean) ** 2, 0) / (n - 1);
  const half = (tQuantile(n - 1) * Math.sqrt(variance)) / Math.sqrt(n);
  return { mean, low: mean - half, high: mean + half, n };
}

/** The rows of a benchmark's comparison: per metric, the values of each seed run of one side. */
export function benchmarkRows(runs) {
  const sides = Object.keys(runs || {});
  const teams = [...new Set(sides.flatMap((side) => runs[side].flatMap((m) => Object.keys(m.score || {}))))].sort();
  const metric = (label, of) => ({
    label,
    sides: Object.fromEntries(sides.map((side) => [side, meanInterval(runs[side].map(of))])),
  });
  return [
    metric("save rate (saved / on target)", (m) => (m.shots?.on_target ? m.shots.saved / m.shots.on_target : null)),
    ...teams.map((team) => metric(`goals scored by ${team}`, (m) => m.score?.[team] ?? 0)),
    metric("shots saved", (m) => m.shots?.saved),
    metric("goals conceded (shots)", (m) => m.shots?.goals),
  ];
}
