// Hash routes (#/models/3): the service serves one page, and a reload keeps the place.
import { useEffect, useState } from "react";

let leaveGuard = null; // () => boolean: whether the present page may be left

/** While a page has something to lose, `mayLeave()` is asked before the route changes (links,
 * the Back and Forward buttons, typed addresses); returns the function that lifts the guard. */
export function guardLeaving(mayLeave) {
  leaveGuard = mayLeave;
  return () => {
    if (leaveGuard === mayLeave) leaveGuard = null;
  };
}

// Every history entry the app shows gets a number in its state, in the order of the entries, so
// that a refused change of route knows which way to step back to the page shown.
let newest = 0;

function numberEntry() {
  const at = window.history.state?.index;
  if (typeof at === "number") {
    newest = Math.max(newest, at);
    return at;
  }
  newest += 1;
  window.history.replaceState({ ...window.history.state, index: newest }, "");
  return newest;
}

/** The present route as [name, ...parts], e.g. ["models", "3"]; [""] is the start page. */
export function useRoute() {
  const read = () => window.location.hash.replace(/^#\/?/, "").split("/").map(decodeURIComponent);
  const [route, setRoute] = useState(read);
  useEffect(() => {
    let shown = { hash: window.location.hash, index: numberEntry() };
    const changed = () => {
      if (window.location.hash === shown.hash) return; // (back where a refusal stepped to)
      if (leaveGuard && !leaveGuard()) {
        // Stay: step back to the entry shown. A new entry (a link, a typed address) has no number
        // yet and lies right after it; Back and Forward land on numbered ones.
        const at = window.history.state?.index;
        if (typeof at === "number") window.history.go(shown.index - at);
        else window.history.back();
        return;
      }
      shown = { hash: window.location.hash, index: numberEntry() };
      setRoute(read());
    };
    window.addEventListener("hashchange", changed);
    return () => window.removeEventListener("hashchange", changed);
  }, []);
  return route;
}

export function href(...parts) {
  return `#/${parts.map((p) => encodeURIComponent(String(p))).join("/")}`;
}

export function go(...parts) {
  window.location.hash = href(...parts);
}
