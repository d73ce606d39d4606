// The live monitor (beTee, paper section 5): #/monitor lists the live runs and starts a
// simulation; #/monitor/NAME watches one run.
import RunList from "./RunList";
import RunView from "./RunView";
import StartSimulation from "./StartSimulation";
import styles from "./Dashboard.module.css";

interface Props {
  /** The run to watch; null: the list of runs and the start form. */
  run: string | null;
}

export default function Dashboard({ run }: Props) {
  if (run) return <RunView key={run} name={run} />;
  return (
    <div className={styles.dashboard}>
      <RunList />
      <StartSimulation />
    </div>
  );
}
