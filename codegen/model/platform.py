"""The platform file: sensors, actuators and extension functions of a robot (paper 3.4).

Models name a platform (`platform: gmd-robot` -> platforms/gmd-robot.yaml) or carry one inline.
Adding a sensor or a function is adding an entry to that file and a wrapper per target.
"""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from codegen.lang.types import Type, parse_type
from codegen.model.document import Name, PlatformName, TypeSpec

REPOSITORY = Path(__file__).resolve().parents[2]
PLATFORM_DIR = REPOSITORY / "platforms"


# The targets that link a platform's own implementation files.
ImplementationTarget = Literal["python", "cpp"]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class SignalDecl(_Strict):
    """A sensor or an actuator."""

    name: Name
    type: TypeSpec = "float"
    unit: str | None = None
    range: tuple[float, float] | None = None
    doc: str | None = None
    # Any: each sensor's simulator model reads its own parameters (sim/platform.py).
    sim: dict[str, Any] | None = Field(default=None, description="simulator parameters (mounts, noise, ...)")

    @property
    def value_type(self) -> Type:
        return parse_type(self.type)


class FunctionDecl(_Strict):
    name: Name
    params: list[TypeSpec]
    returns: TypeSpec
    doc: str | None = None
    # Implementation names reach generated code: identifiers only (C++: qualified with ::).
    python: str = Field(
        pattern=r"^[A-Za-z_][A-Za-z0-9_]*$",
        description="the implementation's name in the Python wrapper module",
    )
    cpp: str = Field(
        pattern=r"^[A-Za-z_][A-Za-z0-9_]*(::[A-Za-z_][A-Za-z0-9_]*)*$",
        description="the implementation's qualified name in the C++ wrapper header",
    )


class Platform(_Strict):
    dd_platform: Literal[1]
    name: PlatformName
    doc: str | None = None
    body: dict[str, float] = {}
    sensors: list[SignalDecl] = []
    actuators: list[SignalDecl] = []
    functions: list[FunctionDecl] = []
    implementations: dict[ImplementationTarget, str] = {}
    source: Path | None = Field(default=None, exclude=True, description="the file it was read from")

    def implementation_path(self, target: ImplementationTarget) -> Path | None:
        rel = self.implementations.get(target)
        if rel is None or self.source is None:
            return None
        return (self.source.parent / rel).resolve()


def search_path(model_dir: Path | None = None) -> list[Path]:
    """Where `platform: NAME` is looked up: beside the model, DD_PLATFORM_PATH, the shipped folder."""
    dirs: list[Path] = []
    if model_dir is not None:
        dirs += [model_dir / "platforms", model_dir.parent / "platforms"]
    dirs += [Path(p) for p in os.environ.get("DD_PLATFORM_PATH", "").split(os.pathsep) if p]
    dirs.append(PLATFORM_DIR)
    return dirs


def find_platform_file(name: str, model_dir: Path | None = None) -> Path | None:
    for d in search_path(model_dir):
        candidate = d / f"{name}.yaml"
        if candidate.is_file():
            return candidate
    return None


@cache
def _load_platform_file(path: Path, mtime: float) -> Platform:
    from codegen.model.loading import read_structured, validate

    data = read_structured(path)
    platform = validate(Platform, data, str(path))
    return platform.model_copy(update={"source": path})


def load_platform_file(path: Path) -> Platform:
    """Reads and validates a platform file; raises codegen.model.loading.LoadError naming what is wrong."""
    path = path.resolve()
    return _load_platform_file(path, path.stat().st_mtime)
