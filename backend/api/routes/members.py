"""Members of a model and their roles (owner, editor, reviewer, viewer); see api/permissions.py."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, HTTPException, status

from backend.api.deps import ManagedModel, ReadableModel, SessionDep
from backend.crud import models as crud
from backend.crud import users
from backend.models import Membership, Model, Role
from backend.schemas import MemberPublic, MemberSet, Message

router = APIRouter(prefix="/models/{model_id}/members", tags=["models"])

NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": Message, "description": "No such model, or you may not read it."}
}


@router.get(
    "",
    summary="List a model's members",
    response_model=list[MemberPublic],
    responses=NOT_FOUND,
)
def list_members(model_id: int, _model: ReadableModel, session: SessionDep) -> list[MemberPublic]:
    return [MemberPublic(user=m.user.name, role=m.role) for m in crud.members(session, model_id)]


def _guard_last_owner(session, model: Model, member: Membership | None, new_role: Role | None) -> None:
    demoted = member is not None and member.role == "owner" and new_role != "owner"
    if demoted and len(crud.owners(session, model.id)) == 1:
        raise HTTPException(status.HTTP_409_CONFLICT, "a model keeps at least one owner")


@router.put(
    "/{username}",
    summary="Give a user a role on a model",
    response_model=MemberPublic,
    responses={**NOT_FOUND, 403: {"model": Message}, 409: {"model": Message}},
)
def set_member(
    model_id: int, model: ManagedModel, username: str, body: MemberSet, session: SessionDep
) -> MemberPublic:
    target = users.get_by_name(session, username)
    if target is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no user {username!r}")
    member = session.get(Membership, (model.id, target.id))
    _guard_last_owner(session, model, member, body.role)
    if member is None:
        session.add(Membership(model_id=model.id, user_id=target.id, role=body.role))
    else:
        member.role = body.role
    session.commit()
    return MemberPublic(user=target.name, role=body.role)


@router.delete(
    "/{username}",
    summary="Remove a user's role on a model",
    response_model=Message,
    responses={**NOT_FOUND, 403: {"model": Message}, 409: {"model": Message}},
)
def remove_member(model_id: int, model: ManagedModel, username: str, session: SessionDep) -> Message:
    target = users.get_by_name(session, username)
    member = session.get(Membership, (model.id, target.id)) if target else None
    if member is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"{username!r} is not a member")
    _guard_last_owner(session, model, member, None)
    session.delete(member)
    session.commit()
    return Message(detail="removed")
