// What a job made, by kind: check: the checker's answer (from check.json); generate: the files
// per target; build: the compile times; simulate: the metrics; benchmark: the two revisions
// side by side with means and 95 % intervals over the seeds.
import { useEffect, useState } from "react";
import { readText } from "./artifact";
import { CheckAnswer } from "./Diagnostics";
import { formatNumber } from "./format";

export default function JobResult({ job }) {
  const result = job.result;
  if (!result) return null;
  const View = VIEWS[job.kind];
  return (
    <section aria-label="result" className="dd-result" data-testid="job-result">
      <h3>Result</h3>
      {View ? <View job={job} result={result} /> : <pre>{JSON.stringify(result, null, 2)}</pre>}
    </section>
  );
}

function CheckResultView({ job, result }) {
  const file = job.artifacts.find((a) => a.name === "check.json");
  const [answer, setAnswer] = useState(null);
  const [error, setError] = useState(null);
  useEffect(() => {
    if (!file) return undefined;
    const abort = new AbortController();
    // check.json is the checker's answer; far below the limit even for a large model
    readText(file.url, { signal: abort.signal, limit: 16 * 1024 * 1024 })
      .then(({ text }) => setAnswer(JSON.parse(text)))
      .catch((e) => e.name !== "AbortError" && setError(e.message));
    return () => abort.abort();
  }, [file?.url]);
  return (
    <>
      <dl className="dd-job-stats">
        <Stat label="verdict" value={result.ok ? "ok" : "has errors"} id="check-ok" />
        <Stat label="errors" value={result.errors} />
        <Stat label="warnings" value={result.warnings} />
        <Stat label="processors scheduled" value={result.processors_scheduled} />
      </dl>
      {error && <p className="error">check.json cannot be read: {error}</p>}
      {answer ? <CheckAnswer answer={answer} /> : file && !error && <p className="muted">Reading check.json…</p>}
    </>
  );
}

function GenerateResultView({ result }) {
  return (
    <p data-testid="generated-summary">
      {result.files.length} files for {result.targets.join(", ")}:{" "}
      <span className="muted">{result.files.join(", ")}</span>
    </p>
  );
}

function BuildResultView({ result }) {
  const seconds = result.compile_s || {};
  return (
    <>
      <dl className="dd-job-stats" data-testid="compile-seconds">
        {Object.entries(seconds).map(([file, s]) => (
          <Stat key={file} label={`compile ${file}`} value={`${s.toFixed(1)} s`} />
        ))}
      </dl>
      {Object.values(seconds).some((s) => s === 0) && (
        <p className="muted">0 s: the same code was compiled before and came from the cache.</p>
      )}
    </>
  );
}

export function Metrics({ result }) {
  const shots = result.shots || {};
  return (
    <>
      <dl className="dd-job-stats" data-testid="metrics">
        {Object.entries(result.score || {}).map(([team, goals]) => (
          <Stat key={team} label={`score ${team}`} value={goals} />
        ))}
        <Stat label="shots" value={shots.total} id="shots-total" />
        <Stat label="on target" value={shots.on_target} id="shots-on-target" />
        <Stat label="saved" value={shots.saved} id="shots-saved" />
        <Stat label="goals" value={shots.goals} id="shots-goals" />
        <Stat label="simulated" value={`${formatNumber(result.seconds, 1)} s`} />
        <Stat label="realtime factor" value={formatNumber(result.realtime_factor, 1)} id="realtime-factor" />
      </dl>
      {result.shot_results?.length > 0 && (
        <details>
          <summary>the {result.shot_results.length} shots</summary>
          <table className="dd-shots">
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
              {result.shot_results.map((s) => (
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


function BenchmarkResultView({ job, result }) {
  const names = { revision: `#${job.revision_id}`, against: `#${job.params.against}` };
  const sides = Object.keys(result.summary || {});
  // The service's figures over the seeds (sim.benchmark: mean and Student's t interval), and the
  // seed-by-seed difference: runs of one seed share the shots and the noise.
  const labels = Object.keys(result.summary?.[sides[0]]?.metrics || {});
  const difference = result.difference || {};
  return (
    <>
      <p>
        {result.seeds.length} seeds ({result.seeds.join(", ")}) per revision; mean [95 % interval] over the seeds.
      </p>
      <table className="dd-benchmark" data-testid="benchmark">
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
                <td key={side} className="dd-number">
                  {interval(result.summary[side].metrics[label])}
                </td>
              ))}
              <td className="dd-number">{interval(difference[label])}</td>
            </tr>
          ))}
          <tr>
            <th>save rate over all seeds (pooled shots)</th>
            {sides.map((side) => (
              <td key={side} className="dd-number">
                {formatNumber(result.summary?.[side]?.save_rate, 3)}
              </td>
            ))}
            <td />
          </tr>
        </tbody>
      </table>
    </>
  );
}

/** "0.667 [0.421, 0.912]": the mean and its 95 % interval, or the mean alone from one seed. */
function interval(figure) {
  if (!figure) return "–";
  const { mean, ci95, values } = figure;
  if (values.length < 2) return mean.toFixed(3);
  return `${mean.toFixed(3)} [${ci95[0].toFixed(3)}, ${ci95[1].toFixed(3)}]`;
}

function Stat({ label, value, id }) {
  return (
    <div>
      <dt>{label}</dt>
      <dd data-testid={id}>{value ?? "–"}</dd>
    </div>
  );
}

const VIEWS = {
  check: CheckResultView,
  generate: GenerateResultView,
  build: BuildResultView,
  simulate: ({ result }) => <Metrics result={result} />,
  benchmark: BenchmarkResultView,
};
