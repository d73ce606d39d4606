// The plots draw on a canvas in colours read once from the tokens: they are made again when the
// theme changes, by the user's pick (html[data-theme], theme/theme.ts) or by the system's.
import { useEffect, useState } from "react";

/** A number that changes whenever the colour theme does. */
export function useThemeChanges(): number {
  const [changes, setChanges] = useState(0);
  useEffect(() => {
    const changed = () => {
      setChanges((n) => n + 1);
    };
    const picked = new MutationObserver(changed);
    picked.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme"] });
    const system = window.matchMedia("(prefers-color-scheme: dark)");
    system.addEventListener("change", changed);
    return () => {
      picked.disconnect();
      system.removeEventListener("change", changed);
    };
  }, []);
  return changes;
}
