// The tabs of a model's pages: edit, review, jobs.
import { href } from "../router";

const TABS = [
  ["edit", "Edit", []],
  ["review", "Review", ["review"]],
  ["jobs", "Jobs", ["jobs"]],
];

export default function ModelTabs({ modelId, tab }) {
  return (
    <nav className="model-tabs" aria-label="Model pages">
      {TABS.map(([name, label, parts]) => (
        <a key={name} href={href("models", modelId, ...parts)} className={tab === name ? "active" : ""}>
          {label}
        </a>
      ))}
    </nav>
  );
}
