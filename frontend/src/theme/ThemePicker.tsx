// The top bar's choice of colour theme.
import { useState } from "react";
import { applyTheme, isTheme, savedTheme, THEMES, type Theme } from "./theme";
import styles from "./ThemePicker.module.css";

const LABEL: Record<Theme, string> = { system: "System theme", light: "Light", dark: "Dark" };

export default function ThemePicker() {
  const [theme, setTheme] = useState<Theme>(savedTheme);
  return (
    <select
      className={styles.picker}
      aria-label="Theme"
      value={theme}
      onChange={(event) => {
        const picked = event.target.value;
        if (!isTheme(picked)) return;
        applyTheme(picked);
        setTheme(picked);
      }}
    >
      {THEMES.map((t) => (
        <option key={t} value={t}>
          {LABEL[t]}
        </option>
      ))}
    </select>
  );
}
