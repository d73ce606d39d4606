// Placeholder until the review page lands (see frontend/README.md).
export default function Review({ modelId }) {
  return <div className="page muted">The review of model {modelId} is not built yet.</div>;
}
