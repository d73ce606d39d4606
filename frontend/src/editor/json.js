// Values of model documents read with api(path, { keepFloats: true }): integral floats are raw
// JSON there (api.js says why); these helpers read, parse and show such values.
import { RAW_JSON as RAW } from "../api";

/** A number of a document as a JS number (raw JSON floats included), anything else as it is. */
export function plain(value) {
  return RAW && JSON.isRawJSON(value) ? Number(value.rawJSON) : value;
}

/** A parameter value as the user typed it: `true`, `3` (int), `2.0` (float); null if it is none. */
export function parseScalar(text) {
  const t = text.trim();
  if (t === "true" || t === "false") return t === "true";
  if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t)) return null;
  const number = Number(t);
  if (!Number.isFinite(number)) return null;
  const float = /[.eE]/.test(t);
  if (float && Number.isInteger(number)) return RAW ? JSON.rawJSON(String(number) + ".0") : number;
  return number;
}

/** A scalar value as text for the user: `2.0` for a float that is integral, `true`, `3`. */
export function scalarText(value) {
  if (RAW && JSON.isRawJSON(value)) return value.rawJSON;
  return String(value);
}
