// Placeholder until the node editor lands (see frontend/README.md).
export default function Editor({ modelId }) {
  return <div className="page muted">The editor of model {modelId} is not built yet.</div>;
}
