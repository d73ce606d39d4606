// Values of model documents read with okKeepingFloats (api.ts says why): integral floats are raw
// JSON there where the browser can; these helpers read, parse and show such values.
import { RAW_JSON } from "../api";

/** A number kept as its JSON text (`2.0`): JSON.stringify writes it back as it came. */
export interface RawNumber {
  readonly rawJSON: string;
}
/** A parameter's or an init's value: a boolean, a number, or a float kept as raw JSON. */
export type Scalar = boolean | number | RawNumber;

// JSON.rawJSON and JSON.isRawJSON (Chrome 114, Firefox 135) are not in TypeScript's lib yet.
interface RawJsonApi {
  rawJSON(text: string): RawNumber;
  isRawJSON(value: unknown): value is RawNumber;
}
const raw: RawJsonApi | null = RAW_JSON ? (JSON as unknown as RawJsonApi) : null;

/** Whether `value` is a number kept as raw JSON. */
export const isRawNumber = (value: unknown): value is RawNumber => raw !== null && raw.isRawJSON(value);

/** A number of a document as a JS number (raw JSON floats included), anything else as it is. */
export function plain(value: unknown): unknown {
  return isRawNumber(value) ? Number(value.rawJSON) : value;
}

/** A parameter value as the user typed it: `true`, `3` (int), `2.0` (float); null if it is none. */
export function parseScalar(text: string): Scalar | null {
  const t = text.trim();
  if (t === "true" || t === "false") return t === "true";
  if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) return null;
  const number = Number(t);
  if (!Number.isFinite(number)) return null;
  const float = /[.eE]/.test(t);
  if (float && Number.isInteger(number) && raw) return raw.rawJSON(`${String(number)}.0`);
  return number;
}

/** A scalar value as text for the user: `2.0` for a float that is integral, `true`, `3`. */
export function scalarText(value: unknown): string {
  if (isRawNumber(value)) return value.rawJSON;
  return String(value);
}

/** What a field's text says: its value (undefined: the field goes), or why it is no value. */
export type Parsed<T> = { value: T | undefined; problem?: undefined } | { value?: undefined; problem: string };

/** A value of a document as text for the user: a list in brackets, "" for none. */
export function valueText(value: unknown): string {
  if (value === undefined || value === null) return "";
  if (Array.isArray(value)) return `[${value.map(scalarText).join(", ")}]`;
  return scalarText(value);
}

/** An initial value as typed: `1.0` (a float), `3`, `true`, `[0.0, 1.0]`; `{problem}` if it is none. */
export function parseInit(text: string): Parsed<Scalar | Scalar[]> {
  const t = text.trim();
  if (!t) return { value: undefined };
  const list = /^\[(.*)\]$/s.exec(t);
  const inner = list ? list[1].trim() : t;
  const parts = list ? (inner ? list[1].split(",") : []) : [t];
  const values: Scalar[] = [];
  for (const part of parts) {
    const value = parseScalar(part);
    if (value === null) return { problem: `${part.trim() || "nothing"} is not a number, true or false` };
    values.push(value);
  }
  return { value: list ? values : values[0] };
}

/** A range as typed: `-1.5, 1.5` (or in brackets); `{problem}` unless it is two numbers. */
export function parseRange(text: string): Parsed<Scalar[]> {
  const t = text.trim().replace(/^\[(.*)\]$/s, "$1");
  if (!t) return { value: undefined };
  const values = t.split(",").map(parseScalar);
  if (values.length !== 2 || values.some((v) => v === null || typeof v === "boolean")) {
    return { problem: `${text.trim()} is not a range: write the lowest and highest value, as -1.5, 1.5` };
  }
  return { value: values.filter((v) => v !== null) };
}
