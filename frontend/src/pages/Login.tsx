// The sign-in form: a user name and a password for a session cookie.
import { useState, type SubmitEvent } from "react";
import { ApiError, client, ok, type Schemas } from "../api";
import styles from "./Login.module.css";

export default function Login({ onSignedIn }: { onSignedIn: (user: Schemas["UserPublic"]) => void }) {
  const [username, setUsername] = useState("");
  const [password, setPassword] = useState("");
  const [error, setError] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);

  const submit = async (event: SubmitEvent<HTMLFormElement>) => {
    event.preventDefault();
    setBusy(true);
    setError(null);
    try {
      onSignedIn(await ok(client.POST("/api/auth/login", { body: { username, password } })));
    } catch (e) {
      setError(e instanceof ApiError && e.status === 401 ? "wrong user name or password" : (e as Error).message);
    } finally {
      setBusy(false);
    }
  };

  return (
    <form className={styles.login} onSubmit={(event) => void submit(event)}>
      <h1>DD-Designer</h1>
      <label>
        User
        <input
          name="username"
          value={username}
          onChange={(e) => {
            setUsername(e.target.value);
          }}
          autoFocus
        />
      </label>
      <label>
        Password
        <input
          name="password"
          type="password"
          value={password}
          onChange={(e) => {
            setPassword(e.target.value);
          }}
        />
      </label>
      <button type="submit" className="primary" disabled={busy || !username}>
        Sign in
      </button>
      {error && (
        <p className="error" role="alert">
          {error}
        </p>
      )}
    </form>
  );
}
