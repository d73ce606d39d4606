// Growing the hypergraph: a new processor (name, kind), a new state (name, class), the parameters.
import { useState } from "react";
import { PROCESSOR_KINDS, STATE_CLASSES, isMapping, takenNames } from "./edits";
import { parseScalar, scalarText } from "./json";
import { nameProblem } from "./names";

function AddProcessor({ draft, platform, onAdd }) {
  const [name, setName] = useState("");
  const [kind, setKind] = useState(PROCESSOR_KINDS[0]);
  const [problem, setProblem] = useState(null);
  const submit = (event) => {
    event.preventDefault();
    const trimmed = name.trim();
    const why = nameProblem(trimmed, draft, platform, { processor: true });
    setProblem(why);
    if (why) return;
    onAdd(trimmed, kind);
    setName("");
  };
  return (
    <form className="dd-add" onSubmit={submit} aria-label="Add a processor">
      <input aria-label="Processor name" placeholder="processor name" value={name} onChange={(e) => setName(e.target.value)} />
      <select aria-label="Processor kind" value={kind} onChange={(e) => setKind(e.target.value)}>
        {PROCESSOR_KINDS.map((k) => (
          <option key={k}>{k}</option>
        ))}
      </select>
      <button type="submit">Add processor</button>
      {problem && (
        <span className="error" role="alert">
          {problem}
        </span>
      )}
    </form>
  );
}

function AddState({ draft, platform, actuators, onAdd }) {
  const [name, setName] = useState("");
  const [cls, setCls] = useState(STATE_CLASSES[0]);
  const [actuator, setActuator] = useState(actuators[0] || "");
  const [problem, setProblem] = useState(null);
  const submit = (event) => {
    event.preventDefault();
    const trimmed = name.trim();
    const why = nameProblem(trimmed, draft, platform);
    setProblem(why);
    if (why) return;
    onAdd(trimmed, cls, actuator);
    setName("");
  };
  return (
    <form className="dd-add" onSubmit={submit} aria-label="Add a state">
      <input aria-label="State name" placeholder="state name" value={name} onChange={(e) => setName(e.target.value)} />
      <select aria-label="State class" value={cls} onChange={(e) => setCls(e.target.value)}>
        {STATE_CLASSES.map((c) => (
          <option key={c}>{c}</option>
        ))}
      </select>
      {cls === "target" && (
        <select aria-label="Target actuator" value={actuator} onChange={(e) => setActuator(e.target.value)}>
          {actuators.map((a) => (
            <option key={a}>{a}</option>
          ))}
        </select>
      )}
      <button type="submit">Add state</button>
      {problem && (
        <span className="error" role="alert">
          {problem}
        </span>
      )}
    </form>
  );
}

/** One parameter: the draft changes when a field is left with a valid name and value. */
function ParameterRow({ name, value, draft, platform, onSet, onRemove }) {
  const [key, setKey] = useState(name);
  const [text, setText] = useState(scalarText(value));
  const [problem, setProblem] = useState(null);
  const commit = () => {
    const parsed = parseScalar(text);
    const why = key !== name ? nameProblem(key.trim(), draft, platform) : null;
    if (why || parsed === null) {
      setProblem(why || `${text || "nothing"} is not a number, true or false`);
      return;
    }
    setProblem(null);
    if (key.trim() !== name || scalarText(parsed) !== scalarText(value)) onSet(key.trim(), parsed, name);
  };
  const enter = (event) => {
    if (event.key !== "Enter") return;
    event.preventDefault(); // not the form's submit, which adds a new parameter
    commit();
  };
  return (
    <tr data-testid={`parameter-${name}`}>
      <td>
        <input aria-label={`name of parameter ${name}`} value={key} onChange={(e) => setKey(e.target.value)} onBlur={commit} onKeyDown={enter} />
      </td>
      <td>
        <input aria-label={`value of ${name}`} value={text} onChange={(e) => setText(e.target.value)} onBlur={commit} onKeyDown={enter} />
        {problem && (
          <div className="error" role="alert">
            {problem}
          </div>
        )}
      </td>
      <td>
        <button type="button" aria-label={`remove parameter ${name}`} onClick={() => onRemove(name)}>
          ×
        </button>
      </td>
    </tr>
  );
}

function Parameters({ draft, platform, onSet, onRemove }) {
  const [name, setName] = useState("");
  const [value, setValue] = useState("");
  const [problem, setProblem] = useState(null);
  const parameters = Object.entries(isMapping(draft.parameters) ? draft.parameters : {});
  const add = (event) => {
    event.preventDefault();
    const parsed = parseScalar(value);
    const why = nameProblem(name.trim(), draft, platform) || (parsed === null ? `${value || "nothing"} is not a number, true or false` : null);
    setProblem(why);
    if (why) return;
    onSet(name.trim(), parsed);
    setName("");
    setValue("");
  };
  return (
    <form onSubmit={add} aria-label="Parameters">
      <table className="dd-parameters" data-testid="parameters">
        <tbody>
          {parameters.map(([k, v]) => (
            <ParameterRow key={`${k}=${scalarText(v)}`} name={k} value={v} draft={draft} platform={platform} onSet={onSet} onRemove={onRemove} />
          ))}
          <tr>
            <td>
              <input aria-label="New parameter name" placeholder="NAME" value={name} onChange={(e) => setName(e.target.value)} />
            </td>
            <td>
              <input aria-label="New parameter value" placeholder="1.0" value={value} onChange={(e) => setValue(e.target.value)} />
            </td>
            <td>
              <button type="submit">Add</button>
            </td>
          </tr>
        </tbody>
      </table>
      {problem && (
        <span className="error" role="alert">
          {problem}
        </span>
      )}
    </form>
  );
}

export default function StructurePanel({ draft, platform, onAddProcessor, onAddState, onSetParameter, onRemoveParameter }) {
  const actuators = (platform?.actuators || []).map((a) => a.name);
  return (
    <section className="dd-panel" data-testid="structure-panel">
      <h3>Add</h3>
      <AddProcessor draft={draft} platform={platform} onAdd={onAddProcessor} />
      <AddState draft={draft} platform={platform} actuators={actuators} onAdd={onAddState} />
      <h3>Parameters</h3>
      <Parameters draft={draft} platform={platform} onSet={onSetParameter} onRemove={onRemoveParameter} />
    </section>
  );
}
