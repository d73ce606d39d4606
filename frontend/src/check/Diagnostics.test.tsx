// The diagnostics table and the schedule list as markup (react-dom/server: no DOM needed).
import { renderToStaticMarkup } from "react-dom/server";
import { describe, expect, it } from "vitest";
import type { Schemas } from "../api";
import { DiagnosticTable, ScheduleList } from "./Diagnostics";

const E100: Schemas["Diagnostic"] = {
  severity: "error",
  code: "E100",
  message: "syntax error",
  processor: "avoid_obstacle",
  state: null,
  line: 1,
  column: 16,
};
const W010: Schemas["Diagnostic"] = { severity: "warning", code: "W010", message: "unused", state: "theta", line: 3 };

/** The text of each cell of each body row. */
function cells(html: string): string[][] {
  const body = html.slice(html.indexOf("<tbody>"));
  return [...body.matchAll(/<tr[^>]*>(.*?)<\/tr>/g)].map((row) =>
    [...row[1].matchAll(/<td>(.*?)<\/td>/g)].map((cell) => cell[1].replace(/<[^>]+>/g, "")),
  );
}

describe("DiagnosticTable", () => {
  it("shows severity, code, message, where and line:column per diagnostic", () => {
    const html = renderToStaticMarkup(<DiagnosticTable diagnostics={[E100, W010]} />);
    expect(cells(html)).toEqual([
      ["error", "E100", "syntax error", "avoid_obstacle", "1:16"],
      ["warning", "W010", "unused", "theta", "3:"],
    ]);
    expect(html).toContain('data-testid="diagnostics"');
    expect(html.match(/data-testid="diagnostic"/g)).toHaveLength(2);
    expect(html).toContain('data-code="E100"');
  });

  it("says so when there are none", () => {
    for (const diagnostics of [[], null, undefined]) {
      expect(renderToStaticMarkup(<DiagnosticTable diagnostics={diagnostics} />)).toBe('<p class="muted">No diagnostics.</p>');
    }
  });

  it("leaves where and line empty for a diagnostic of the whole model", () => {
    const html = renderToStaticMarkup(<DiagnosticTable diagnostics={[{ severity: "info", code: "I001", message: "fine" }]} />);
    expect(cells(html)).toEqual([["info", "I001", "fine", "", ""]]);
  });
});

describe("ScheduleList", () => {
  const schedule: Schemas["ScheduleEntry"][] = [
    { processor: "see_ball", kind: "sensor_filter" },
    { processor: "a_keep", kind: "elementary_activation", level: 1 },
    { processor: "u", kind: "superposition" },
  ];

  it("lists the processors in order with their kind and level", () => {
    const html = renderToStaticMarkup(<ScheduleList schedule={schedule} />);
    const items = [...html.matchAll(/<li>(.*?)<\/li>/g)].map((m) => m[1].replace(/<[^>]+>/g, ""));
    expect(items).toEqual(["see_ball sensor_filter", "a_keep elementary_activation, level 1", "u superposition"]);
    expect(html).not.toContain("<button");
  });

  it("makes a processor's name a button with onPick, but not the superposition's", () => {
    const html = renderToStaticMarkup(
      <ScheduleList
        schedule={schedule}
        onPick={() => {
          /* not called while rendering */
        }}
      />,
    );
    expect([...html.matchAll(/<button[^>]*>(.*?)<\/button>/g)].map((m) => m[1])).toEqual(["see_ball", "a_keep"]);
  });

  it("says what an empty schedule means", () => {
    expect(renderToStaticMarkup(<ScheduleList schedule={[]} />)).toContain("No schedule (the model has errors).");
    expect(renderToStaticMarkup(<ScheduleList schedule={null} empty="Not checked yet." />)).toContain("Not checked yet.");
  });
});
