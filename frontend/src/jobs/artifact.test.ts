import { afterEach, describe, expect, it, vi } from "vitest";
import { LIMIT, isText, readPrefix, readText } from "./artifact";

function stream(...chunks: string[]): ReadableStream<Uint8Array> {
  const encoder = new TextEncoder();
  return new ReadableStream({
    start(controller) {
      for (const chunk of chunks) controller.enqueue(encoder.encode(chunk));
      controller.close();
    },
  });
}

describe("isText", () => {
  it("knows text by its media type", () => {
    expect(isText({ name: "model.md", media_type: "text/markdown" })).toBe(true);
    expect(isText({ name: "check.json", media_type: "application/json" })).toBe(true);
  });
  it("knows generated code and CMake files by their names", () => {
    expect(isText({ name: "cpp/goalkeeper.hpp", media_type: "application/octet-stream" })).toBe(true);
    expect(isText({ name: "cpp/CMakeLists.txt", media_type: "application/octet-stream" })).toBe(true);
    expect(isText({ name: "goalkeeper.py", media_type: "text/x-python" })).toBe(true);
  });
  it("does not show binaries", () => {
    expect(isText({ name: "libmodel.so", media_type: "application/octet-stream" })).toBe(false);
    expect(isText({ name: "robot", media_type: "application/octet-stream" })).toBe(false);
    expect(isText({ name: "trace-0.npz", media_type: "application/octet-stream" })).toBe(false);
  });
});

describe("readPrefix", () => {
  it("reads all of a stream within the limit", async () => {
    expect(await readPrefix(stream("abc", "def"), 6)).toEqual({ text: "abcdef", truncated: false });
  });
  it("stops at the limit, inside a chunk, and says there was more", async () => {
    expect(await readPrefix(stream("abc", "defgh", "ij"), 5)).toEqual({ text: "abcde", truncated: true });
  });
  it("decodes a character split over two chunks", async () => {
    const bytes = new TextEncoder().encode("ü");
    const split = new ReadableStream<Uint8Array>({
      start(controller) {
        controller.enqueue(bytes.subarray(0, 1));
        controller.enqueue(bytes.subarray(1));
        controller.close();
      },
    });
    expect(await readPrefix(split, 10)).toEqual({ text: "ü", truncated: false });
  });
});

describe("readText", () => {
  afterEach(() => {
    vi.unstubAllGlobals();
  });

  it("reads the first LIMIT bytes of a file", async () => {
    const text = "x".repeat(LIMIT + 10);
    vi.stubGlobal("fetch", () => Promise.resolve(new Response(text)));
    const read = await readText("/api/jobs/1/artifacts/2");
    expect(read.truncated).toBe(true);
    expect(read.text).toHaveLength(LIMIT);
  });

  it("refuses with the status the service answered", async () => {
    vi.stubGlobal("fetch", () => Promise.resolve(new Response("gone", { status: 404 })));
    await expect(readText("/api/jobs/1/artifacts/2")).rejects.toThrow("the service answered 404");
  });
});
