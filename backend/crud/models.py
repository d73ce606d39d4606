"""Behavior models: creation (with the first revision), listing by visibility, members."""

from __future__ import annotations

from typing import Any

from sqlalchemy import or_, select
from sqlalchemy.orm import Session

from backend.crud.revisions import new_revision
from backend.models import Branch, Membership, Model, Revision, User, Visibility


def create_model(
    session: Session,
    *,
    name: str,
    document: dict[str, Any],
    message: str,
    author: User | None,
    visibility: Visibility = "private",
    check: dict[str, Any] | None,
    branch: str = "main",
) -> tuple[Model, Revision]:
    """A new model whose first revision holds `document`; the author becomes its owner."""
    model = Model(
        name=name, default_branch=branch, visibility=visibility, created_by=author.id if author else None
    )
    session.add(model)
    session.flush()
    revision = new_revision(
        model.id, document, parent_id=None, branch=branch, author=author, message=message, check=check
    )
    session.add(revision)
    session.flush()
    session.add(Branch(model_id=model.id, name=branch, head_revision_id=revision.id))
    if author is not None:
        session.add(Membership(model_id=model.id, user_id=author.id, role="owner"))
    session.commit()
    return model, revision


def visible_models(
    session: Session, user: User | None, *, anonymous_read: bool
) -> list[tuple[Model, int | None]]:
    """Models `user` may read, each with the head revision id of its default branch."""
    query = select(Model, Branch.head_revision_id).outerjoin(
        Branch, (Branch.model_id == Model.id) & (Branch.name == Model.default_branch)
    )
    if user is None and not anonymous_read:
        return []
    if user is not None and not user.is_admin and not anonymous_read:
        member = select(Membership.model_id).where(Membership.user_id == user.id)
        query = query.where(or_(Model.visibility == "users", Model.id.in_(member)))
    return [(model, head) for model, head in session.execute(query.order_by(Model.id))]


def members(session: Session, model_id: int) -> list[Membership]:
    return list(
        session.scalars(
            select(Membership).where(Membership.model_id == model_id).order_by(Membership.user_id)
        )
    )


def owners(session: Session, model_id: int) -> list[int]:
    return list(
        session.scalars(
            select(Membership.user_id).where(Membership.model_id == model_id, Membership.role == "owner")
        )
    )
