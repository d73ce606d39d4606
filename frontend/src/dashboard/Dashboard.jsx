// Placeholder until the monitoring dashboard lands (see frontend/README.md).
export default function Dashboard() {
  return <div className="page muted">The monitoring dashboard is not built yet.</div>;
}
