// The stored models: open one in the editor, or import a model file (YAML or JSON).
import { useEffect, useState } from "react";
import { api } from "../api";
import { go, href } from "../router";

export default function Models() {
  const [models, setModels] = useState(null);
  const [error, setError] = useState(null);

  useEffect(() => {
    api("/models")
      .then(setModels)
      .catch((e) => setError(e.message));
  }, []);

  const importFile = async (event) => {
    const file = event.target.files[0];
    event.target.value = "";
    if (!file) return;
    setError(null);
    const form = new FormData();
    form.append("file", file);
    try {
      const model = await api("/models/import", { method: "POST", body: form });
      go("models", model.id);
    } catch (e) {
      setError(`${file.name}: ${e.message}`);
    }
  };

  return (
    <div className="page">
      <h2>Models</h2>
      {error && (
        <p className="error" role="alert">
          {error}
        </p>
      )}
      {models === null && !error && <p className="muted">Loading…</p>}
      {models && (
        <ul className="models" data-testid="models">
          {models.map((m) => (
            <li key={m.id}>
              <a href={href("models", m.id)}>{m.name}</a>
              <span className="muted"> revision {m.head ?? "none"}</span>
            </li>
          ))}
          {models.length === 0 && <li className="muted">No models yet.</li>}
        </ul>
      )}
      <label className="button">
        Import a model file…
        <input type="file" accept=".yaml,.yml,.json" onChange={importFile} hidden />
      </label>
    </div>
  );
}
