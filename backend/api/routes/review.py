"""Team review: structural diff between revisions, anchored comments, review verdicts."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, HTTPException, Query, status

from backend.api.deps import CommentableModel, CurrentUser, ReadableModel, ReviewableModel, SessionDep
from backend.api.wire import comment_public
from backend.crud import review as crud
from backend.crud.revisions import get_revision, review_states
from backend.diff import diff_documents
from backend.documents import DocumentError
from backend.models import Revision
from backend.schemas import (
    CommentCreate,
    CommentPublic,
    Diff,
    Message,
    ReviewPublic,
    ReviewSet,
    ReviewStatus,
)

router = APIRouter(prefix="/models/{model_id}", tags=["review"])

NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": Message, "description": "No such model or revision, or you may not read it."}
}


def _revision(session, model_id: int, revision_id: int) -> Revision:
    revision = get_revision(session, model_id, revision_id)
    if revision is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no revision {revision_id} of model {model_id}")
    return revision


@router.get("/diff", summary="Structural diff of two revisions", response_model=Diff, responses=NOT_FOUND)
def diff(
    model_id: int,
    _model: ReadableModel,
    session: SessionDep,
    base: Annotated[int, Query(description="The older revision.")],
    head: Annotated[int, Query(description="The newer revision.")],
) -> Diff:
    """Processors, states and parameters added, removed and changed from `base` to `head`, a unified
    diff of each changed processor's code, and whether the change touches only the layout."""
    old, new = _revision(session, model_id, base), _revision(session, model_id, head)
    return Diff(base=old.id, head=new.id, **diff_documents(old.document, new.document))


def _check_anchor(revision: Revision, body: CommentCreate) -> None:
    """A comment's processor, state and line must exist in the revision it is anchored to."""
    document = revision.document
    if body.line is not None and body.processor is None:
        raise DocumentError(["body", "line"], "a code line needs a `processor`")
    if body.processor is not None:
        processors = {p.get("name"): p for p in document.get("processors") or [] if isinstance(p, dict)}
        if body.processor not in processors:
            raise DocumentError(
                ["body", "processor"], f"no processor {body.processor!r} in revision {revision.id}"
            )
        code = processors[body.processor].get("code")
        lines = len(code.splitlines()) if isinstance(code, str) else 0
        if body.line is not None and body.line > lines:
            raise DocumentError(["body", "line"], f"processor {body.processor!r} has {lines} code lines")
    if body.state is not None:
        states = {s.get("name") for s in document.get("states") or [] if isinstance(s, dict)}
        if body.state not in states:
            raise DocumentError(["body", "state"], f"no state {body.state!r} in revision {revision.id}")


@router.get(
    "/revisions/{revision_id}/comments",
    summary="List comments on a revision",
    response_model=list[CommentPublic],
    responses=NOT_FOUND,
)
def list_comments(
    model_id: int,
    revision_id: int,
    _model: ReadableModel,
    session: SessionDep,
    processor: Annotated[
        str | None, Query(max_length=200, description="Only comments on this processor.")
    ] = None,
) -> list[CommentPublic]:
    _revision(session, model_id, revision_id)
    return [comment_public(c) for c in crud.comments(session, revision_id, processor)]


@router.post(
    "/revisions/{revision_id}/comments",
    summary="Comment on a revision",
    response_model=CommentPublic,
    status_code=status.HTTP_201_CREATED,
    responses={**NOT_FOUND, 403: {"model": Message, "description": "Takes owner, editor or reviewer."}},
)
def add_comment(
    model_id: int,
    revision_id: int,
    _model: CommentableModel,
    body: CommentCreate,
    user: CurrentUser,
    session: SessionDep,
) -> CommentPublic:
    """A comment on the revision, optionally anchored to a processor (and a line of its code) or a state."""
    revision = _revision(session, model_id, revision_id)
    _check_anchor(revision, body)
    comment = crud.add_comment(
        session, revision.id, user, body=body.body, processor=body.processor, state=body.state, line=body.line
    )
    return comment_public(comment)


def _status(session, revision_id: int) -> ReviewStatus:
    history = [
        ReviewPublic(
            state=r.state,
            reviewer=r.reviewer.name if r.reviewer else None,
            comment=r.comment,
            created_at=r.created_at,
        )
        for r in crud.reviews(session, revision_id)
    ]
    state = review_states(session, [revision_id]).get(revision_id, "open")
    return ReviewStatus(revision_id=revision_id, state=state, history=history)


@router.get(
    "/revisions/{revision_id}/review",
    summary="Review state of a revision",
    response_model=ReviewStatus,
    responses=NOT_FOUND,
)
def read_review(model_id: int, revision_id: int, _model: ReadableModel, session: SessionDep) -> ReviewStatus:
    _revision(session, model_id, revision_id)
    return _status(session, revision_id)


@router.put(
    "/revisions/{revision_id}/review",
    summary="Set the review state of a revision",
    response_model=ReviewStatus,
    responses={**NOT_FOUND, 403: {"model": Message, "description": "Takes the reviewer or owner role."}},
)
def set_review(
    model_id: int,
    revision_id: int,
    _model: ReviewableModel,
    body: ReviewSet,
    user: CurrentUser,
    session: SessionDep,
) -> ReviewStatus:
    """Approve, request changes, or reopen. Each verdict is kept; the newest is the state."""
    _revision(session, model_id, revision_id)
    crud.set_review(session, revision_id, user, body.state, body.comment)
    return _status(session, revision_id)
