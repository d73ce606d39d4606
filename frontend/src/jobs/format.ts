// How the jobs pages write times, sizes and numbers.

/** The service's times are UTC; older rows may lack the zone, which then means UTC too. */
export function parseTime(text: string | null | undefined): Date | null {
  if (!text) return null;
  return new Date(/[zZ]|[+-]\d\d:\d\d$/.test(text) ? text : `${text}Z`);
}

/** A time of the service in the browser's locale and zone; "" for none. */
export function formatTime(text: string | null | undefined): string {
  const time = parseTime(text);
  return time ? time.toLocaleString() : "";
}

/** Seconds between two of the service's times, e.g. "3.2 s"; "" if either is missing. */
export function duration(from: string | null | undefined, to: string | null | undefined): string {
  const start = parseTime(from);
  const end = parseTime(to);
  if (!start || !end) return "";
  return `${((end.getTime() - start.getTime()) / 1000).toFixed(1)} s`;
}

/** A file size: "512 B", "1.5 KB", "2.0 MB". */
export function formatSize(bytes: number): string {
  if (bytes < 1024) return `${bytes} B`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KB`;
  return `${(bytes / 1024 / 1024).toFixed(1)} MB`;
}

/** A number for a table: at most `digits` decimals, "–" for null (no shots, no data). */
export function formatNumber(value: number | null | undefined, digits = 2): string {
  if (value === null || value === undefined || Number.isNaN(value)) return "–";
  return Number.isInteger(value) ? String(value) : value.toFixed(digits);
}

/** A job's progress (0..1) as a whole percentage. */
export function percent(progress: number | null | undefined): number {
  return Math.round((progress ?? 0) * 100);
}

/** What to show of a caught error: its message (an ApiError's is the service's refusal). */
export function errorMessage(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

/** Whether a caught error is the abort of a request the page no longer needs. */
export function isAbort(error: unknown): boolean {
  return error instanceof DOMException && error.name === "AbortError";
}

/** A job parameter as the job's page writes it: a list joined by commas, else the value. */
export function paramText(value: unknown): string {
  if (Array.isArray(value)) return value.map(paramText).join(", ");
  if (typeof value === "object" && value !== null) return JSON.stringify(value);
  return String(value);
}
