// Which states a robot's plot shows: checkboxes grouped by class (paper 3.1: sensors, sensor
// variables, activations, targets, actuators), with a filter for robots with hundreds of states.
import { memo, useState } from "react";
import "./dashboard.css";

const CLASSES = ["activation", "actuator", "target", "sensor_var", "sensor", "local"];
const MAX_PICKS = 8; // more lines than this are unreadable in one small plot

function StatePicker({ robot, states, picked, onChange }) {
  const [filter, setFilter] = useState("");
  const needle = filter.trim().toLowerCase();
  const shown = needle ? states.filter((s) => s.name.toLowerCase().includes(needle)) : states;
  const groups = [...CLASSES, null].map((cls) => ({
    cls,
    states: shown.filter((s) => (cls === null ? !CLASSES.includes(s.cls) : s.cls === cls)),
  }));
  const toggle = (name) =>
    onChange(picked.includes(name) ? picked.filter((n) => n !== name) : [...picked, name].slice(-MAX_PICKS));

  return (
    <details className="dd-picker">
      <summary>
        States plotted ({picked.length} of {states.length})
      </summary>
      <input
        type="search"
        placeholder="filter states"
        aria-label={`filter the states of ${robot}`}
        value={filter}
        onChange={(e) => setFilter(e.target.value)}
      />
      {groups
        .filter((g) => g.states.length)
        .map((g) => (
          <fieldset key={g.cls ?? "other"}>
            <legend>{g.cls ?? "other"}</legend>
            {g.states.map((s) => (
              <label key={s.name} title={s.range ? `range ${s.range[0]} .. ${s.range[1]}` : undefined}>
                <input type="checkbox" checked={picked.includes(s.name)} onChange={() => toggle(s.name)} />
                {s.name}
              </label>
            ))}
          </fieldset>
        ))}
    </details>
  );
}

export default memo(StatePicker);
