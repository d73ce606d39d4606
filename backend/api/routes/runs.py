"""Live monitoring runs: what `/ws/runs/{name}` can watch right now."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, Request

from backend.api.deps import HubDep, Reader, SessionDep, authorize_for
from backend.jobs.wire import RunPublic

router = APIRouter(tags=["jobs"])


@router.get("/runs", summary="List live monitoring runs", response_model=list[RunPublic])
def list_runs(request: Request, user: Reader, session: SessionDep, hub: HubDep) -> list[RunPublic]:
    """Runs with a source pushing frames (a simulation job, an outside source on `/ws/ingest/{name}`)
    or waiting for one (a simulation job that has not started yet). Runs of a model you may not
    read are left out."""
    listed = []
    for run in hub.runs():
        if run.ended:
            continue
        if run.model_id is not None:
            try:
                authorize_for(request, session, user, run.model_id, "read")
            except HTTPException:
                continue
        listed.append(
            RunPublic(
                name=run.name,
                source=run.source,
                model_id=run.model_id,
                robots=len(run.widths),
                frames=run.seq,
                clients=len(run.subscribers),
                started_at=run.started_at,
                live=run.attached,
            )
        )
    return listed
