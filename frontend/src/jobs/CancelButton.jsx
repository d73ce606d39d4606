// Cancel a queued or running job (POST /api/jobs/{id}/cancel): a queued one ends at once, a
// running one at its next progress report; the job's live state shows the end.
import { useState } from "react";
import { api } from "../api";

export default function CancelButton({ job }) {
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState(null);
  const cancel = async () => {
    setBusy(true);
    setError(null);
    try {
      await api(`/jobs/${job.id}/cancel`, { method: "POST" });
    } catch (e) {
      setError(e.message); // e.g. it ended meanwhile (409)
      setBusy(false);
    }
  };
  return (
    <>
      <button type="button" onClick={cancel} disabled={busy} aria-label={`cancel job ${job.id}`}>
        {busy ? "Cancelling…" : "Cancel"}
      </button>
      {error && (
        <span className="error" role="alert">
          {error}
        </span>
      )}
    </>
  );
}
