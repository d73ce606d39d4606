import { StringStream } from "@codemirror/language";
import { describe, expect, it } from "vitest";
import { equationsParser, type TokenizerState } from "./equations";

/** The tokens of `lines` as [text, tag] pairs, spaces left out. */
function tokens(...lines: string[]): [string, string][] {
  const state: TokenizerState = equationsParser.startState?.(2) ?? { comment: false };
  const out: [string, string][] = [];
  for (const line of lines) {
    const stream = new StringStream(line, 4, 2);
    while (!stream.eol()) {
      const tag = equationsParser.token(stream, state);
      if (tag !== null) out.push([stream.current(), tag]);
      stream.start = stream.pos;
    }
  }
  return out;
}

describe("the equation language's tokens", () => {
  it("tells derivatives, variables, numbers, constants and operators apart", () => {
    expect(tokens("a' = -a + 2.5e-1 * PI;")).toEqual([
      ["a", "variableName.definition"],
      ["'", "operator"],
      ["=", "operator"],
      ["-", "operator"],
      ["a", "variableName"],
      ["+", "operator"],
      ["2.5e-1", "number"],
      ["*", "operator"],
      ["PI", "atom"],
      [";", "operator"],
    ]);
  });

  it("tells keywords from types, and reads mates as a variable", () => {
    expect(tokens("static float x; if (true) x = mates.y;").filter(([, tag]) => tag !== "operator")).toEqual([
      ["static", "keyword"],
      ["float", "typeName"],
      ["x", "variableName"],
      ["if", "keyword"],
      ["true", "keyword"],
      ["x", "variableName"],
      ["mates", "variableName"],
      ["y", "variableName"],
    ]);
  });

  it("reads line comments and block comments over lines", () => {
    expect(tokens("x = 1; // one", "/* two", "lines */ y")).toEqual([
      ["x", "variableName"],
      ["=", "operator"],
      ["1", "number"],
      [";", "operator"],
      ["// one", "comment"],
      ["/*", "comment"],
      [" two", "comment"], // the rest of the line, spaces too
      ["lines */", "comment"],
      ["y", "variableName"],
    ]);
  });
});
