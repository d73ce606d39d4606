// The structural diff of two revisions, grouped: processors (with their code diff), states,
// parameters (old and new value), other fields, and whether only the layout changed. Comments on
// the head revision sit under the processor, state or code line they are anchored to.
import type { Schemas } from "../api";
import CodeDiff from "./CodeDiff";
import { ItemComments, type PostComment } from "./Comments";
import styles from "./DiffView.module.css";
import { valueText } from "./format";
import {
  diffSummary,
  parameterRows,
  type Comment,
  type DiffItems,
  type Field,
  type ItemStatus,
  type PlacedComments,
  type ProcessorItem,
  type StateItem,
} from "./items";
import { shownLines } from "./unified";

const SIGN: Readonly<Record<ItemStatus, string>> = { added: "+", removed: "−", changed: "~" };

/** The class of an item's frame and of its status word, by status. */
const ITEM: Readonly<Record<ItemStatus, string>> = {
  added: styles.itemAdded,
  removed: styles.itemRemoved,
  changed: styles.itemChanged,
};
const STATUS: Readonly<Record<ItemStatus, string>> = {
  added: styles.added,
  removed: styles.removed,
  changed: styles.changed,
};

function Changes({ changes }: { changes: readonly Schemas["FieldChange"][] }) {
  if (!changes.length) return null;
  return (
    <table className={styles.changes}>
      <thead>
        <tr>
          <th>field</th>
          <th>before</th>
          <th>after</th>
        </tr>
      </thead>
      <tbody>
        {changes.map((c) => (
          <tr key={c.field} data-testid={`field-${c.field}`}>
            <td>{c.field}</td>
            <td className={styles.old}>{valueText(c.old)}</td>
            <td className={styles.new}>{valueText(c.new)}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

function Fields({ fields }: { fields: readonly Field[] }) {
  if (!fields.length) return null;
  return (
    <dl className={styles.fields}>
      {fields.map((f) => (
        <div key={f.field}>
          <dt>{f.field}</dt>
          <dd>{valueText(f.value)}</dd>
        </div>
      ))}
    </dl>
  );
}

function ItemHead({ name, status }: { name: string; status: ItemStatus }) {
  return (
    <h4>
      <span className={styles.signBadge}>{SIGN[status]}</span> {name}{" "}
      <span className={`${styles.status} ${STATUS[status]}`}>{status}</span>
    </h4>
  );
}

interface ItemProps<Item> {
  item: Item;
  comments: readonly Comment[];
  onPost: PostComment;
}

function ProcessorView({ item, comments, onPost }: ItemProps<ProcessorItem>) {
  const lines = shownLines(item.rows);
  const inCode = item.status === "removed" ? [] : comments.filter((c) => c.line !== null && lines.has(c.line));
  const beside = comments.filter((c) => !inCode.includes(c));
  return (
    <article className={`${styles.item} ${ITEM[item.status]}`} data-testid={`processor-${item.name}`} data-status={item.status}>
      <ItemHead name={item.name} status={item.status} />
      <Fields fields={item.fields} />
      <Changes changes={item.changes} />
      {item.rows.length > 0 && <CodeDiff processor={item.name} rows={item.rows} comments={inCode} onPost={onPost} />}
      {item.status === "changed" && !item.rows.length && <p className="muted">The code is unchanged.</p>}
      {item.status !== "removed" && <ItemComments comments={beside} anchor={{ processor: item.name }} onPost={onPost} />}
    </article>
  );
}

function StateView({ item, comments, onPost }: ItemProps<StateItem>) {
  return (
    <article className={`${styles.item} ${ITEM[item.status]}`} data-testid={`state-${item.name}`} data-status={item.status}>
      <ItemHead name={item.name} status={item.status} />
      <Fields fields={item.fields} />
      <Changes changes={item.changes} />
      {item.status !== "removed" && <ItemComments comments={comments} anchor={{ state: item.name }} onPost={onPost} />}
    </article>
  );
}

function Parameters({ parameters }: { parameters: Schemas["ParametersDiff"] }) {
  const rows = parameterRows(parameters);
  if (!rows.length) return null;
  return (
    <section className={styles.section} data-testid="parameters-diff">
      <h3>Parameters</h3>
      <table className={styles.changes}>
        <thead>
          <tr>
            <th>parameter</th>
            <th>before</th>
            <th>after</th>
            <th />
          </tr>
        </thead>
        <tbody>
          {rows.map((r) => (
            <tr key={r.name} data-testid={`parameter-${r.name}`} data-status={r.status}>
              <td>{r.name}</td>
              <td className={styles.old}>{valueText(r.old)}</td>
              <td className={styles.new}>{valueText(r.new)}</td>
              <td className={`${styles.status} ${STATUS[r.status]}`}>{r.status}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </section>
  );
}

function Summary({ diff, items }: { diff: Schemas["Diff"]; items: DiffItems }) {
  if (diff.identical) {
    return (
      <p className={styles.summary} data-testid="diff-summary">
        The two revisions have the same document.
      </p>
    );
  }
  if (diff.layout_only) {
    return (
      <p className={`${styles.summary} ${styles.layoutOnly}`} data-testid="diff-summary" data-layout-only="true">
        Layout only: nothing but the editor positions of nodes changed; the behavior is the same.
      </p>
    );
  }
  return (
    <p className={styles.summary} data-testid="diff-summary" data-layout-only="false">
      {diffSummary(diff, items)}
    </p>
  );
}

interface DiffViewProps {
  diff: Schemas["Diff"];
  items: DiffItems;
  placed: PlacedComments;
  onPost: PostComment;
}

export default function DiffView({ diff, items, placed, onPost }: DiffViewProps) {
  return (
    <div className={styles.diff} data-testid="diff">
      <Summary diff={diff} items={items} />
      {items.processors.length > 0 && (
        <section className={styles.section} data-testid="processors-diff">
          <h3>Processors</h3>
          {items.processors.map((item) => (
            <ProcessorView
              key={`${item.status}-${item.name}`}
              item={item}
              comments={item.status === "removed" ? [] : (placed.byProcessor.get(item.name) ?? [])}
              onPost={onPost}
            />
          ))}
        </section>
      )}
      {items.states.length > 0 && (
        <section className={styles.section} data-testid="states-diff">
          <h3>States</h3>
          {items.states.map((item) => (
            <StateView
              key={`${item.status}-${item.name}`}
              item={item}
              comments={item.status === "removed" ? [] : (placed.byState.get(item.name) ?? [])}
              onPost={onPost}
            />
          ))}
        </section>
      )}
      <Parameters parameters={diff.parameters} />
      {diff.other.length > 0 && (
        <section className={styles.section} data-testid="other-diff">
          <h3>Other fields</h3>
          <Changes changes={diff.other} />
        </section>
      )}
      {diff.layout_changed && !diff.layout_only && (
        <p className="muted" data-testid="layout-changed">
          The layout (editor positions) changed as well.
        </p>
      )}
    </div>
  );
}
