// The structural diff of two revisions, grouped: processors (with their code diff), states,
// parameters (old and new value), other fields, and whether only the layout changed. Comments on
// the head revision sit under the processor, state or code line they are anchored to.
import CodeDiff, { shownLines } from "./CodeDiff";
import { ItemComments } from "./Comments";
import { valueText } from "./format";

const SIGN = { added: "+", removed: "−", changed: "~" };

function Changes({ changes }) {
  if (!changes.length) return null;
  return (
    <table className="rv-changes">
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
            <td className="rv-old">{valueText(c.old)}</td>
            <td className="rv-new">{valueText(c.new)}</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

function Fields({ fields }) {
  if (!fields.length) return null;
  return (
    <dl className="rv-fields">
      {fields.map((f) => (
        <div key={f.field}>
          <dt>{f.field}</dt>
          <dd>{valueText(f.value)}</dd>
        </div>
      ))}
    </dl>
  );
}

function ItemHead({ name, status }) {
  return (
    <h4>
      <span className="rv-sign-badge">{SIGN[status]}</span> {name} <span className={`rv-status rv-${status}`}>{status}</span>
    </h4>
  );
}

function ProcessorItem({ item, comments, onPost }) {
  const lines = shownLines(item.rows);
  const inCode = item.status === "removed" ? [] : comments.filter((c) => c.line && lines.has(c.line));
  const beside = comments.filter((c) => !inCode.includes(c));
  return (
    <article className={`rv-item rv-item-${item.status}`} data-testid={`processor-${item.name}`} data-status={item.status}>
      <ItemHead name={item.name} status={item.status} />
      <Fields fields={item.fields} />
      <Changes changes={item.changes} />
      {item.rows.length > 0 && <CodeDiff processor={item.name} rows={item.rows} comments={inCode} onPost={onPost} />}
      {item.status === "changed" && !item.rows.length && <p className="muted">The code is unchanged.</p>}
      {item.status !== "removed" && <ItemComments comments={beside} anchor={{ processor: item.name }} onPost={onPost} />}
    </article>
  );
}

function StateItem({ item, comments, onPost }) {
  return (
    <article className={`rv-item rv-item-${item.status}`} data-testid={`state-${item.name}`} data-status={item.status}>
      <ItemHead name={item.name} status={item.status} />
      <Fields fields={item.fields} />
      <Changes changes={item.changes} />
      {item.status !== "removed" && <ItemComments comments={comments} anchor={{ state: item.name }} onPost={onPost} />}
    </article>
  );
}

function Parameters({ parameters }) {
  const rows = [
    ...Object.entries(parameters.added).map(([name, value]) => ({ name, status: "added", new: value })),
    ...parameters.changed.map((c) => ({ name: c.field, status: "changed", old: c.old, new: c.new })),
    ...Object.entries(parameters.removed).map(([name, value]) => ({ name, status: "removed", old: value })),
  ];
  if (!rows.length) return null;
  return (
    <section className="rv-section" data-testid="parameters-diff">
      <h3>Parameters</h3>
      <table className="rv-changes">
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
            <tr key={r.name} data-testid={`parameter-${r.name}`} data-status={r.status} className={`rv-row-${r.status}`}>
              <td>{r.name}</td>
              <td className="rv-old">{valueText(r.old)}</td>
              <td className="rv-new">{valueText(r.new)}</td>
              <td className={`rv-status rv-${r.status}`}>{r.status}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </section>
  );
}

function Summary({ diff, items }) {
  if (diff.identical) {
    return (
      <p className="rv-summary" data-testid="diff-summary">
        The two revisions have the same document.
      </p>
    );
  }
  if (diff.layout_only) {
    return (
      <p className="rv-summary rv-layout-only" data-testid="diff-summary" data-layout-only="true">
        Layout only: nothing but the editor positions of nodes changed; the behavior is the same.
      </p>
    );
  }
  const count = (list, status) => list.filter((i) => i.status === status).length;
  const parts = [];
  for (const [label, list] of [
    ["processors", items.processors],
    ["states", items.states],
  ]) {
    const words = ["added", "changed", "removed"].filter((s) => count(list, s)).map((s) => `${count(list, s)} ${s}`);
    if (words.length) parts.push(`${label}: ${words.join(", ")}`);
  }
  const p = diff.parameters;
  const paramCount = Object.keys(p.added).length + p.changed.length + Object.keys(p.removed).length;
  if (paramCount) parts.push(`parameters: ${paramCount} changed`);
  if (diff.other.length) parts.push(`other fields: ${diff.other.map((o) => o.field).join(", ")}`);
  if (diff.layout_changed) parts.push("layout changed too");
  return (
    <p className="rv-summary" data-testid="diff-summary" data-layout-only="false">
      {parts.join(" · ")}
    </p>
  );
}

export default function DiffView({ diff, items, placed, onPost }) {
  return (
    <div className="rv-diff" data-testid="diff">
      <Summary diff={diff} items={items} />
      {items.processors.length > 0 && (
        <section className="rv-section" data-testid="processors-diff">
          <h3>Processors</h3>
          {items.processors.map((item) => (
            <ProcessorItem
              key={`${item.status}-${item.name}`}
              item={item}
              comments={item.status === "removed" ? [] : placed.byProcessor.get(item.name) || []}
              onPost={onPost}
            />
          ))}
        </section>
      )}
      {items.states.length > 0 && (
        <section className="rv-section" data-testid="states-diff">
          <h3>States</h3>
          {items.states.map((item) => (
            <StateItem
              key={`${item.status}-${item.name}`}
              item={item}
              comments={item.status === "removed" ? [] : placed.byState.get(item.name) || []}
              onPost={onPost}
            />
          ))}
        </section>
      )}
      <Parameters parameters={diff.parameters} />
      {diff.other.length > 0 && (
        <section className="rv-section" data-testid="other-diff">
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
