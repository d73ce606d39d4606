// Highlighting of the equation language (codegen/lang/grammar.lark): a C-like stream tokenizer,
// with the keywords and constants of codegen/model/names.py (client/language.gen.ts).
import { HighlightStyle, StreamLanguage, syntaxHighlighting, type StreamParser } from "@codemirror/language";
import { tags } from "@lezer/highlight";
import { CONSTANTS, KEYWORDS } from "../client/language.gen";

const TYPES = new Set(["float", "int", "bool"]);
// `mates` is a keyword for names, but in code it reads as the start of a variable (`mates.a_keep`).
const STATEMENT_KEYWORDS = new Set(KEYWORDS.filter((word) => !TYPES.has(word) && word !== "mates"));
const BUILT_IN_CONSTANTS = new Set(CONSTANTS);

/** Whether the tokenizer is inside a block comment that began on an earlier line. */
export interface TokenizerState {
  comment: boolean;
}

/** The tokenizer: each call reads one token and answers its highlighting tag (null: spaces). */
export const equationsParser: StreamParser<TokenizerState> = {
  name: "dd-equations",
  startState: () => ({ comment: false }),
  token(stream, state) {
    if (state.comment) {
      if (stream.skipTo("*/")) {
        stream.match("*/");
        state.comment = false;
      } else stream.skipToEnd();
      return "comment";
    }
    if (stream.eatSpace()) return null;
    if (stream.match("//")) {
      stream.skipToEnd();
      return "comment";
    }
    if (stream.match("/*")) {
      state.comment = true;
      return "comment";
    }
    if (stream.match(/^(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?/)) return "number";
    if (stream.match(/^[A-Za-z_][A-Za-z0-9_]*/)) {
      const word = stream.current();
      if (STATEMENT_KEYWORDS.has(word)) return "keyword";
      if (TYPES.has(word)) return "typeName";
      if (BUILT_IN_CONSTANTS.has(word)) return "atom";
      // x' = ... : a derivative ("definition" alone is a modifier, which CodeMirror ignores with a warning)
      if (stream.peek() === "'") return "variableName.definition";
      return "variableName";
    }
    stream.next();
    return "operator";
  },
  languageData: { commentTokens: { line: "//", block: { open: "/*", close: "*/" } } },
};

export const equations = StreamLanguage.define(equationsParser);

// The colours of the tokens from the design tokens, so that code reads in the light and the dark theme.
export const equationColours = syntaxHighlighting(
  HighlightStyle.define([
    { tag: tags.comment, color: "var(--muted)", fontStyle: "italic" },
    { tag: tags.keyword, color: "var(--kind-higher-activation)" },
    { tag: tags.typeName, color: "var(--kind-elementary-activation)" },
    { tag: tags.atom, color: "var(--kind-elementary-target)" },
    { tag: tags.number, color: "var(--kind-sensor-filter)" },
    { tag: tags.definition(tags.variableName), color: "var(--accent)" },
  ]),
);
