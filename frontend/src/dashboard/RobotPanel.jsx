// One robot of a run: its activation bars, a plot of the states picked, and the newest values.
import { useMemo, useState } from "react";
import ActivationBars, { round } from "./ActivationBars";
import StatePicker from "./StatePicker";
import StatePlot, { COLORS } from "./StatePlot";
import { activations, defaultPicks } from "./states";
import "./dashboard.css";

/** `robot`: {name, team, states}; `index`: its place in the frames; `version`: changes with new frames. */
export default function RobotPanel({ robot, index, history, version }) {
  const bars = useMemo(() => activations(robot.states), [robot]);
  const [picked, setPicked] = useState(() => defaultPicks(robot.states));
  const series = useMemo(
    () => picked.map((name) => robot.states.find((s) => s.name === name)).filter(Boolean),
    [picked, robot],
  );
  const columns = series.map((s) => s.column);
  // the history is written in place: `version` is what says it has new frames
  const data = useMemo(() => history.series(index, columns), [history, index, series, version]);
  const onField = history.length === 0 || history.present[index][history.newest()] === 1;

  return (
    <section className="dd-robot" aria-label={`robot ${robot.name}`} data-testid={`robot-${robot.name}`}>
      <header>
        <h3>{robot.name}</h3>
        {robot.team && <span className="muted">team {robot.team}</span>}
        {!onField && <span className="warning">not on the field</span>}
      </header>
      <ActivationBars states={bars} values={bars.map((s) => history.latest(index, s.column))} />
      <StatePlot series={series} data={data} label={`${robot.name}: ${picked.join(", ")} over time`} />
      <ul className="dd-legend">
        {series.map((s, i) => {
          const v = history.latest(index, s.column);
          return (
            <li key={s.name} data-testid={`series-${s.name}`} data-value={v === null ? "" : round(v)}>
              <span className="dd-swatch" style={{ background: COLORS[i % COLORS.length] }} />
              {s.name} <span className="dd-value">{v === null ? "–" : format(v)}</span>
            </li>
          );
        })}
      </ul>
      <StatePicker robot={robot.name} states={robot.states} picked={picked} onChange={setPicked} />
    </section>
  );
}

function format(v) {
  return Math.abs(v) >= 1000 || (v !== 0 && Math.abs(v) < 0.001) ? v.toExponential(2) : v.toFixed(3);
}
