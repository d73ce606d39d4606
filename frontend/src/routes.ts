// The app's addresses. Hash URLs (`#/models/3/jobs`): the service serves one page, a reload keeps
// the place, and the bookmarks of earlier versions keep working. Pages link with
// `<Link to={path("models", id, "jobs")}>` and move with `useNavigate()(path(...))` (react-router).
import { useEffect } from "react";
import { useBlocker } from "react-router";

/** The address of a page from its parts, each encoded: path("monitor", "job 6") -> "/monitor/job%206". */
export function path(...parts: (string | number)[]): string {
  return `/${parts.map((p) => encodeURIComponent(String(p))).join("/")}`;
}

/** The parts of a splat route's rest, decoded: "review/4/7" -> ["review", "4", "7"]. */
export function parts(splat: string | undefined): string[] {
  return (splat ?? "").split("/").filter(Boolean).map(decodeURIComponent);
}

/** While `active`, leaving the page (a link, Back or Forward, a typed address) asks `question`
 * first and stays on a No. */
export function useLeaveGuard(active: boolean, question: string): void {
  const blocker = useBlocker(active);
  useEffect(() => {
    if (blocker.state !== "blocked") return;
    if (window.confirm(question)) blocker.proceed();
    else blocker.reset();
  }, [blocker, question]);
}
