// Model documents as JSON without losing the type of a number: `2.0` stays a float.
//
// The model format takes a parameter's type from its value (`H: 2.0` is a float, `3` an int,
// docs/language.md), and JSON.parse turns 2.0 into 2, so that saving a draft would make H an int
// and `1 / H` an integer division. Where the browser offers the source text of parsed values and
// raw JSON (JSON.rawJSON, Chrome 114, Firefox 135), such numbers are kept as raw JSON, which
// JSON.stringify writes back as it came; elsewhere they become plain numbers.
import { ApiError, describeError } from "../api.js";

const RAW = typeof JSON.rawJSON === "function";

function keepFloats(_key, value, context) {
  if (RAW && typeof value === "number" && Number.isInteger(value) && /[.eE]/.test(context?.source ?? "")) {
    return JSON.rawJSON(context.source);
  }
  return value;
}

/** JSON text to a value, integral floats kept as floats. */
export function parseModelJson(text) {
  return JSON.parse(text, keepFloats);
}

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

/** GET a path of the API, documents with their floats kept; refusals are ApiErrors as in api.js. */
export async function getModelJson(path) {
  let response;
  try {
    response = await fetch(`/api${path}`, { credentials: "same-origin" });
  } catch {
    throw new ApiError(0, "the service cannot be reached", null);
  }
  const text = await response.text();
  let data = null;
  try {
    data = text ? parseModelJson(text) : null;
  } catch {
    data = text;
  }
  if (!response.ok) throw new ApiError(response.status, describeError(data, response.status), data);
  return data;
}
