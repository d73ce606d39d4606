// Hash routes (#/models/3): the service serves one page, and a reload keeps the place.
import { useEffect, useState } from "react";

/** The present route as [name, ...parts], e.g. ["models", "3"]; [""] is the start page. */
export function useRoute() {
  const read = () => window.location.hash.replace(/^#\/?/, "").split("/").map(decodeURIComponent);
  const [route, setRoute] = useState(read);
  useEffect(() => {
    const changed = () => setRoute(read());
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
