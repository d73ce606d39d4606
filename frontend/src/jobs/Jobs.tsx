// A model's jobs (#/models/ID/jobs): start one, the list of them; #/models/ID/jobs/JOB is one job.
import JobList from "./JobList";
import JobPage from "./JobPage";
import StartJob from "./StartJob";
import styles from "./Page.module.css";

interface JobsProps {
  modelId: number;
  /** the address's parts after "jobs": [] for the list, [JOB] for one job */
  route: string[];
}

export default function Jobs({ modelId, route }: JobsProps) {
  const jobId = route[0] ? Number(route[0]) : null;
  if (jobId !== null) return <JobPage key={jobId} modelId={modelId} jobId={jobId} />;
  return (
    <div className={styles.page}>
      <StartJob modelId={modelId} />
      <JobList modelId={modelId} />
    </div>
  );
}
