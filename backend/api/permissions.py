"""Who may do what on a model. Roles are per model; administrators may do everything.

Editors change the model; reviewers judge it: an editor cannot approve a revision (the author of a
change should not be its only reviewer), a reviewer cannot save one. Owners do both and manage
members. Anything a user may not even read answers 404, so that ids do not leak which models exist.
"""

from __future__ import annotations

from typing import Literal

from fastapi import HTTPException, status
from sqlalchemy import select
from sqlalchemy.orm import Session

from backend.models import Membership, Model, Role, User

Capability = Literal["read", "comment", "review", "write", "manage"]

CAPABILITIES: dict[Capability, frozenset[Role]] = {
    "read": frozenset({"owner", "editor", "reviewer", "viewer"}),
    "comment": frozenset({"owner", "editor", "reviewer"}),
    "review": frozenset({"owner", "reviewer"}),
    "write": frozenset({"owner", "editor"}),
    "manage": frozenset({"owner"}),
}


def role_of(session: Session, user: User | None, model: Model) -> Role | None:
    if user is None:
        return None
    return session.scalar(
        select(Membership.role).where(Membership.model_id == model.id, Membership.user_id == user.id)
    )


def can(
    user: User | None, role: Role | None, model: Model, capability: Capability, anonymous_read: bool
) -> bool:
    if user is not None and user.is_admin:
        return True
    if role in CAPABILITIES[capability]:
        return True
    if capability != "read":
        return False
    # Where anyone may read, a signed-in user may too (never less than a visitor).
    return anonymous_read or (user is not None and model.visibility == "users")


def authorize(
    session: Session, user: User | None, model_id: int, capability: Capability, *, anonymous_read: bool
) -> tuple[Model, Role | None]:
    """The model and the user's role on it, if the user has `capability`; else 404 or 403."""
    model = session.get(Model, model_id)
    if model is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no model {model_id}")
    role = role_of(session, user, model)
    if not can(user, role, model, "read", anonymous_read):
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no model {model_id}")
    if not can(user, role, model, capability, anonymous_read):
        if user is None:
            raise HTTPException(status.HTTP_401_UNAUTHORIZED, "sign in to change this model")
        raise HTTPException(
            status.HTTP_403_FORBIDDEN,
            f"your role ({role or 'none'}) may not {capability} on this model; "
            f"that takes one of: {', '.join(sorted(CAPABILITIES[capability]))}",
        )
    return model, role
