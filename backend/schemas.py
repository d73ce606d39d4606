"""Pydantic models for the wire (the OpenAPI schema the browser client is generated from).

Families follow the FastAPI template: `XCreate` is what a client sends, `XPublic` what it gets back.
A model document itself is an open JSON object (`Document`): its shape is the model format of
codegen, and the checker, not the wire layer, reports what is wrong with it.
"""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, StringConstraints

from backend.models import ReviewState, Role, Visibility

Document = Annotated[
    dict[str, Any],
    Field(description="A behavior model document (the YAML model format as JSON), see codegen."),
]


def _printable(value: str) -> str:
    # NUL cannot be stored in PostgreSQL text columns; other control characters make no sense here.
    if any(ord(ch) < 32 and ch not in "\t\n\r" for ch in value):
        raise ValueError("control characters are not allowed")
    return value


Text = Annotated[str, AfterValidator(_printable)]
Name = Annotated[
    str, StringConstraints(min_length=1, max_length=200, strip_whitespace=True), AfterValidator(_printable)
]
UserName = Annotated[str, StringConstraints(pattern=r"^[A-Za-z0-9_.-]{1,64}$")]
BranchName = Annotated[str, StringConstraints(pattern=r"^[A-Za-z0-9_./-]{1,100}$")]
Password = Annotated[str, StringConstraints(min_length=8, max_length=1024)]


class Public(BaseModel):
    model_config = ConfigDict(from_attributes=True)


class Message(BaseModel):
    detail: str


# --- the checker ---------------------------------------------------------------------------------


class Diagnostic(BaseModel):
    severity: Literal["error", "warning", "info"]
    code: str
    message: str
    processor: str | None = None
    state: str | None = None
    line: int | None = None
    column: int | None = None


class ScheduleEntry(BaseModel):
    processor: str
    kind: str
    level: int | None = None


class CheckResult(BaseModel):
    """The answer of `dd-designer check --json`."""

    ok: bool
    diagnostics: list[Diagnostic]
    schedule: list[ScheduleEntry]


class ValidateRequest(BaseModel):
    document: Document


# --- users, sessions, tokens ---------------------------------------------------------------------


class LoginRequest(BaseModel):
    username: Annotated[str, StringConstraints(max_length=200)]
    password: Annotated[str, StringConstraints(max_length=1024)]


class UserCreate(BaseModel):
    name: UserName
    password: Password
    is_admin: bool = False


class PasswordChange(BaseModel):
    current: Annotated[str, StringConstraints(max_length=1024)]
    new: Password


class UserPublic(Public):
    id: int
    name: str
    is_admin: bool
    created_at: datetime


class TokenCreate(BaseModel):
    name: Name


class TokenPublic(Public):
    id: int
    name: str
    created_at: datetime


class TokenCreated(TokenPublic):
    token: str = Field(
        description="The secret, shown only in this answer; send it as `Authorization: Bearer ...`."
    )


# --- models, branches, revisions -----------------------------------------------------------------


class ModelCreate(BaseModel):
    name: Name | None = Field(None, description="Defaults to the document's `name`.")
    document: Document
    message: Annotated[Text, StringConstraints(max_length=10_000)] = ""
    visibility: Visibility = "private"


class ModelUpdate(BaseModel):
    name: Name | None = None
    visibility: Visibility | None = None
    default_branch: BranchName | None = None


class ModelPublic(BaseModel):
    """One entry of `GET /api/models`: `head` is the head revision of the default branch."""

    id: int
    name: str
    head: int | None


class BranchPublic(BaseModel):
    name: str
    head: int
    created_at: datetime


class RevisionSummary(BaseModel):
    id: int
    model_id: int
    parent: int | None
    branch: str
    author: str | None
    message: str
    created_at: datetime
    content_hash: str = Field(description="sha256 of the canonical JSON of the document.")
    ok: bool | None = Field(description="The checker's verdict at save time; null if it did not run.")
    review_state: ReviewState


class RevisionPublic(RevisionSummary):
    document: Document
    check: CheckResult | None


class ModelDetail(BaseModel):
    """A model with its head revision (of the default branch) and that revision's document."""

    id: int
    name: str
    head: int | None
    default_branch: str
    visibility: Visibility
    role: Role | None = Field(
        description="Your role on this model (null for admins without one, or anonymous)."
    )
    created_at: datetime
    branches: list[BranchPublic]
    revision: RevisionSummary
    document: Document
    check: CheckResult | None


class RevisionCreate(BaseModel):
    base: int = Field(description="The revision this draft was based on (the head when editing started).")
    document: Document
    message: Annotated[Text, StringConstraints(max_length=10_000)] = ""
    branch: BranchName | None = Field(
        None,
        description="Branch to save on (default: the model's default branch). A branch that does not exist "
        "yet is created with this revision as its head, so a draft that met a 409 can be kept.",
    )


class Conflict(BaseModel):
    """409: the branch head moved since `base`; nothing was stored. `head` is the current head."""

    detail: str
    branch: str
    head: RevisionPublic


# --- review --------------------------------------------------------------------------------------


class FieldChange(BaseModel):
    field: str
    old: Any = None
    new: Any = None


class ProcessorChange(BaseModel):
    name: str
    changes: list[FieldChange] = Field(description="Changed fields other than `code`.")
    code_diff: str | None = Field(description="Unified diff of the `code` text, if it changed.")


class ItemChange(BaseModel):
    name: str
    changes: list[FieldChange]


class ProcessorsDiff(BaseModel):
    added: list[str]
    removed: list[str]
    changed: list[ProcessorChange]


class StatesDiff(BaseModel):
    added: list[str]
    removed: list[str]
    changed: list[ItemChange]


class ParametersDiff(BaseModel):
    added: dict[str, Any]
    removed: dict[str, Any]
    changed: list[FieldChange]


class Diff(BaseModel):
    """Structural difference between two revisions: what changed from `base` to `head`."""

    base: int
    head: int
    identical: bool
    layout_only: bool = Field(description="True if only editor positions (`layout`) changed.")
    layout_changed: bool
    processors: ProcessorsDiff
    states: StatesDiff
    parameters: ParametersDiff
    other: list[FieldChange] = Field(
        description="Other top-level fields (name, platform, cycle, ...), and a section whose shape changed."
    )


class CommentCreate(BaseModel):
    body: Annotated[Text, StringConstraints(min_length=1, max_length=20_000)]
    processor: Name | None = None
    state: Name | None = None
    line: Annotated[int, Field(ge=1, le=1_000_000)] | None = Field(
        None, description="A code line (1-based) of `processor`'s code."
    )


class CommentPublic(Public):
    id: int
    revision_id: int
    author: str | None
    body: str
    processor: str | None
    state: str | None
    line: int | None
    created_at: datetime


class ReviewSet(BaseModel):
    state: ReviewState
    comment: Annotated[Text, StringConstraints(max_length=20_000)] = ""


class ReviewPublic(BaseModel):
    state: ReviewState
    reviewer: str | None
    comment: str
    created_at: datetime


class ReviewStatus(BaseModel):
    revision_id: int
    state: ReviewState = Field(description="The newest verdict, `open` when there is none.")
    history: list[ReviewPublic]


class MemberSet(BaseModel):
    role: Role


class MemberPublic(BaseModel):
    user: str
    role: Role


# --- platforms -----------------------------------------------------------------------------------


class PlatformSummary(Public):
    id: int
    name: str
    content_hash: str


class PlatformPublic(PlatformSummary):
    source: str | None
    document: dict[str, Any]
