// Reading a job's file for showing it on the page: at most LIMIT bytes are read (a generated
// model can be megabytes), and the caller is told when there was more.
export const LIMIT = 200 * 1024;

const TEXT_NAMES = /\.(py|c|cc|cpp|h|hpp|cmake|txt|md|json|html|yaml|yml|csv)$|(^|\/)CMakeLists\.txt$/;

/** Whether an artifact is text that the page can show (generated code, check.json, docs). */
export function isText(artifact) {
  const type = artifact.media_type || "";
  return type.startsWith("text/") || type === "application/json" || TEXT_NAMES.test(artifact.name);
}

/** The first `limit` bytes of `url` as text: {text, truncated}; an ApiError-like Error if refused. */
export async function readText(url, { limit = LIMIT, signal } = {}) {
  const response = await fetch(url, { credentials: "same-origin", signal });
  if (!response.ok) throw new Error(`the service answered ${response.status}`);
  const reader = response.body.getReader();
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
      reader.cancel().catch(() => {});
      break;
    }
    read += value.length;
    text += decoder.decode(value, { stream: true });
  }
  text += decoder.decode();
  return { text, truncated };
}
