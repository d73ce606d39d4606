// Who is signed in, for every page below the shell: `useSession()` gives the user and signing out.
import { createContext, useContext } from "react";
import type { Schemas } from "./api";

export interface Session {
  user: Schemas["UserPublic"];
  signOut: () => void;
}

export const SessionContext = createContext<Session | null>(null);

/** The session of the signed-in user; the shell renders pages only when there is one. */
export function useSession(): Session {
  const session = useContext(SessionContext);
  if (session === null) throw new Error("useSession outside the signed-in shell");
  return session;
}
