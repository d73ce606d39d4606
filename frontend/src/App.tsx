// The shell: who is signed in, the top bar, and the page of the present address (react-router,
// hash URLs: #/models/3, #/models/3/review/4/7, #/models/3/jobs/12, #/monitor, #/monitor/RUN).
import { useCallback, useEffect, useMemo, useState } from "react";
import { createHashRouter, Link, Outlet, RouterProvider, useLocation, useParams } from "react-router";
import { client, ok, type Schemas } from "./api";
import Dashboard from "./dashboard/Dashboard";
import Editor from "./editor/Editor";
import Jobs from "./jobs/Jobs";
import Login from "./pages/Login";
import ModelTabs, { type ModelTab } from "./pages/ModelTabs";
import Models from "./pages/Models";
import Review from "./review/Review";
import { parts } from "./routes";
import { SessionContext, useSession } from "./session";
import ThemePicker from "./theme/ThemePicker";
import styles from "./App.module.css";

const router = createHashRouter([
  {
    path: "/",
    element: <Shell />,
    children: [
      { index: true, element: <Models /> },
      { path: "models", element: <Models /> },
      { path: "models/:modelId/*", element: <ModelPage /> },
      { path: "monitor", element: <Dashboard run={null} /> },
      { path: "monitor/:run", element: <MonitorPage /> },
      { path: "*", element: <Models /> },
    ],
  },
]);

export default function App() {
  const [user, setUser] = useState<Schemas["UserPublic"] | null | undefined>(undefined); // undefined: not known yet

  useEffect(() => {
    ok(client.GET("/api/users/me"))
      .then(setUser)
      .catch(() => {
        setUser(null);
      });
  }, []);

  const signOut = useCallback(() => {
    void client
      .POST("/api/auth/logout")
      .catch(() => undefined)
      .finally(() => {
        setUser(null);
      });
  }, []);
  const session = useMemo(() => (user ? { user, signOut } : null), [user, signOut]);

  if (user === undefined) return <div className="page muted">Loading…</div>;
  if (session === null) return <Login onSignedIn={setUser} />;
  return (
    <SessionContext.Provider value={session}>
      <RouterProvider router={router} />
    </SessionContext.Provider>
  );
}

function Shell() {
  const { user, signOut } = useSession();
  const { pathname } = useLocation();
  const onMonitor = pathname.startsWith("/monitor");
  return (
    <div className={styles.app}>
      <header className={styles.topbar}>
        <Link className={styles.brand} to="/">
          DD-Designer
        </Link>
        <nav className={styles.nav}>
          <Link to="/" className={onMonitor ? "" : styles.active}>
            Models
          </Link>
          <Link to="/monitor" className={onMonitor ? styles.active : ""}>
            Monitor
          </Link>
        </nav>
        <span className={styles.spacer} />
        <ThemePicker />
        <span data-testid="user">{user.name}</span>
        <button type="button" onClick={signOut}>
          Sign out
        </button>
      </header>
      <main className={styles.main}>
        <Outlet />
      </main>
    </div>
  );
}

/** A model's pages: the editor (#/models/ID), its review (#/models/ID/review/...), its jobs. */
function ModelPage() {
  const { modelId: idText, "*": splat } = useParams();
  const { user } = useSession();
  const modelId = Number(idText);
  const [first, ...rest] = parts(splat);
  const tab: ModelTab = first === "review" || first === "jobs" ? first : "edit";
  return (
    <>
      <ModelTabs modelId={modelId} tab={tab} />
      {tab === "review" ? (
        <Review key={modelId} modelId={modelId} route={rest} user={user} />
      ) : tab === "jobs" ? (
        <Jobs key={modelId} modelId={modelId} route={rest} />
      ) : (
        <Editor key={modelId} modelId={modelId} />
      )}
    </>
  );
}

function MonitorPage() {
  const { run } = useParams();
  return <Dashboard run={run ?? null} />;
}
