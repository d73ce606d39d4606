// The live monitor (beTee, paper section 5): #/monitor lists the live runs and starts a
// simulation; #/monitor/NAME watches one run.
import RunList from "./RunList";
import RunView from "./RunView";
import StartSimulation from "./StartSimulation";
import "./dashboard.css";

export default function Dashboard({ run }) {
  if (run) return <RunView key={run} name={run} />;
  return (
    <div className="page dd-dashboard">
      <RunList />
      <StartSimulation />
    </div>
  );
}
