"""Background jobs: generate, build, simulate, benchmark (and check), behind one executor seam.

- `spec.py`: what a job is given (`JobSpec`) and gives back (`JobOutcome`), picklable, no database.
- `kinds.py`: the job functions, one per kind; they run in a worker process or on a Dask worker.
- `executor.py`: the seam: `LocalExecutor` (worker processes, the default) and `DaskExecutor`
  (when `DD_DASK_SCHEDULER` names a scheduler); both run `kinds.run_job`.
- `service.py`: `JobService`, which the app keeps: it creates job rows, submits them, writes their
  progress, results and artifacts, and at startup fails the jobs a previous server left behind.
- `events.py`: progress events for `/ws/jobs/{id}`.
"""
