// The tabs of a model's pages: edit, review, jobs.
import { Link } from "react-router";
import { path } from "../routes";
import styles from "./ModelTabs.module.css";

export type ModelTab = "edit" | "review" | "jobs";

const TABS: [ModelTab, string, string[]][] = [
  ["edit", "Edit", []],
  ["review", "Review", ["review"]],
  ["jobs", "Jobs", ["jobs"]],
];

export default function ModelTabs({ modelId, tab }: { modelId: number; tab: ModelTab }) {
  return (
    <nav className={styles.tabs} aria-label="Model pages">
      {TABS.map(([name, label, rest]) => (
        <Link
          key={name}
          to={path("models", modelId, ...rest)}
          className={tab === name ? styles.active : ""}
          aria-current={tab === name ? "page" : undefined}
        >
          {label}
        </Link>
      ))}
    </nav>
  );
}
