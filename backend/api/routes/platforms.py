"""Robot platforms: the sensors, actuators and extension functions a model may use."""

from __future__ import annotations

from fastapi import APIRouter, HTTPException, status
from sqlalchemy import select

from backend.api.deps import Reader, SessionDep
from backend.models import Platform
from backend.schemas import Message, PlatformPublic, PlatformSummary

router = APIRouter(prefix="/platforms", tags=["platforms"])


@router.get("", summary="List platforms", response_model=list[PlatformSummary])
def list_platforms(_user: Reader, session: SessionDep) -> list[PlatformSummary]:
    return [
        PlatformSummary.model_validate(p) for p in session.scalars(select(Platform).order_by(Platform.name))
    ]


@router.get(
    "/{name}",
    summary="Get a platform document",
    response_model=PlatformPublic,
    responses={404: {"model": Message}},
)
def read_platform(name: str, _user: Reader, session: SessionDep) -> PlatformPublic:
    platform = session.scalar(select(Platform).where(Platform.name == name))
    if platform is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no platform {name!r}")
    return PlatformPublic.model_validate(platform)
