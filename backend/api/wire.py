"""ORM rows to wire models (backend/schemas.py)."""

from __future__ import annotations

import logging
from typing import Any

from pydantic import ValidationError
from sqlalchemy.orm import Session

from backend.crud.revisions import review_states
from backend.models import Branch, Comment, Model, ReviewState, Revision, Role
from backend.schemas import (
    BranchPublic,
    CheckResult,
    CommentPublic,
    ModelDetail,
    RevisionPublic,
    RevisionSummary,
)

logger = logging.getLogger(__name__)


def _fields(revision: Revision, review_state: ReviewState) -> dict[str, Any]:
    return {
        "id": revision.id,
        "model_id": revision.model_id,
        "parent": revision.parent_id,
        "branch": revision.branch,
        "author": revision.author.name if revision.author else None,
        "message": revision.message,
        "created_at": revision.created_at,
        "content_hash": revision.content_hash,
        "ok": revision.ok,
        "review_state": review_state,
    }


def _check(revision: Revision) -> CheckResult | None:
    if revision.check_result is None:
        return None
    try:
        return CheckResult.model_validate(revision.check_result)
    except ValidationError:
        # Stored by a checker whose answer had another shape; `ok` on the revision still tells.
        logger.warning("revision %s: stored check result does not fit CheckResult", revision.id)
        return None


def revision_summaries(session: Session, revisions: list[Revision]) -> list[RevisionSummary]:
    states = review_states(session, [r.id for r in revisions])
    return [RevisionSummary(**_fields(r, states.get(r.id, "open"))) for r in revisions]


def revision_public(session: Session, revision: Revision) -> RevisionPublic:
    state = review_states(session, [revision.id]).get(revision.id, "open")
    return RevisionPublic(**_fields(revision, state), document=revision.document, check=_check(revision))


def model_detail(session: Session, model: Model, head: Revision, role: Role | None) -> ModelDetail:
    branches: list[Branch] = model.branches
    state = review_states(session, [head.id]).get(head.id, "open")
    return ModelDetail(
        id=model.id,
        name=model.name,
        head=head.id,
        default_branch=model.default_branch,
        visibility=model.visibility,
        role=role,
        created_at=model.created_at,
        branches=[
            BranchPublic(name=b.name, head=b.head_revision_id, created_at=b.created_at) for b in branches
        ],
        revision=RevisionSummary(**_fields(head, state)),
        document=head.document,
        check=_check(head),
    )


def comment_public(comment: Comment) -> CommentPublic:
    return CommentPublic(
        id=comment.id,
        revision_id=comment.revision_id,
        author=comment.author.name if comment.author else None,
        body=comment.body,
        processor=comment.processor,
        state=comment.state,
        line=comment.line,
        created_at=comment.created_at,
    )
