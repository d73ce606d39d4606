import { describe, expect, it } from "vitest";
import { litBy } from "./highlight";

// ir -> bearing -> phi -> keep -> u_keep -(drive)-> u; other reads ir
const edges = [
  { id: "read|bearing|ir", source: "s:ir", target: "p:bearing" },
  { id: "write|bearing|phi", source: "p:bearing", target: "s:phi" },
  { id: "read|keep|phi", source: "s:phi", target: "p:keep" },
  { id: "write|keep|u_keep", source: "p:keep", target: "s:u_keep" },
  { id: "drive|u_keep|u", source: "s:u_keep", target: "s:u" },
  { id: "read|other|ir", source: "s:ir", target: "p:other" },
];

describe("litBy", () => {
  it("lights a processor's reads and writes and the states at their ends", () => {
    const lit = litBy("p:bearing", edges);
    expect([...(lit?.nodes ?? [])].sort()).toEqual(["p:bearing", "s:ir", "s:phi"]);
    expect([...(lit?.edges ?? [])].sort()).toEqual(["read|bearing|ir", "write|bearing|phi"]);
  });

  it("lights a state's writer, readers and drive", () => {
    const lit = litBy("s:u_keep", edges);
    expect([...(lit?.nodes ?? [])].sort()).toEqual(["p:keep", "s:u", "s:u_keep"]);
    expect(lit?.edges.size).toBe(2);
    expect([...(litBy("s:ir", edges)?.nodes ?? [])].sort()).toEqual(["p:bearing", "p:other", "s:ir"]);
  });

  it("lights a node with no edges alone, and nothing without a selection", () => {
    expect(litBy("p:lone", edges)).toEqual({ nodes: new Set(["p:lone"]), edges: new Set() });
    expect(litBy(null, edges)).toBeNull();
  });
});
