// A job's files: a download link each, the zip of all, and text files shown on request (the
// first LIMIT bytes, with a note when the file is longer).
import { useEffect, useState } from "react";
import type { Schemas } from "../api";
import { LIMIT, isText, readText, type TextRead } from "./artifact";
import { errorMessage, formatSize, isAbort } from "./format";
import styles from "./Artifacts.module.css";

type Artifact = Schemas["ArtifactPublic"];

export default function Artifacts({ job }: { job: Schemas["JobPublic"] }) {
  const [shown, setShown] = useState<number | null>(null); // the artifact id shown inline
  if (!job.artifacts.length) {
    return (
      <section aria-label="files">
        <h3>Files</h3>
        <p className="muted">
          {job.state === "succeeded" ? "This job made no files." : "Files are kept when a job succeeds."}
        </p>
      </section>
    );
  }
  return (
    <section aria-label="files" className={styles.artifacts}>
      <h3>
        Files{" "}
        <a href={`/api/jobs/${job.id}/artifacts.zip`} download data-testid="artifacts-zip">
          download all ({job.artifacts.length}, zip)
        </a>
      </h3>
      <table data-testid="artifacts">
        <thead>
          <tr>
            <th>file</th>
            <th>size</th>
            <th>type</th>
            <th />
          </tr>
        </thead>
        <tbody>
          {job.artifacts.map((a) => (
            <ArtifactRow
              key={a.id}
              artifact={a}
              open={shown === a.id}
              onToggle={() => {
                setShown((id) => (id === a.id ? null : a.id));
              }}
            />
          ))}
        </tbody>
      </table>
    </section>
  );
}

function ArtifactRow({ artifact, open, onToggle }: { artifact: Artifact; open: boolean; onToggle: () => void }) {
  return (
    <>
      <tr data-testid="artifact" data-name={artifact.name}>
        <td>
          <a href={artifact.url} download>
            {artifact.name}
          </a>
        </td>
        <td className={styles.number}>{formatSize(artifact.size)}</td>
        <td className="muted">{artifact.media_type}</td>
        <td>
          {isText(artifact) && (
            <button type="button" className={styles.link} onClick={onToggle} aria-expanded={open}>
              {open ? "hide" : "show"}
            </button>
          )}
        </td>
      </tr>
      {open && (
        <tr className={styles.viewerRow}>
          <td colSpan={4}>
            <TextView artifact={artifact} />
          </td>
        </tr>
      )}
    </>
  );
}

function TextView({ artifact }: { artifact: Artifact }) {
  const [content, setContent] = useState<TextRead | null>(null);
  const [error, setError] = useState<string | null>(null);
  useEffect(() => {
    const abort = new AbortController();
    readText(artifact.url, { signal: abort.signal })
      .then(setContent)
      .catch((e: unknown) => {
        if (!isAbort(e)) setError(errorMessage(e));
      });
    return () => {
      abort.abort();
    };
  }, [artifact.url]);
  if (error) return <p className="error" role="alert">{`${artifact.name} cannot be read: ${error}`}</p>;
  if (!content) return <p className="muted">Reading {artifact.name}…</p>;
  return (
    <div className={styles.viewer} data-testid="artifact-text" data-name={artifact.name}>
      {content.truncated && (
        <p className="warning" data-testid="artifact-truncated">
          The first {formatSize(LIMIT)} of {formatSize(artifact.size)} are shown; download the file for the rest.
        </p>
      )}
      <pre>{content.text}</pre>
    </div>
  );
}
