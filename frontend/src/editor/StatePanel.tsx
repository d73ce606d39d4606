// The selected state: its class, who writes and reads it; a declared one can be renamed, its
// properties changed (docs/language.md: type, unit, range, init, public, actuator, doc) or deleted.
// Text that is no value at all is refused here; a value the model cannot take (an init of the
// wrong type, a type that does not parse) goes into the draft, and the checker says what is wrong.
import { actuatorsOf, entriesOf, findState, processorsOf, textOf, type ModelDocument, type Named, type PlatformDocument } from "./document";
import { STATE_CLASSES, type FieldValue, type StateClass } from "./edits";
import { LazyField } from "./fields";
import { parseInit, parseRange, valueText, type Parsed } from "./json";
import styles from "./SidePanel.module.css";

const STATE_TYPES = ["float", "int", "bool", "float[8]", "int[4]", "bool[4]"];
type Fields = Record<string, FieldValue>;

/** What the editor knows of a state: its class (see graph.ts's StateData). */
export interface StateInfo {
  cls: string;
}

const isStateClass = (cls: string): cls is StateClass => (STATE_CLASSES as readonly string[]).includes(cls);

interface PropertiesProps {
  state: Named;
  actuators: string[];
  onFields: (fields: Fields) => void;
  onActuator: (actuator: string) => void;
}

function Properties({ state, actuators, onFields, onActuator }: PropertiesProps) {
  const set =
    (field: string) =>
    (parsed: Parsed<FieldValue>): string | null => {
      if (parsed.problem !== undefined) return parsed.problem;
      onFields({ [field]: parsed.value });
      return null;
    };
  const text = (v: string): Parsed<string> => ({ value: v.trim() ? v.trim() : undefined });
  return (
    <>
      <LazyField
        label="Type"
        list="dd-state-types"
        placeholder="float"
        value={textOf(state, "type") ?? ""}
        onCommit={(v) => set("type")(text(v))}
      />
      {/* A datalist is found by its id, which must be global; there is one state panel at a time. */}
      <datalist id="dd-state-types">
        {STATE_TYPES.map((t) => (
          <option key={t} value={t} />
        ))}
      </datalist>
      <LazyField label="Unit" value={textOf(state, "unit") ?? ""} maxLength={32} onCommit={(v) => set("unit")(text(v))} />
      <LazyField label="Range" placeholder="-1.5, 1.5" value={valueText(state.range)} onCommit={(v) => set("range")(parseRange(v))} />
      <LazyField label="Init" placeholder="0.0" value={valueText(state.init)} onCommit={(v) => set("init")(parseInit(v))} />
      <label title="shared with team mates over the blackboard; they read it as mates.NAME">
        Public
        <input
          type="checkbox"
          aria-label="Public"
          checked={state.public === true}
          onChange={(e) => {
            onFields({ public: e.target.checked || undefined });
          }}
        />
      </label>
      {state.class === "target" && (
        <label>
          Actuator
          <select
            aria-label="Actuator"
            value={textOf(state, "actuator") ?? ""}
            onChange={(e) => {
              onActuator(e.target.value);
            }}
          >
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
        value={textOf(state, "doc") ?? ""}
        onCommit={(v) => set("doc")({ value: v.trim() ? v : undefined })}
      />
    </>
  );
}

interface Props {
  name: string;
  info: StateInfo;
  draft: ModelDocument;
  platform: PlatformDocument | null;
  codeKey: number;
  onClass: (cls: StateClass) => void;
  onActuator: (actuator: string) => void;
  onFields: (fields: Fields) => void;
  /** Answers why a name is refused, else renames (and this panel goes with it). */
  onRename: (name: string) => string | null;
  onDelete: () => void;
}

export default function StatePanel({ name, info, draft, platform, codeKey, onClass, onActuator, onFields, onRename, onDelete }: Props) {
  const processors = processorsOf(draft);
  const writers = processors.filter((p) => entriesOf(p.writes).includes(name)).map((p) => p.name);
  const readers = processors
    .filter((p) => entriesOf(p.reads).some((r) => r === name || r === `mates.${name}`))
    .map((p) => p.name);
  const declaration = isStateClass(info.cls) ? findState(draft, name) : undefined;
  const actuators = actuatorsOf(platform).map((a) => a.name);
  return (
    <section className={styles.panel} data-testid="state-panel" aria-label={`state ${name}`}>
      <h3>
        {name} <span className={styles.kind}>{info.cls || "state"}</span>
      </h3>
      {declaration ? (
        <div className={styles.fields} key={`${name}@${codeKey}`}>
          <LazyField label="Name" value={name} onCommit={(v) => onRename(v.trim())} />
          <label>
            Class
            <select
              aria-label="Class"
              value={info.cls}
              onChange={(e) => {
                if (isStateClass(e.target.value)) onClass(e.target.value);
              }}
            >
              {STATE_CLASSES.map((c) => (
                <option key={c}>{c}</option>
              ))}
            </select>
          </label>
          <Properties state={declaration} actuators={actuators} onFields={onFields} onActuator={onActuator} />
        </div>
      ) : (
        <p className="muted">
          {info.cls === "unknown" ? "Not declared, and not a sensor or actuator of the platform." : "From the platform."}
        </p>
      )}
      <p>
        <span className="muted">written by</span> {writers.join(", ") || "nobody"}
        <br />
        <span className="muted">read by</span> {readers.join(", ") || "nobody"}
      </p>
      {declaration && (
        <button type="button" className={styles.danger} onClick={onDelete}>
          Delete state
        </button>
      )}
    </section>
  );
}
