// The service's REST API and websockets, as the browser reaches them (same origin, session cookie).
// Every path, request and answer is typed by the client generated from the service's OpenAPI
// schema (client/schema.gen.ts, `make client`); this module only adds how a refusal reads.
import createClient from "openapi-fetch";
import type { components, paths } from "./client/schema.gen";

/** The wire shapes of the service, by their schema names: `Schemas["JobPublic"]`. */
export type Schemas = components["schemas"];

export class ApiError extends Error {
  readonly status: number;
  readonly body: unknown;

  constructor(status: number, message: string, body: unknown) {
    super(message);
    this.status = status;
    this.body = body;
  }
}

interface FieldProblem {
  loc?: (string | number)[];
  msg?: string;
}

/** The text of a refusal: FastAPI's `detail` (a string, or fields with their messages). */
export function describeError(body: unknown, status: number): string {
  const detail: unknown = body && typeof body === "object" && "detail" in body ? body.detail : body;
  if (typeof detail === "string" && detail) return detail;
  if (Array.isArray(detail) && detail.length) {
    return (detail as FieldProblem[])
      .map((d) => {
        const where = (d.loc ?? []).filter((part) => part !== "body").join(".");
        return where ? `${where}: ${d.msg ?? ""}` : (d.msg ?? "");
      })
      .join("; ");
  }
  return `the service answered ${status}`;
}

async function reachService(request: Request): Promise<Response> {
  try {
    return await fetch(request);
  } catch (error) {
    if (error instanceof DOMException && error.name === "AbortError") throw error;
    throw new ApiError(0, "the service cannot be reached", null);
  }
}

/** The typed client: `client.GET("/api/models/{model_id}", { params: { path: { model_id } } })`. */
export const client = createClient<paths>({ fetch: reachService, credentials: "same-origin" });

interface Answer<D> {
  data?: D;
  error?: unknown;
  response: Response;
}

/** The data of an answer, or an ApiError with a readable message for a refusal:
 * `const models = await ok(client.GET("/api/models"))`. */
export async function ok<D>(request: Promise<Answer<D>>): Promise<D> {
  const { data, error, response } = await request;
  if (!response.ok) throw new ApiError(response.status, describeError(error, response.status), error ?? null);
  // A 2xx answer: openapi-fetch gives the parsed body (undefined only for an empty one, e.g. 204).
  return data as D;
}

// Model documents need the type of a number: the model format takes a parameter's type from its
// value (`H: 2.0` is a float, `3` an int, docs/language.md), and JSON.parse turns 2.0 into 2, so
// that saving a draft would make H an int and `1 / H` an integer division. Where the browser offers
// the source text of parsed values and raw JSON (JSON.rawJSON, Chrome 114, Firefox 135), such
// numbers are kept as raw JSON, which JSON.stringify writes back as it came; elsewhere they become
// plain numbers. (editor/json.ts reads and writes such values.)
interface RawJsonApi {
  rawJSON?: (text: string) => unknown;
}
const rawJSON = (JSON as RawJsonApi).rawJSON;
export const RAW_JSON = typeof rawJSON === "function";

/** JSON.parse, keeping integral floats (`2.0`) as raw JSON where the browser can. */
export function parseKeepingFloats(text: string): unknown {
  return JSON.parse(text, (_key, value: unknown, context?: { source?: string }) => {
    if (rawJSON && typeof value === "number" && Number.isInteger(value) && /[.eE]/.test(context?.source ?? "")) {
      return rawJSON(context?.source ?? String(value));
    }
    return value;
  });
}

/** `ok()` for an answer that holds a model document, read with `parseAs: "text"` so that its
 * floats stay floats: `await okKeepingFloats<Schemas["RevisionPublic"]>(client.GET(..., { parseAs: "text" }))`. */
export async function okKeepingFloats<D>(request: Promise<Answer<string>>): Promise<D> {
  const { data, error, response } = await request;
  if (!response.ok) throw new ApiError(response.status, describeError(error, response.status), error ?? null);
  // The schema says what the answer is; the parse only keeps its numbers' types.
  return parseKeepingFloats(data ?? "null") as D;
}

/** The ws:// or wss:// address of a websocket path of this service. */
export function socketUrl(path: string): string {
  const scheme = window.location.protocol === "https:" ? "wss:" : "ws:";
  return `${scheme}//${window.location.host}${path}`;
}
