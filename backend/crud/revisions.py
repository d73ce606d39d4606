"""Revisions and branch heads.

A save never overwrites: it inserts a new revision whose parent is the draft's base, then moves the
branch head from the base to it with one conditional UPDATE (compare-and-set). If another save moved
the head first, the UPDATE matches no row, the insert is rolled back and the caller answers 409.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, cast

from sqlalchemy import CursorResult, func, select, update
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from backend.documents import content_hash
from backend.models import Branch, Model, Review, ReviewState, Revision, User


@dataclass
class Saved:
    revision: Revision


@dataclass
class Stale:
    """The branch head is not the draft's base any more."""

    branch: str
    head: Revision


def new_revision(
    model_id: int,
    document: dict[str, Any],
    *,
    parent_id: int | None,
    branch: str,
    author: User | None,
    message: str,
    check: dict[str, Any] | None,
) -> Revision:
    return Revision(
        model_id=model_id,
        parent_id=parent_id,
        branch=branch,
        author_id=author.id if author else None,
        message=message,
        document=document,
        content_hash=content_hash(document),
        ok=check["ok"] if check is not None else None,
        check_result=check,
    )


def get_branch(session: Session, model_id: int, name: str) -> Branch | None:
    return session.scalar(select(Branch).where(Branch.model_id == model_id, Branch.name == name))


def head_of(session: Session, model: Model, branch: str | None = None) -> Revision | None:
    row = get_branch(session, model.id, branch or model.default_branch)
    return session.get(Revision, row.head_revision_id) if row else None


def default_head(session: Session, model: Model) -> Revision:
    """The head of the model's default branch, which every model has: it is created with the model,
    branches are never deleted, and only an existing branch becomes the default."""
    head = head_of(session, model)
    assert head is not None
    return head


def save(
    session: Session,
    model: Model,
    *,
    base: Revision,
    document: dict[str, Any],
    message: str,
    branch: str | None,
    author: User | None,
    check: dict[str, Any] | None,
) -> Saved | Stale:
    """Store `document` as a child of `base` on `branch` (default branch if None), atomically."""
    name = branch or model.default_branch
    model_id = model.id
    revision = new_revision(
        model_id, document, parent_id=base.id, branch=name, author=author, message=message, check=check
    )
    session.add(revision)
    session.flush()
    existing = get_branch(session, model_id, name)
    if existing is None:
        # A new branch: its first head is this revision. Two saves creating the same branch at once
        # collide on the unique (model_id, name) constraint; the loser gets the winner's head.
        try:
            with session.begin_nested():
                session.add(Branch(model_id=model_id, name=name, head_revision_id=revision.id))
        except IntegrityError:
            session.rollback()
            return _stale(session, model_id, name)
    else:
        moved = session.execute(
            update(Branch)
            .where(Branch.id == existing.id, Branch.head_revision_id == base.id)
            .values(head_revision_id=revision.id)
            .execution_options(synchronize_session=False)
        )
        # Session.execute is typed as returning Result; an UPDATE gives a CursorResult, which counts rows.
        if cast(CursorResult[Any], moved).rowcount != 1:
            session.rollback()
            return _stale(session, model_id, name)
    session.commit()
    return Saved(revision)


def _stale(session: Session, model_id: int, name: str) -> Stale:
    branch = get_branch(session, model_id, name)
    assert branch is not None  # branches are never deleted
    return Stale(branch=name, head=session.get_one(Revision, branch.head_revision_id))


def list_revisions(
    session: Session, model_id: int, *, branch: str | None, limit: int, offset: int
) -> list[Revision]:
    query = select(Revision).where(Revision.model_id == model_id)
    if branch is not None:
        query = query.where(Revision.branch == branch)
    return list(session.scalars(query.order_by(Revision.id.desc()).limit(limit).offset(offset)))


def get_revision(session: Session, model_id: int, revision_id: int) -> Revision | None:
    revision = session.get(Revision, revision_id)
    return revision if revision is not None and revision.model_id == model_id else None


def review_states(session: Session, revision_ids: list[int]) -> dict[int, ReviewState]:
    """The newest review verdict of each revision (missing ones are `open`)."""
    if not revision_ids:
        return {}
    newest = (
        select(func.max(Review.id))
        .where(Review.revision_id.in_(revision_ids))
        .group_by(Review.revision_id)
        .scalar_subquery()
    )
    rows = session.execute(select(Review.revision_id, Review.state).where(Review.id.in_(newest)))
    return {revision_id: state for revision_id, state in rows}
