// One robot of a run: its activation bars, a plot of the states picked, and the newest values.
import { useMemo, useState } from "react";
import ActivationBars from "./ActivationBars";
import { formatValue, round } from "./format";
import type { StateHistory } from "./history";
import { seriesColor } from "./plotOptions";
import StatePicker from "./StatePicker";
import StatePlot from "./StatePlot";
import { activations, defaultPicks, type TracedState } from "./states";
import type { RunRobot } from "./stream";
import styles from "./RobotPanel.module.css";

interface Props {
  robot: RunRobot;
  /** Its place in the frames. */
  index: number;
  history: StateHistory;
}

export default function RobotPanel({ robot, index, history }: Props) {
  const bars = useMemo(() => activations(robot.states), [robot]);
  const [picked, setPicked] = useState(() => defaultPicks(robot.states));
  const series = useMemo(
    () => picked.map((name) => robot.states.find((s) => s.name === name)).filter((s): s is TracedState => s !== undefined),
    [picked, robot],
  );
  // Read at each render: the history is written in place, and the run view renders its robots
  // again exactly when it has new frames (at most once per animation frame).
  const data = history.series(index, series.map((s) => s.column));
  const onField = history.length === 0 || history.onField(index);

  return (
    <section className={styles.robot} aria-label={`robot ${robot.name}`} data-testid={`robot-${robot.name}`}>
      <header className={styles.header}>
        <h3>{robot.name}</h3>
        {robot.team !== null && robot.team !== "" && <span className="muted">team {robot.team}</span>}
        {!onField && <span className="warning">not on the field</span>}
      </header>
      <ActivationBars states={bars} values={bars.map((s) => history.latest(index, s.column))} />
      <StatePlot series={series} data={data} label={`${robot.name}: ${picked.join(", ")} over time`} />
      <ul className={styles.legend}>
        {series.map((s, i) => {
          const v = history.latest(index, s.column);
          return (
            <li key={s.name} data-testid={`series-${s.name}`} data-value={v === null ? "" : round(v)}>
              <span className={styles.swatch} style={{ background: seriesColor(i) }} />
              {s.name} <span className={styles.value}>{v === null ? "–" : formatValue(v)}</span>
            </li>
          );
        })}
      </ul>
      <StatePicker robot={robot.name} states={robot.states} picked={picked} onChange={setPicked} />
    </section>
  );
}
