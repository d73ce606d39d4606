// The shell: who is signed in, the top bar, and the page of the present route.
import { useCallback, useEffect, useState } from "react";
import { api } from "./api";
import Dashboard from "./dashboard/Dashboard";
import Editor from "./editor/Editor";
import Jobs from "./jobs/Jobs";
import Login from "./pages/Login";
import ModelTabs from "./pages/ModelTabs";
import Models from "./pages/Models";
import Review from "./review/Review";
import { href, useRoute } from "./router";

export default function App() {
  const [user, setUser] = useState(undefined); // undefined: not known yet; null: signed out
  const route = useRoute();

  const refresh = useCallback(() => {
    api("/users/me")
      .then(setUser)
      .catch(() => setUser(null));
  }, []);
  useEffect(refresh, [refresh]);

  const logout = async () => {
    await api("/auth/logout", { method: "POST" }).catch(() => {});
    setUser(null);
  };

  if (user === undefined) return <div className="page muted">Loading…</div>;
  if (user === null) return <Login onSignedIn={setUser} />;

  const [page, ...rest] = route;
  return (
    <div className="app">
      <header className="topbar">
        <a className="brand" href={href()}>
          DD-Designer
        </a>
        <nav>
          <a href={href()} className={page === "" || page === "models" ? "active" : ""}>
            Models
          </a>
          <a href={href("monitor")} className={page === "monitor" ? "active" : ""}>
            Monitor
          </a>
        </nav>
        <span className="spacer" />
        <span className="user" data-testid="user">
          {user.name}
        </span>
        <button type="button" onClick={logout}>
          Sign out
        </button>
      </header>
      <main>
        {page === "models" && rest[0] ? (
          <ModelPage modelId={Number(rest[0])} tab={rest[1] || "edit"} rest={rest.slice(2)} user={user} />
        ) : page === "monitor" ? (
          <Dashboard run={rest[0] || null} />
        ) : (
          <Models />
        )}
      </main>
    </div>
  );
}

/** A model's pages: the editor (#/models/ID), its review (#/models/ID/review/...), its jobs. */
function ModelPage({ modelId, tab, rest, user }) {
  return (
    <>
      <ModelTabs modelId={modelId} tab={tab} />
      {tab === "review" ? (
        <Review key={modelId} modelId={modelId} route={rest} user={user} />
      ) : tab === "jobs" ? (
        <Jobs key={modelId} modelId={modelId} route={rest} user={user} />
      ) : (
        <Editor key={modelId} modelId={modelId} user={user} />
      )}
    </>
  );
}
