// How the jobs pages write times, sizes and numbers.

/** The service's times are UTC; older rows may lack the zone, which then means UTC too. */
export function parseTime(text) {
  if (!text) return null;
  return new Date(/[zZ]|[+-]\d\d:\d\d$/.test(text) ? text : `${text}Z`);
}

export function formatTime(text) {
  const time = parseTime(text);
  return time ? time.toLocaleString() : "";
}

/** Seconds between two of the service's times, e.g. "3.2 s"; "" if either is missing. */
export function duration(from, to) {
  const start = parseTime(from);
  const end = parseTime(to);
  if (!start || !end) return "";
  return `${((end - start) / 1000).toFixed(1)} s`;
}

export function formatSize(bytes) {
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KB`;
  return `${(bytes / 1024 / 1024).toFixed(1)} MB`;
}

/** A number for a table: at most `digits` decimals, "–" for null (no shots, no data). */
export function formatNumber(value, digits = 2) {
  if (value === null || value === undefined || Number.isNaN(value)) return "–";
  if (typeof value !== "number") return String(value);
  return Number.isInteger(value) ? String(value) : value.toFixed(digits);
}

export function percent(progress) {
  return Math.round((progress || 0) * 100);
}
