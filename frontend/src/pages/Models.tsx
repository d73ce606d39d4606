// The stored models: open one in the editor, or import a model file (YAML or JSON).
import { useEffect, useState, type ChangeEvent } from "react";
import { Link, useNavigate } from "react-router";
import { client, ok, type Schemas } from "../api";
import { path } from "../routes";
import styles from "./Models.module.css";

export default function Models() {
  const [models, setModels] = useState<Schemas["ModelPublic"][] | null>(null);
  const [error, setError] = useState<string | null>(null);
  const navigate = useNavigate();

  useEffect(() => {
    ok(client.GET("/api/models"))
      .then(setModels)
      .catch((e: unknown) => {
        setError((e as Error).message);
      });
  }, []);

  const importFile = async (event: ChangeEvent<HTMLInputElement>) => {
    const file = event.target.files?.[0];
    event.target.value = "";
    if (!file) return;
    setError(null);
    try {
      const model = await ok(
        client.POST("/api/models/import", {
          // The schema calls the upload a binary string; the browser sends the file as it is.
          body: { file: file as unknown as string, visibility: "private" },
          bodySerializer: (body) => {
            const form = new FormData();
            form.append("file", body.file as unknown as Blob, file.name);
            return form;
          },
        }),
      );
      void navigate(path("models", model.id));
    } catch (e) {
      setError(`${file.name}: ${(e as Error).message}`);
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
        <ul className={styles.models} data-testid="models">
          {models.map((m) => (
            <li key={m.id}>
              <Link to={path("models", m.id)}>{m.name}</Link>
              <span className="muted"> revision {m.head ?? "none"}</span>
            </li>
          ))}
          {models.length === 0 && <li className="muted">No models yet.</li>}
        </ul>
      )}
      <label className={styles.import}>
        Import a model file…
        <input type="file" accept=".yaml,.yml,.json" onChange={(event) => void importFile(event)} hidden />
      </label>
    </div>
  );
}
