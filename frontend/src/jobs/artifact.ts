// Reading a job's file for showing it on the page: at most LIMIT bytes are read (a generated
// model can be megabytes), and the caller is told when there was more.
import type { Schemas } from "../api";

export const LIMIT = 200 * 1024;

const TEXT_NAMES = /\.(py|c|cc|cpp|h|hpp|cmake|txt|md|json|html|yaml|yml|csv)$|(^|\/)CMakeLists\.txt$/;

/** Whether an artifact is text that the page can show (generated code, check.json, docs). */
export function isText(artifact: Pick<Schemas["ArtifactPublic"], "name" | "media_type">): boolean {
  const type = artifact.media_type;
  return type.startsWith("text/") || type === "application/json" || TEXT_NAMES.test(artifact.name);
}

export interface TextRead {
  text: string;
  /** whether the file is longer than what was read */
  truncated: boolean;
}

/** The first `limit` bytes of `url` as text; an Error naming the status if the service refuses. */
export async function readText(
  url: string,
  { limit = LIMIT, signal }: { limit?: number; signal?: AbortSignal } = {},
): Promise<TextRead> {
  const response = await fetch(url, { credentials: "same-origin", signal: signal ?? null });
  if (!response.ok) throw new Error(`the service answered ${response.status}`);
  if (!response.body) return { text: "", truncated: false }; // (a 204 or a HEAD: nothing to read)
  return readPrefix(response.body, limit);
}

/** The first `limit` bytes of a byte stream as UTF-8 text, and whether there was more. */
export async function readPrefix(stream: ReadableStream<Uint8Array>, limit: number): Promise<TextRead> {
  const reader = stream.getReader();
  const decoder = new TextDecoder();
  let text = "";
  let read = 0;
  let truncated = false;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    const room = limit - read;
    if (value.length > room) {
      text += decoder.decode(value.subarray(0, room), { stream: true });
      truncated = true;
      reader.cancel().catch(() => undefined);
      break;
    }
    read += value.length;
    text += decoder.decode(value, { stream: true });
  }
  text += decoder.decode();
  return { text, truncated };
}
