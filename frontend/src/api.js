// The service's REST API and websockets, as the browser reaches them (same origin, session cookie).

export class ApiError extends Error {
  constructor(status, message, body) {
    super(message);
    this.status = status;
    this.body = body;
  }
}

/** The text of a refusal: FastAPI's `detail` (a string, or fields with their messages). */
export function describeError(body, status) {
  const detail = body && typeof body === "object" ? body.detail : body;
  if (typeof detail === "string" && detail) return detail;
  if (Array.isArray(detail) && detail.length) {
    return detail
      .map((d) => {
        const where = (d.loc || []).filter((part) => part !== "body").join(".");
        return where ? `${where}: ${d.msg}` : d.msg;
      })
      .join("; ");
  }
  return `the service answered ${status}`;
}

// Model documents need the type of a number: the model format takes a parameter's type from its
// value (`H: 2.0` is a float, `3` an int, docs/language.md), and JSON.parse turns 2.0 into 2, so
// that saving a draft would make H an int and `1 / H` an integer division. Where the browser offers
// the source text of parsed values and raw JSON (JSON.rawJSON, Chrome 114, Firefox 135), such
// numbers are kept as raw JSON, which JSON.stringify writes back as it came; elsewhere they become
// plain numbers. (editor/json.js reads and writes such values.)
export const RAW_JSON = typeof JSON.rawJSON === "function";

function keepFloats(_key, value, context) {
  if (RAW_JSON && typeof value === "number" && Number.isInteger(value) && /[.eE]/.test(context?.source ?? "")) {
    return JSON.rawJSON(context.source);
  }
  return value;
}

/** JSON in, JSON out; a refusal or a broken connection is an ApiError with a readable message.
 * `keepFloats`: integral floats of the answer stay floats (for model documents, see above). */
export function api(path, { method = "GET", body, signal, keepFloats: floats = false } = {}) {
  const json = body !== undefined && !(body instanceof FormData);
  const options = {
    method,
    headers: json ? { "Content-Type": "application/json" } : {},
    body: json ? JSON.stringify(body) : body,
    signal,
  };
  return request(path, options, floats ? keepFloats : undefined);
}

async function request(path, options, reviver) {
  let response;
  try {
    response = await fetch(`/api${path}`, { credentials: "same-origin", ...options });
  } catch (error) {
    if (error.name === "AbortError") throw error;
    throw new ApiError(0, "the service cannot be reached", null);
  }
  const text = await response.text();
  let data = null;
  try {
    data = text ? JSON.parse(text, reviver) : null;
  } catch {
    data = text;
  }
  if (!response.ok) throw new ApiError(response.status, describeError(data, response.status), data);
  return data;
}

/** The ws:// or wss:// address of a websocket path of this service. */
export function socketUrl(path) {
  const scheme = window.location.protocol === "https:" ? "wss:" : "ws:";
  return `${scheme}//${window.location.host}${path}`;
}
