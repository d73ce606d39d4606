// The live monitor (beTee, paper section 5): #/monitor lists the live runs and starts a
// simulation; #/monitor/NAME watches one run.
import RunList from "./RunList.jsx";
import RunView from "./RunView.jsx";
import StartSimulation from "./StartSimulation.jsx";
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
