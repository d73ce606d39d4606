// What a comment is anchored to: a processor (and a line of its code), a state, or the revision.
import type { Schemas } from "../api";

/** A comment's anchor; both a stored comment and one to post have these fields. */
export type Anchor = Pick<Schemas["CommentCreate"], "processor" | "line" | "state">;

/** The item a comment is anchored to, as words: "processor goalie, line 3", "state a_keep". */
export function anchorText(anchor: Anchor): string {
  if (anchor.processor) return `processor ${anchor.processor}${anchor.line ? `, line ${anchor.line}` : ""}`;
  if (anchor.state) return `state ${anchor.state}`;
  return "the revision";
}

/** The anchor of the comments panel's choice ("" the revision, "processor:NAME", "state:NAME")
 * and the line typed there (digits; "" for none, and only a processor has lines).
 *
 * ("processor:goalie", "3") -> {processor: "goalie", line: 3}; ("state:a_keep", "3") -> {state: "a_keep"}. */
export function chosenAnchor(choice: string, line: string): Anchor {
  const at = choice.indexOf(":");
  const kind = choice.slice(0, at);
  const name = choice.slice(at + 1);
  if (kind === "processor") return line.trim() ? { processor: name, line: Number(line) } : { processor: name };
  if (kind === "state") return { state: name };
  return {};
}
