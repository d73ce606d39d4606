// The selected state: its class, who writes and reads it; a declared one can be renamed, its
// properties changed (docs/language.md: type, unit, range, init, public, actuator, doc) or deleted.
// Text that is no value at all is refused here; a value the model cannot take (an init of the
// wrong type, a type that does not parse) goes into the draft, and the checker says what is wrong.
import { STATE_CLASSES } from "./edits";
import { LazyField } from "./fields";
import { parseScalar, scalarText } from "./json";

function valueText(value) {
  if (value === undefined || value === null) return "";
  if (Array.isArray(value)) return `[${value.map(scalarText).join(", ")}]`;
  return scalarText(value);
}

/** An initial value as typed: `1.0` (a float), `3`, `true`, `[0.0, 1.0]`; `{problem}` if it is none. */
export function parseInit(text) {
  const t = text.trim();
  if (!t) return { value: undefined };
  const list = /^\[(.*)\]$/s.exec(t);
  const parts = list ? (list[1].trim() ? list[1].split(",") : []) : [t];
  const values = parts.map(parseScalar);
  const bad = parts.find((_, i) => values[i] === null);
  if (bad !== undefined) return { problem: `${bad.trim() || "nothing"} is not a number, true or false` };
  return { value: list ? values : values[0] };
}

/** A range as typed: `-1.5, 1.5` (or in brackets); `{problem}` unless it is two numbers. */
export function parseRange(text) {
  const t = text.trim().replace(/^\[(.*)\]$/s, "$1");
  if (!t) return { value: undefined };
  const parts = t.split(",");
  const values = parts.map(parseScalar);
  if (parts.length !== 2 || values.some((v) => v === null || typeof v === "boolean")) {
    return { problem: `${text.trim()} is not a range: write the lowest and highest value, as -1.5, 1.5` };
  }
  return { value: values };
}

function Properties({ state, actuators, onFields, onActuator }) {
  const set = (field) => (parsed) => {
    if (parsed.problem) return parsed.problem;
    onFields({ [field]: parsed.value });
    return null;
  };
  const text = (v) => ({ value: v.trim() ? v.trim() : undefined });
  return (
    <>
      <LazyField
        label="Type"
        list="dd-state-types"
        placeholder="float"
        value={typeof state.type === "string" ? state.type : ""}
        onCommit={(v) => set("type")(text(v))}
      />
      <datalist id="dd-state-types">
        {["float", "int", "bool", "float[8]", "int[4]", "bool[4]"].map((t) => (
          <option key={t} value={t} />
        ))}
      </datalist>
      <LazyField label="Unit" value={typeof state.unit === "string" ? state.unit : ""} maxLength={32} onCommit={(v) => set("unit")(text(v))} />
      <LazyField label="Range" placeholder="-1.5, 1.5" value={valueText(state.range)} onCommit={(v) => set("range")(parseRange(v))} />
      <LazyField label="Init" placeholder="0.0" value={valueText(state.init)} onCommit={(v) => set("init")(parseInit(v))} />
      <label title="shared with team mates over the blackboard; they read it as mates.NAME">
        Public
        <input
          type="checkbox"
          aria-label="Public"
          checked={state.public === true}
          onChange={(e) => onFields({ public: e.target.checked || undefined })}
        />
      </label>
      {state.class === "target" && (
        <label>
          Actuator
          <select aria-label="Actuator" value={state.actuator || ""} onChange={(e) => onActuator(e.target.value)}>
            <option value="">none</option>
            {actuators.map((a) => (
              <option key={a}>{a}</option>
            ))}
          </select>
        </label>
      )}
      <LazyField
        label="Doc"
        multiline
        maxLength={2000}
        value={typeof state.doc === "string" ? state.doc : ""}
        onCommit={(v) => set("doc")({ value: v.trim() ? v : undefined })}
      />
    </>
  );
}

/** `onRename(name)` answers why a name is refused, else renames (and this panel goes with it). */
export default function StatePanel({ name, info, draft, platform, codeKey, onClass, onActuator, onFields, onRename, onDelete }) {
  const processors = Array.isArray(draft.processors) ? draft.processors : [];
  const writers = processors.filter((p) => p && Array.isArray(p.writes) && p.writes.includes(name)).map((p) => p.name);
  const readers = processors
    .filter((p) => p && Array.isArray(p.reads) && (p.reads.includes(name) || p.reads.includes(`mates.${name}`)))
    .map((p) => p.name);
  const declaration = STATE_CLASSES.includes(info?.cls) ? (draft.states || []).find((s) => s?.name === name) : undefined;
  const actuators = (platform?.actuators || []).map((a) => a.name);
  return (
    <section className="dd-panel" data-testid="state-panel" aria-label={`state ${name}`}>
      <h3>
        {name} <span className={`dd-kind class-${info?.cls}`}>{info?.cls || "state"}</span>
      </h3>
      {declaration ? (
        <div className="dd-fields" key={`${name}@${codeKey}`}>
          <LazyField label="Name" value={name} onCommit={(v) => onRename(v.trim())} />
          <label>
            Class
            <select aria-label="Class" value={info.cls} onChange={(e) => onClass(e.target.value)}>
              {STATE_CLASSES.map((c) => (
                <option key={c}>{c}</option>
              ))}
            </select>
          </label>
          <Properties state={declaration} actuators={actuators} onFields={onFields} onActuator={onActuator} />
        </div>
      ) : (
        <p className="muted">
          {info?.cls === "unknown" ? "Not declared, and not a sensor or actuator of the platform." : "From the platform."}
        </p>
      )}
      <p>
        <span className="muted">written by</span> {writers.join(", ") || "nobody"}
        <br />
        <span className="muted">read by</span> {readers.join(", ") || "nobody"}
      </p>
      {declaration && (
        <button type="button" className="dd-danger" onClick={onDelete}>
          Delete state
        </button>
      )}
    </section>
  );
}
