"""Behavior models: list, create, import, get, rename or change visibility, export."""

from __future__ import annotations

import json
import re
from typing import Annotated, Any, Literal

import yaml
from fastapi import APIRouter, File, Form, HTTPException, Query, UploadFile, status
from fastapi.responses import Response

from backend import checking
from backend.api.deps import (
    CurrentUser,
    ManagedModel,
    ReadableModel,
    Reader,
    SessionDep,
    SettingsDep,
)
from backend.api.permissions import role_of
from backend.api.wire import model_detail
from backend.crud import models as crud
from backend.crud.revisions import default_head, get_revision, head_of
from backend.documents import DocumentError, enforce_limits, parse_file
from backend.models import User, Visibility
from backend.schemas import (
    Message,
    ModelCreate,
    ModelDetail,
    ModelPublic,
    ModelUpdate,
)

router = APIRouter(prefix="/models", tags=["models"])

NOT_FOUND: dict[int | str, dict[str, Any]] = {
    404: {"model": Message, "description": "No such model, or you may not read it."}
}


def _name_of(name: str | None, document: dict, limits_name: int) -> str:
    if name:
        return name
    candidate = document.get("name")
    if isinstance(candidate, str) and candidate.strip() and len(candidate) <= limits_name:
        return candidate.strip()
    raise DocumentError(["body", "name"], "give a name, or a document with a `name`")


def _create(
    session, settings, user: User, name: str | None, document: dict, message: str, visibility: Visibility
):
    enforce_limits(document, settings.limits)
    model_name = _name_of(name, document, settings.limits.max_name_chars)
    check = checking.check(document)
    model, revision = crud.create_model(
        session,
        name=model_name,
        document=document,
        message=message,
        author=user,
        visibility=visibility,
        check=check,
    )
    return model_detail(session, model, revision, "owner")


@router.get("", summary="List models", response_model=list[ModelPublic])
def list_models(user: Reader, session: SessionDep, settings: SettingsDep) -> list[ModelPublic]:
    """The models you may read, each with the head revision of its default branch."""
    rows = crud.visible_models(session, user, anonymous_read=settings.allow_anonymous_read)
    return [ModelPublic(id=m.id, name=m.name, head=head) for m, head in rows]


@router.post(
    "",
    summary="Create a model",
    response_model=ModelDetail,
    status_code=status.HTTP_201_CREATED,
    responses={413: {"description": "A limit (processors, code length) was exceeded."}},
)
def create_model(
    body: ModelCreate, user: CurrentUser, session: SessionDep, settings: SettingsDep
) -> ModelDetail:
    """A new model with `document` as its first revision; you become its owner. Checked, stored either way."""
    return _create(session, settings, user, body.name, body.document, body.message, body.visibility)


@router.post(
    "/import",
    summary="Import a model file",
    response_model=ModelDetail,
    status_code=status.HTTP_201_CREATED,
    responses={413: {"description": "The file exceeds a limit."}},
)
def import_model(
    file: Annotated[UploadFile, File(description="A model document, YAML (.yaml/.yml) or JSON (.json).")],
    user: CurrentUser,
    session: SessionDep,
    settings: SettingsDep,
    name: Annotated[str | None, Form(max_length=200)] = None,
    visibility: Annotated[Visibility, Form()] = "private",
) -> ModelDetail:
    """Create a model from an uploaded YAML or JSON file (the same document `dd-designer check` reads)."""
    filename = file.filename or "upload"
    document = parse_file(filename, file.file.read(), settings.limits)
    name = name.strip() if name and name.strip() else None
    return _create(session, settings, user, name, document, f"Imported from {filename}", visibility)


@router.get(
    "/{model_id}",
    summary="Get a model and its head revision",
    response_model=ModelDetail,
    responses=NOT_FOUND,
)
def read_model(model_id: int, model: ReadableModel, user: Reader, session: SessionDep) -> ModelDetail:
    """The model with the head revision of its default branch, including its `document`."""
    return model_detail(session, model, default_head(session, model), role_of(session, user, model))


@router.patch(
    "/{model_id}",
    summary="Rename a model or change its visibility",
    response_model=ModelDetail,
    responses={**NOT_FOUND, 403: {"model": Message}, 422: {"description": "No such branch."}},
)
def update_model(
    model_id: int, model: ManagedModel, body: ModelUpdate, user: CurrentUser, session: SessionDep
) -> ModelDetail:
    role = role_of(session, user, model)
    if body.default_branch is not None:
        if head_of(session, model, body.default_branch) is None:
            raise DocumentError(["body", "default_branch"], f"no branch {body.default_branch!r}")
        model.default_branch = body.default_branch
    if body.name is not None:
        model.name = body.name
    if body.visibility is not None:
        model.visibility = body.visibility
    session.commit()
    return model_detail(session, model, default_head(session, model), role)


def _download_name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("._") or "model"


@router.get(
    "/{model_id}/export",
    summary="Download a model document",
    response_class=Response,
    responses={
        200: {
            "description": "The document as a file (Content-Disposition: attachment).",
            "content": {"application/yaml": {}, "application/json": {}},
        },
        **NOT_FOUND,
    },
)
def export_model(
    model_id: int,
    model: ReadableModel,
    session: SessionDep,
    format: Annotated[Literal["yaml", "json"], Query(description="File format.")] = "yaml",
    revision: Annotated[int | None, Query(description="A revision id (default: the head).")] = None,
) -> Response:
    rev = head_of(session, model) if revision is None else get_revision(session, model.id, revision)
    if rev is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no revision {revision} of model {model_id}")
    if format == "json":
        body = json.dumps(rev.document, indent=2, ensure_ascii=False) + "\n"
        media_type = "application/json"
    else:
        body = yaml.safe_dump(rev.document, sort_keys=False, allow_unicode=True)
        media_type = "application/yaml"
    filename = f"{_download_name(model.name)}.{format}"
    return Response(
        body.encode("utf-8"),
        media_type=media_type,
        headers={"Content-Disposition": f'attachment; filename="{filename}"', "X-Revision": str(rev.id)},
    )
