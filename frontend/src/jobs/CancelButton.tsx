// Cancel a queued or running job (POST /api/jobs/{id}/cancel): a queued one ends at once, a
// running one at its next progress report; the job's live state shows the end.
import { useState } from "react";
import { client, ok } from "../api";
import { errorMessage } from "./format";

export default function CancelButton({ job }: { job: { id: number } }) {
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const cancel = async () => {
    setBusy(true);
    setError(null);
    try {
      await ok(client.POST("/api/jobs/{job_id}/cancel", { params: { path: { job_id: job.id } } }));
    } catch (e) {
      setError(errorMessage(e)); // e.g. it ended meanwhile (409)
      setBusy(false);
    }
  };
  return (
    <>
      <button type="button" onClick={() => void cancel()} disabled={busy} aria-label={`cancel job ${job.id}`}>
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
