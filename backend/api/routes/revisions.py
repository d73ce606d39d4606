"""Revisions and branches of a model, and saving (compare-and-set on the branch head)."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, File, Form, HTTPException, Query, UploadFile, status
from fastapi.responses import JSONResponse

from backend import checking
from backend.api.deps import CurrentUser, ReadableModel, SessionDep, SettingsDep, WritableModel
from backend.api.wire import revision_public, revision_summaries
from backend.crud import revisions as crud
from backend.documents import DocumentError, enforce_limits, parse_file
from backend.schemas import (
    BranchName,
    BranchPublic,
    Conflict,
    Message,
    RevisionCreate,
    RevisionPublic,
    RevisionSummary,
)

router = APIRouter(prefix="/models/{model_id}", tags=["revisions"])

NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": Message, "description": "No such model or revision, or you may not read it."}
}


# The answers of both ways to save (a JSON document or an uploaded file) besides 201.
SAVE_RESPONSES: dict[int | str, dict[str, Any]] = {
    **NOT_FOUND,
    403: {"model": Message, "description": "Saving takes the editor or owner role."},
    409: {"model": Conflict, "description": "The branch head is not `base` any more; nothing was stored."},
    413: {"description": "A limit (body size, processors, code length) was exceeded."},
}


@router.get("/revisions", summary="List revisions", response_model=list[RevisionSummary], responses=NOT_FOUND)
def list_revisions(
    model_id: int,
    _model: ReadableModel,
    session: SessionDep,
    branch: Annotated[BranchName | None, Query(description="Only revisions created on this branch.")] = None,
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
    offset: Annotated[int, Query(ge=0, le=10**9)] = 0,
) -> list[RevisionSummary]:
    """Newest first, without documents."""
    rows = crud.list_revisions(session, model_id, branch=branch, limit=limit, offset=offset)
    return revision_summaries(session, rows)


@router.get(
    "/revisions/{revision_id}", summary="Get a revision", response_model=RevisionPublic, responses=NOT_FOUND
)
def read_revision(
    model_id: int, revision_id: int, _model: ReadableModel, session: SessionDep
) -> RevisionPublic:
    """One revision with its document and the checker's answer from when it was saved."""
    revision = crud.get_revision(session, model_id, revision_id)
    if revision is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no revision {revision_id} of model {model_id}")
    return revision_public(session, revision)


@router.get("/branches", summary="List branches", response_model=list[BranchPublic], responses=NOT_FOUND)
def list_branches(model_id: int, model: ReadableModel) -> list[BranchPublic]:
    return [
        BranchPublic(name=b.name, head=b.head_revision_id, created_at=b.created_at) for b in model.branches
    ]


@router.post(
    "/revisions",
    summary="Save a revision",
    response_model=RevisionPublic,
    status_code=status.HTTP_201_CREATED,
    responses=SAVE_RESPONSES,
)
def save_revision(
    model_id: int,
    model: WritableModel,
    body: RevisionCreate,
    user: CurrentUser,
    session: SessionDep,
    settings: SettingsDep,
    branch: Annotated[
        BranchName | None, Query(description="Same as the body's `branch` (the body wins if both are given).")
    ] = None,
):
    """Store `document` as a new revision after `base` on a branch (default: the model's default branch).

    - 201: stored; the branch head is now the new revision.
    - 409: another save moved the head first. Nothing was stored; the answer carries the current head.
      Keep the draft by resubmitting against that head, or by saving it with `branch` set to a new
      name: a branch that does not exist yet starts at the new revision (its parent is `base`).

    The checker runs on every save and its answer is stored with the revision (`ok`, `check`).
    A document with errors is stored as well, so that no work is lost; `ok` is then false.
    """
    return _store(
        session, settings, user, model, body.base, body.document, body.message, body.branch or branch
    )


def _store(session, settings, user, model, base_id: int, document: dict, message: str, branch: str | None):
    model_id = model.id
    enforce_limits(document, settings.limits)
    base = crud.get_revision(session, model.id, base_id)
    if base is None:
        raise DocumentError(["body", "base"], f"revision {base_id} is not a revision of model {model_id}")
    # End the reading transaction before the (possibly slow) check: on SQLite a writer session holds
    # the write lock from its first statement, and the check needs no database.
    session.commit()
    check = checking.check(document)
    outcome = crud.save(
        session, model, base=base, document=document, message=message, branch=branch, author=user, check=check
    )
    if isinstance(outcome, crud.Stale):
        conflict = Conflict(
            detail=f"branch {outcome.branch!r} moved on to revision {outcome.head.id}; your draft was not stored",
            branch=outcome.branch,
            head=revision_public(session, outcome.head),
        )
        return JSONResponse(conflict.model_dump(mode="json"), status_code=status.HTTP_409_CONFLICT)
    return revision_public(session, outcome.revision)


@router.post(
    "/revisions/import",
    summary="Save an uploaded file as a revision",
    response_model=RevisionPublic,
    status_code=status.HTTP_201_CREATED,
    responses=SAVE_RESPONSES,
)
def import_revision(
    model_id: int,
    model: WritableModel,
    file: Annotated[UploadFile, File(description="A model document, YAML (.yaml/.yml) or JSON (.json).")],
    base: Annotated[int, Form(description="The revision the file's content was based on.")],
    user: CurrentUser,
    session: SessionDep,
    settings: SettingsDep,
    message: Annotated[str | None, Form(max_length=10_000)] = None,
    branch: Annotated[BranchName | None, Form()] = None,
):
    """Like saving a revision, with the document read from an uploaded YAML or JSON file."""
    filename = file.filename or "upload"
    document = parse_file(filename, file.file.read(), settings.limits)
    text = message if message is not None else f"Imported from {filename}"
    return _store(session, settings, user, model, base, document, text, branch)
