"""Reading a model file for a command, with the load problems reported as diagnostics."""

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from codegen.check import CheckResult, check_document
from codegen.model.loading import LoadError, read_structured


@dataclass
class ModelFile:
    path: Path
    data: Any
    problems: CheckResult | None  # set when the file could not be read as structured data


def read_model(name: str) -> ModelFile:
    path = Path(name)
    try:
        return ModelFile(path, read_structured(path), None)
    except LoadError as exc:
        return ModelFile(path, None, CheckResult(exc.diagnostics))


def result_for(model: ModelFile) -> CheckResult:
    if model.problems is not None:
        return model.problems
    return check_document(model.data, source=str(model.path), base_dir=model.path.resolve().parent)
