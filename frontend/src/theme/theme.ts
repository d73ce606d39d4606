// The colour theme: the system's (the default), light or dark, kept in this browser's storage.
// tokens.css holds the colours; the choice is the `data-theme` attribute of <html>.

export const THEMES = ["system", "light", "dark"] as const;
export type Theme = (typeof THEMES)[number];

const KEY = "dd-designer.theme";

export function isTheme(value: unknown): value is Theme {
  return THEMES.includes(value as Theme);
}

/** The theme picked in this browser, "system" when none was (or storage is not available). */
export function savedTheme(storage: Pick<Storage, "getItem"> | null = safeStorage()): Theme {
  const value = storage?.getItem(KEY);
  return isTheme(value) ? value : "system";
}

/** Show `theme` and keep it for the next visit. */
export function applyTheme(theme: Theme, root: HTMLElement = document.documentElement): void {
  if (theme === "system") delete root.dataset.theme;
  else root.dataset.theme = theme;
  try {
    safeStorage()?.setItem(KEY, theme);
  } catch {
    // storage full or refused: the theme still applies to this page
  }
}

function safeStorage(): Storage | null {
  try {
    return typeof window === "undefined" ? null : window.localStorage;
  } catch {
    return null;
  }
}
