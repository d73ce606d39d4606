// A model's jobs (#/models/ID/jobs): start one, the list of them; #/models/ID/jobs/JOB is one job.
import JobList from "./JobList";
import JobPage from "./JobPage";
import StartJob from "./StartJob";
import "./jobs.css";

export default function Jobs({ modelId, route }) {
  const jobId = route?.[0] ? Number(route[0]) : null;
  if (jobId !== null) return <JobPage key={jobId} modelId={modelId} jobId={jobId} />;
  return (
    <div className="page dd-jobs">
      <StartJob modelId={modelId} />
      <JobList modelId={modelId} />
    </div>
  );
}
