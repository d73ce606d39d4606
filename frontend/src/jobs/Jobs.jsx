// Placeholder until the jobs page lands (see frontend/README.md).
export default function Jobs({ modelId }) {
  return <div className="page muted">The jobs of model {modelId} are not built yet.</div>;
}
