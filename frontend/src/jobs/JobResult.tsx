// What a job made, by kind: check: the checker's answer (from check.json); generate: the files
// per target; build: the compile times; simulate: the metrics; benchmark: the two revisions
// side by side with means and 95 % intervals over the seeds. A result that does not have the
// shape its kind gives (result.ts) is shown as JSON.
import { useEffect, useState } from "react";
import type { Schemas } from "../api";
import { readText } from "./artifact";
import { CheckAnswer } from "./Diagnostics";
import { errorMessage, formatNumber, isAbort, paramText } from "./format";
import {
  interval,
  isBenchmarkSummary,
  isBuildSummary,
  isCheckAnswer,
  isCheckSummary,
  isGenerateSummary,
  isMetrics,
  type BenchmarkSummary,
  type BuildSummary,
  type CheckSummary,
  type GenerateSummary,
  type Metrics as MetricsResult,
} from "./result";
import { Stat, Stats } from "./Stats";
import styles from "./JobResult.module.css";

type Job = Schemas["JobPublic"];

export default function JobResult({ job }: { job: Job }) {
  const { result } = job;
  if (!result) return null;
  return (
    <section aria-label="result" data-testid="job-result">
      <h3>Result</h3>
      <ResultView job={job} result={result} />
    </section>
  );
}

function ResultView({ job, result }: { job: Job; result: NonNullable<Job["result"]> }) {
  if (job.kind === "check" && isCheckSummary(result)) return <CheckResultView job={job} result={result} />;
  if (job.kind === "generate" && isGenerateSummary(result)) return <GenerateResultView result={result} />;
  if (job.kind === "build" && isBuildSummary(result)) return <BuildResultView result={result} />;
  if (job.kind === "simulate" && isMetrics(result)) return <Metrics result={result} />;
  if (job.kind === "benchmark" && isBenchmarkSummary(result)) return <BenchmarkResultView job={job} result={result} />;
  return <pre>{JSON.stringify(result, null, 2)}</pre>;
}

function CheckResultView({ job, result }: { job: Job; result: CheckSummary }) {
  const url = job.artifacts.find((a) => a.name === "check.json")?.url;
  const [answer, setAnswer] = useState<Schemas["CheckResult"] | null>(null);
  const [error, setError] = useState<string | null>(null);
  useEffect(() => {
    if (!url) return undefined;
    const abort = new AbortController();
    // check.json is the checker's answer; far below the limit even for a large model
    readText(url, { signal: abort.signal, limit: 16 * 1024 * 1024 })
      .then(({ text }) => {
        const read: unknown = JSON.parse(text);
        if (isCheckAnswer(read)) setAnswer(read);
        else setError("it is not the checker's answer");
      })
      .catch((e: unknown) => {
        if (!isAbort(e)) setError(errorMessage(e));
      });
    return () => {
      abort.abort();
    };
  }, [url]);
  return (
    <>
      <Stats>
        <Stat label="verdict" value={result.ok ? "ok" : "has errors"} testId="check-ok" />
        <Stat label="errors" value={result.errors} />
        <Stat label="warnings" value={result.warnings} />
        <Stat label="processors scheduled" value={result.processors_scheduled} />
      </Stats>
      {error && <p className="error">check.json cannot be read: {error}</p>}
      {answer ? <CheckAnswer answer={answer} /> : url && !error && <p className="muted">Reading check.json…</p>}
    </>
  );
}

function GenerateResultView({ result }: { result: GenerateSummary }) {
  return (
    <p data-testid="generated-summary">
      {result.files.length} files for {result.targets.join(", ")}:{" "}
      <span className="muted">{result.files.join(", ")}</span>
    </p>
  );
}

function BuildResultView({ result }: { result: BuildSummary }) {
  const seconds = Object.entries(result.compile_s ?? {});
  return (
    <>
      <Stats testId="compile-seconds">
        {seconds.map(([file, s]) => (
          <Stat key={file} label={`compile ${file}`} value={`${s.toFixed(1)} s`} />
        ))}
      </Stats>
      {seconds.some(([, s]) => s === 0) && (
        <p className="muted">0 s: the same code was compiled before and came from the cache.</p>
      )}
    </>
  );
}

/** A simulation's metrics: the score, the shots, the time simulated, and each shot on request. */
export function Metrics({ result }: { result: MetricsResult }) {
  const { shots } = result;
  const shotResults = result.shot_results ?? [];
  return (
    <>
      <Stats testId="metrics">
        {Object.entries(result.score ?? {}).map(([team, goals]) => (
          <Stat key={team} label={`score ${team}`} value={goals} />
        ))}
        <Stat label="shots" value={shots.total} testId="shots-total" />
        <Stat label="on target" value={shots.on_target} testId="shots-on-target" />
        <Stat label="saved" value={shots.saved} testId="shots-saved" />
        <Stat label="goals" value={shots.goals} testId="shots-goals" />
        <Stat label="simulated" value={`${formatNumber(result.seconds, 1)} s`} />
        <Stat label="realtime factor" value={formatNumber(result.realtime_factor, 1)} testId="realtime-factor" />
      </Stats>
      {shotResults.length > 0 && (
        <details>
          <summary>the {shotResults.length} shots</summary>
          <table>
            <thead>
              <tr>
                <th>#</th>
                <th>speed</th>
                <th>on target</th>
                <th>outcome</th>
                <th>after</th>
              </tr>
            </thead>
            <tbody>
              {shotResults.map((s) => (
                <tr key={s.index}>
                  <td>{s.index}</td>
                  <td>{formatNumber(s.speed)} m/s</td>
                  <td>{s.on_target ? "yes" : "no"}</td>
                  <td>{s.outcome}</td>
                  <td>{formatNumber(s.seconds)} s</td>
                </tr>
              ))}
            </tbody>
          </table>
        </details>
      )}
    </>
  );
}

function BenchmarkResultView({ job, result }: { job: Job; result: BenchmarkSummary }) {
  const names: Record<string, string> = {
    revision: `#${String(job.revision_id)}`,
    against: `#${paramText(job.params.against)}`,
  };
  const sides = Object.keys(result.summary);
  // The service's figures over the seeds (sim.benchmark: mean and Student's t interval), and the
  // seed-by-seed difference: runs of one seed share the shots and the noise.
  const first = sides.length ? result.summary[sides[0]] : undefined;
  const labels = Object.keys(first?.metrics ?? {});
  const difference = result.difference ?? {};
  return (
    <>
      <p>
        {result.seeds.length} seeds ({result.seeds.join(", ")}) per revision; mean [95 % interval] over the seeds.
      </p>
      <table className={styles.benchmark} data-testid="benchmark">
        <thead>
          <tr>
            <th />
            {sides.map((side) => (
              <th key={side}>
                {side} {names[side]}
              </th>
            ))}
            <th>difference (revision − against)</th>
          </tr>
        </thead>
        <tbody>
          {labels.map((label) => (
            <tr key={label}>
              <th>{label}</th>
              {sides.map((side) => (
                <td key={side} className={styles.number}>
                  {interval(result.summary[side].metrics[label])}
                </td>
              ))}
              <td className={styles.number}>{interval(difference[label])}</td>
            </tr>
          ))}
          <tr>
            <th>save rate over all seeds (pooled shots)</th>
            {sides.map((side) => (
              <td key={side} className={styles.number}>
                {formatNumber(result.summary[side].save_rate, 3)}
              </td>
            ))}
            <td />
          </tr>
        </tbody>
      </table>
    </>
  );
}
