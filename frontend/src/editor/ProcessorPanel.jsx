// The selected processor: its name, kind, behavior, level, doc, what it reads and writes, and its code.
import CodePanel from "./CodePanel";
import { PROCESSOR_KINDS } from "./edits";
import { LazyField } from "./fields";
import { KIND_LABEL } from "./nodes";

function Links({ title, entries, onRemove }) {
  return (
    <div className="dd-links">
      <span className="muted">{title}</span>
      {entries.length === 0 && <span className="muted"> none</span>}
      {entries.map((entry) => (
        <span className="dd-chip" key={entry}>
          {entry}
          <button type="button" aria-label={`remove ${title} ${entry}`} onClick={() => onRemove(entry)}>
            ×
          </button>
        </span>
      ))}
    </div>
  );
}

/** `onRename(name)` answers why a name is refused, else renames (and this panel goes with it). */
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
}) {
  const reads = Array.isArray(processor.reads) ? processor.reads : [];
  const writes = Array.isArray(processor.writes) ? processor.writes : [];
  const mine = diagnostics.filter((d) => d.processor === processor.name);
  return (
    <section className="dd-panel" data-testid="processor-panel" aria-label={`processor ${processor.name}`}>
      <h3>
        {processor.name} <span className={`dd-kind kind-${processor.kind}`}>{KIND_LABEL[processor.kind] || processor.kind}</span>
      </h3>
      <div className="dd-fields" key={`${processor.name}@${codeKey}`}>
        <LazyField label="Name" value={processor.name} onCommit={(v) => onRename(v.trim())} />
        <label>
          Kind
          <select aria-label="Kind" value={processor.kind} onChange={(e) => onField("kind", e.target.value)}>
            {PROCESSOR_KINDS.map((k) => (
              <option key={k} value={k}>
                {k}
              </option>
            ))}
          </select>
        </label>
        {processor.kind !== "sensor_filter" && (
          <LazyField label="Behavior" value={processor.behavior} onCommit={(v) => onField("behavior", v.trim() || undefined)} />
        )}
        {processor.kind === "higher_activation" && (
          <LazyField
            label="Level"
            type="number"
            min="1"
            value={processor.level === undefined ? "" : String(processor.level)}
            onCommit={(v) => onField("level", v === "" ? undefined : Number.parseInt(v, 10))}
          />
        )}
        <LazyField
          label="Doc"
          multiline
          maxLength={4000}
          value={typeof processor.doc === "string" ? processor.doc : ""}
          onCommit={(v) => onField("doc", v.trim() ? v : undefined)}
        />
      </div>
      <Links title="reads" entries={reads} onRemove={(entry) => onRemoveLink("read", entry)} />
      <Links title="writes" entries={writes} onRemove={(entry) => onRemoveLink("write", entry)} />
      <CodePanel
        key={`${processor.name}@${codeKey}`}
        name={processor.name}
        code={typeof processor.code === "string" ? processor.code : ""}
        diagnostics={mine}
        reveal={reveal}
        onChange={onCode}
      />
      <button type="button" className="dd-danger" onClick={onDelete}>
        Delete processor
      </button>
    </section>
  );
}
