// Highlighting of the equation language (codegen/lang/grammar.lark): a C-like stream tokenizer.
import { StreamLanguage } from "@codemirror/language";

const KEYWORDS = new Set(["if", "else", "for", "while", "bound", "break", "continue", "static", "true", "false"]);
const TYPES = new Set(["float", "int", "bool"]);
const CONSTANTS = new Set(["PI", "E", "INF", "CYCLE", "TEAM_SIZE"]);

export const equations = StreamLanguage.define({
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
      if (KEYWORDS.has(word)) return "keyword";
      if (TYPES.has(word)) return "typeName";
      if (CONSTANTS.has(word)) return "atom";
      if (stream.peek() === "'") return "definition"; // x' = ... : a derivative
      return "variableName";
    }
    stream.next();
    return "operator";
  },
  languageData: { commentTokens: { line: "//", block: { open: "/*", close: "*/" } } },
});
