"""Live validation: the checker on an unsaved document."""

from __future__ import annotations

from fastapi import APIRouter

from backend.api.deps import Reader, SettingsDep
from backend.checking import check
from backend.documents import canonical_json, enforce_limits
from backend.schemas import CheckResult, ValidateRequest

router = APIRouter(tags=["validate"])


@router.post(
    "/validate",
    summary="Check a model document",
    response_model=CheckResult,
    responses={
        413: {"description": "A limit (body size, processors, code length) was exceeded."},
    },
)
def validate(body: ValidateRequest, _user: Reader, settings: SettingsDep) -> CheckResult:
    """The checker's answer for `document`, the same as `dd-designer check --json` prints.
    Errors in the document are diagnostics in a 200 answer, not an HTTP error."""
    enforce_limits(body.document, settings.limits)
    canonical_json(body.document)  # refuses NaN/Infinity, which no JSON answer could echo
    return CheckResult.model_validate(check(body.document))
