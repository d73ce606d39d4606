// The selected processor: its name, kind, behavior, level, doc, what it reads and writes, and its code.
import type { Schemas } from "../api";
import CodePanel from "./CodePanel";
import { entriesOf, textOf, type Named } from "./document";
import { PROCESSOR_KINDS, type FieldValue } from "./edits";
import { LazyField } from "./fields";
import { scalarText } from "./json";
import { KIND_LABEL } from "./nodes";
import styles from "./SidePanel.module.css";

function Links({ title, entries, onRemove }: { title: string; entries: string[]; onRemove: (entry: string) => void }) {
  return (
    <div className={styles.links}>
      <span className="muted">{title}</span>
      {entries.length === 0 && <span className="muted"> none</span>}
      {entries.map((entry) => (
        <span className={styles.chip} key={entry}>
          {entry}
          <button
            type="button"
            aria-label={`remove ${title} ${entry}`}
            onClick={() => {
              onRemove(entry);
            }}
          >
            ×
          </button>
        </span>
      ))}
    </div>
  );
}

interface Props {
  processor: Named;
  codeKey: number;
  diagnostics: Schemas["Diagnostic"][];
  reveal: Schemas["Diagnostic"] | null;
  onCode: (code: string) => void;
  onField: (field: string, value: FieldValue) => void;
  /** Answers why a name is refused, else renames (and this panel goes with it). */
  onRename: (name: string) => string | null;
  onRemoveLink: (kind: "read" | "write", entry: string) => void;
  onDelete: () => void;
}

export default function ProcessorPanel({
  processor,
  codeKey,
  diagnostics,
  reveal,
  onCode,
  onField,
  onRename,
  onRemoveLink,
  onDelete,
}: Props) {
  const kind = String(processor.kind);
  const mine = diagnostics.filter((d) => d.processor === processor.name);
  const level = processor.level;
  const commit = (field: string, value: FieldValue) => {
    onField(field, value);
    return null;
  };
  return (
    <section className={styles.panel} data-testid="processor-panel" aria-label={`processor ${processor.name}`}>
      <h3>
        {processor.name} <span className={styles.kind}>{KIND_LABEL[kind] ?? kind}</span>
      </h3>
      <div className={styles.fields} key={`${processor.name}@${codeKey}`}>
        <LazyField label="Name" value={processor.name} onCommit={(v) => onRename(v.trim())} />
        <label>
          Kind
          <select
            aria-label="Kind"
            value={kind}
            onChange={(e) => {
              onField("kind", e.target.value);
            }}
          >
            {PROCESSOR_KINDS.map((k) => (
              <option key={k} value={k}>
                {k}
              </option>
            ))}
          </select>
        </label>
        {kind !== "sensor_filter" && (
          <LazyField
            label="Behavior"
            value={textOf(processor, "behavior")}
            onCommit={(v) => commit("behavior", v.trim() || undefined)}
          />
        )}
        {kind === "higher_activation" && (
          <LazyField
            label="Level"
            type="number"
            min="1"
            value={level === undefined ? "" : scalarText(level)}
            onCommit={(v) => commit("level", v === "" ? undefined : Number.parseInt(v, 10))}
          />
        )}
        <LazyField
          label="Doc"
          multiline
          maxLength={4000}
          value={textOf(processor, "doc") ?? ""}
          onCommit={(v) => commit("doc", v.trim() ? v : undefined)}
        />
      </div>
      <Links
        title="reads"
        entries={entriesOf(processor.reads)}
        onRemove={(entry) => {
          onRemoveLink("read", entry);
        }}
      />
      <Links
        title="writes"
        entries={entriesOf(processor.writes)}
        onRemove={(entry) => {
          onRemoveLink("write", entry);
        }}
      />
      <CodePanel
        key={`${processor.name}@${codeKey}`}
        name={processor.name}
        code={textOf(processor, "code") ?? ""}
        diagnostics={mine}
        reveal={reveal}
        onChange={onCode}
      />
      <button type="button" className={styles.danger} onClick={onDelete}>
        Delete processor
      </button>
    </section>
  );
}
