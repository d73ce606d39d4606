// Which states a robot's plot shows: checkboxes grouped by class (paper 3.1: sensors, sensor
// variables, activations, targets, actuators), with a filter for robots with hundreds of states.
import { memo, useState } from "react";
import { pickGroups, togglePick } from "./picks";
import type { TracedState } from "./states";
import styles from "./StatePicker.module.css";

interface Props {
  /** The robot's name, for the filter's label. */
  robot: string;
  states: readonly TracedState[];
  /** The names of the states plotted, in the order picked. */
  picked: readonly string[];
  onChange: (picked: string[]) => void;
}

function StatePicker({ robot, states, picked, onChange }: Props) {
  const [filter, setFilter] = useState("");
  const groups = pickGroups(states, filter);

  return (
    <details className={styles.picker}>
      <summary>
        States plotted ({picked.length} of {states.length})
      </summary>
      <input
        type="search"
        placeholder="filter states"
        aria-label={`filter the states of ${robot}`}
        value={filter}
        onChange={(e) => {
          setFilter(e.target.value);
        }}
      />
      {groups.map((g) => (
        <fieldset key={g.label}>
          <legend>{g.label}</legend>
          {g.states.map((s) => (
            <label key={s.name} title={s.range ? `range ${s.range[0]} .. ${s.range[1]}` : undefined}>
              <input
                type="checkbox"
                checked={picked.includes(s.name)}
                onChange={() => {
                  onChange(togglePick(picked, s.name));
                }}
              />
              {s.name}
            </label>
          ))}
        </fieldset>
      ))}
    </details>
  );
}

export default memo(StatePicker);
