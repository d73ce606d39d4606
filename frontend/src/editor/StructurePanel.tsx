// Growing the hypergraph: a new processor (name, kind), a new state (name, class), the parameters.
import { useState, type SyntheticEvent, type KeyboardEvent } from "react";
import { actuatorsOf, parametersOf, type ModelDocument, type PlatformDocument } from "./document";
import { PROCESSOR_KINDS, STATE_CLASSES, type ProcessorKind, type StateClass } from "./edits";
import { parseScalar, scalarText, type Scalar } from "./json";
import { nameProblem } from "./names";
import styles from "./SidePanel.module.css";

interface Context {
  draft: ModelDocument;
  platform: PlatformDocument | null;
}

const notAValue = (text: string) => `${text || "nothing"} is not a number, true or false`;
const isKind = (value: string): value is ProcessorKind => (PROCESSOR_KINDS as readonly string[]).includes(value);
const isClass = (value: string): value is StateClass => (STATE_CLASSES as readonly string[]).includes(value);

function Problem({ problem }: { problem: string | null }) {
  return problem ? (
    <span className="error" role="alert">
      {problem}
    </span>
  ) : null;
}

function AddProcessor({ draft, platform, onAdd }: Context & { onAdd: (name: string, kind: ProcessorKind) => void }) {
  const [name, setName] = useState("");
  const [kind, setKind] = useState<ProcessorKind>(PROCESSOR_KINDS[0]);
  const [problem, setProblem] = useState<string | null>(null);
  const submit = (event: SyntheticEvent) => {
    event.preventDefault();
    const trimmed = name.trim();
    const why = nameProblem(trimmed, draft, platform, { processor: true });
    setProblem(why);
    if (why) return;
    onAdd(trimmed, kind);
    setName("");
  };
  return (
    <form className={styles.add} onSubmit={submit} aria-label="Add a processor">
      <input aria-label="Processor name" placeholder="processor name" value={name} onChange={(e) => {
          setName(e.target.value);
        }} />
      <select aria-label="Processor kind" value={kind} onChange={(e) => {
          if (isKind(e.target.value)) setKind(e.target.value);
        }}>
        {PROCESSOR_KINDS.map((k) => (
          <option key={k}>{k}</option>
        ))}
      </select>
      <button type="submit">Add processor</button>
      <Problem problem={problem} />
    </form>
  );
}

function AddState({
  draft,
  platform,
  actuators,
  onAdd,
}: Context & { actuators: string[]; onAdd: (name: string, cls: StateClass, actuator: string) => void }) {
  const [name, setName] = useState("");
  const [cls, setCls] = useState<StateClass>(STATE_CLASSES[0]);
  const [actuator, setActuator] = useState(actuators[0] ?? "");
  const [problem, setProblem] = useState<string | null>(null);
  const submit = (event: SyntheticEvent) => {
    event.preventDefault();
    const trimmed = name.trim();
    const why = nameProblem(trimmed, draft, platform);
    setProblem(why);
    if (why) return;
    onAdd(trimmed, cls, actuator);
    setName("");
  };
  return (
    <form className={styles.add} onSubmit={submit} aria-label="Add a state">
      <input aria-label="State name" placeholder="state name" value={name} onChange={(e) => {
          setName(e.target.value);
        }} />
      <select aria-label="State class" value={cls} onChange={(e) => {
          if (isClass(e.target.value)) setCls(e.target.value);
        }}>
        {STATE_CLASSES.map((c) => (
          <option key={c}>{c}</option>
        ))}
      </select>
      {cls === "target" && (
        <select aria-label="Target actuator" value={actuator} onChange={(e) => {
            setActuator(e.target.value);
          }}>
          {actuators.map((a) => (
            <option key={a}>{a}</option>
          ))}
        </select>
      )}
      <button type="submit">Add state</button>
      <Problem problem={problem} />
    </form>
  );
}

/** One parameter: the draft changes when a field is left with a valid name and value. */
interface Setters {
  onSet: (name: string, value: Scalar, previous?: string) => void;
  onRemove: (name: string) => void;
}

function ParameterRow({ name, value, draft, platform, onSet, onRemove }: Context & Setters & { name: string; value: unknown }) {
  const [key, setKey] = useState(name);
  const [text, setText] = useState(scalarText(value));
  const [problem, setProblem] = useState<string | null>(null);
  const commit = () => {
    const parsed = parseScalar(text);
    const why = key !== name ? nameProblem(key.trim(), draft, platform) : null;
    if (why !== null || parsed === null) {
      setProblem(why ?? notAValue(text));
      return;
    }
    setProblem(null);
    if (key.trim() !== name || scalarText(parsed) !== scalarText(value)) onSet(key.trim(), parsed, name);
  };
  const enter = (event: KeyboardEvent) => {
    if (event.key !== "Enter") return;
    event.preventDefault(); // not the form's submit, which adds a new parameter
    commit();
  };
  return (
    <tr data-testid={`parameter-${name}`}>
      <td>
        <input aria-label={`name of parameter ${name}`} value={key} onChange={(e) => {
            setKey(e.target.value);
          }} onBlur={commit} onKeyDown={enter} />
      </td>
      <td>
        <input aria-label={`value of ${name}`} value={text} onChange={(e) => {
            setText(e.target.value);
          }} onBlur={commit} onKeyDown={enter} />
        {problem && (
          <div className="error" role="alert">
            {problem}
          </div>
        )}
      </td>
      <td>
        <button type="button" aria-label={`remove parameter ${name}`} onClick={() => {
            onRemove(name);
          }}>
          ×
        </button>
      </td>
    </tr>
  );
}

function Parameters({ draft, platform, onSet, onRemove }: Context & Setters) {
  const [name, setName] = useState("");
  const [value, setValue] = useState("");
  const [problem, setProblem] = useState<string | null>(null);
  const parameters = Object.entries(parametersOf(draft));
  const add = (event: SyntheticEvent) => {
    event.preventDefault();
    const parsed = parseScalar(value);
    const why = nameProblem(name.trim(), draft, platform) ?? (parsed === null ? notAValue(value) : null);
    setProblem(why);
    if (why !== null || parsed === null) return;
    onSet(name.trim(), parsed);
    setName("");
    setValue("");
  };
  return (
    <form onSubmit={add} aria-label="Parameters">
      <table className={styles.parameters} data-testid="parameters">
        <tbody>
          {parameters.map(([k, v]) => (
            <ParameterRow key={`${k}=${scalarText(v)}`} name={k} value={v} draft={draft} platform={platform} onSet={onSet} onRemove={onRemove} />
          ))}
          <tr>
            <td>
              <input aria-label="New parameter name" placeholder="NAME" value={name} onChange={(e) => {
          setName(e.target.value);
        }} />
            </td>
            <td>
              <input aria-label="New parameter value" placeholder="1.0" value={value} onChange={(e) => {
                  setValue(e.target.value);
                }} />
            </td>
            <td>
              <button type="submit">Add</button>
            </td>
          </tr>
        </tbody>
      </table>
      <Problem problem={problem} />
    </form>
  );
}

interface Props extends Context {
  onAddProcessor: (name: string, kind: ProcessorKind) => void;
  onAddState: (name: string, cls: StateClass, actuator: string) => void;
  onSetParameter: Setters["onSet"];
  onRemoveParameter: Setters["onRemove"];
}

export default function StructurePanel({ draft, platform, onAddProcessor, onAddState, onSetParameter, onRemoveParameter }: Props) {
  const actuators = actuatorsOf(platform).map((a) => a.name);
  return (
    <section className={styles.panel} data-testid="structure-panel">
      <h3>Add</h3>
      <AddProcessor draft={draft} platform={platform} onAdd={onAddProcessor} />
      <AddState draft={draft} platform={platform} actuators={actuators} onAdd={onAddState} />
      <h3>Parameters</h3>
      <Parameters draft={draft} platform={platform} onSet={onSetParameter} onRemove={onRemoveParameter} />
    </section>
  );
}
