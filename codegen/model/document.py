"""The model document: what a user writes (YAML or JSON) and what the service stores, as pydantic models.

A model is a hypergraph of typed data processors connected by classified states (paper 3.1).
Sensors and actuators are not declared here: they come from the platform file.
"""

from __future__ import annotations

import re
from enum import StrEnum
from functools import cached_property
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, field_validator, model_validator

from codegen.lang.types import Type, parse_type
from codegen.model.names import identifier_problem


def _check_name(value: str) -> str:
    problem = identifier_problem(value)
    if problem:
        raise ValueError(problem)
    return value


def _check_type(value: str) -> str:
    parse_type(value)
    return value


def _check_read(value: str) -> str:
    # A processor reads states by name, or a public state of its team mates as `mates.NAME`.
    _check_name(value.removeprefix("mates.") if isinstance(value, str) else value)
    return value


def _check_platform_name(value: str) -> str:
    # A platform name becomes a file name (platforms/NAME.yaml): no separators, no dots at the start.
    if not re.match(r"^[A-Za-z][A-Za-z0-9_-]{0,63}$", value):
        raise ValueError(f"{value[:40]!r} is not a platform name: letters, digits, '_' and '-'")
    return value


Name = Annotated[str, AfterValidator(_check_name)]
PlatformName = Annotated[str, AfterValidator(_check_platform_name)]
TypeSpec = Annotated[str, AfterValidator(_check_type)]
Scalar = bool | int | float
# An initial value: a scalar or a list (Any: the checker matches its elements against the state's type).
Value = Scalar | list[Any]


class StateClass(StrEnum):
    SENSOR = "sensor"  # platform
    SENSOR_VAR = "sensor_var"
    ACTIVATION = "activation"
    TARGET = "target"
    ACTUATOR = "actuator"  # platform; written only by the generated superposition


DECLARABLE_CLASSES = (StateClass.SENSOR_VAR, StateClass.ACTIVATION, StateClass.TARGET)


class ProcessorKind(StrEnum):
    SENSOR_FILTER = "sensor_filter"
    HIGHER_ACTIVATION = "higher_activation"
    ELEMENTARY_ACTIVATION = "elementary_activation"
    ELEMENTARY_TARGET = "elementary_target"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


class StateDecl(_Strict):
    name: Name
    class_: Literal["sensor_var", "activation", "target"] = Field(alias="class")
    type: TypeSpec = "float"
    unit: str | None = Field(default=None, max_length=32)
    range: tuple[float, float] | None = None
    init: Value | None = None
    actuator: Name | None = Field(default=None, description="for a target: the actuator it contributes to")
    public: bool = Field(default=False, description="shared with team mates over the blackboard")
    doc: str | None = Field(default=None, max_length=2000)

    @cached_property
    def state_class(self) -> StateClass:
        return StateClass(self.class_)

    @cached_property
    def value_type(self) -> Type:
        return parse_type(self.type)

    @model_validator(mode="after")
    def _actuator_only_on_targets(self) -> StateDecl:
        if self.actuator is not None and self.class_ != "target":
            raise ValueError(f"only target states are bound to an actuator, {self.name!r} is {self.class_}")
        return self


class ProcessorDecl(_Strict):
    name: Name
    kind: ProcessorKind
    behavior: Name | None = Field(default=None, description="elementary kinds: the behavior they belong to")
    level: int | None = Field(default=None, ge=0, le=100, description="higher_activation: level >= 1")
    reads: list[Annotated[str, AfterValidator(_check_read)]] = []
    writes: list[Name] = []
    code: str = ""
    doc: str | None = Field(default=None, max_length=4000)

    @field_validator("reads", "writes")
    @classmethod
    def _no_duplicates(cls, names: list[str]) -> list[str]:
        seen: set[str] = set()
        for n in names:
            if n in seen:
                raise ValueError(f"{n!r} is listed twice")
            seen.add(n)
        return names

    @property
    def effective_level(self) -> int:
        return self.level if self.kind is ProcessorKind.HIGHER_ACTIVATION and self.level else 0


class ModelDocument(_Strict):
    dd: Literal[1] = Field(description="format version")
    name: Name
    doc: str | None = Field(default=None, max_length=20000)
    # Any: an inline platform is plain data here; the checker validates it as a `Platform`.
    platform: PlatformName | dict[str, Any] = Field(
        description="a platform name (platforms/NAME.yaml) or an inline mapping"
    )
    cycle: float = Field(default=0.02, gt=0.0, le=1.0, description="seconds; the fixed main-loop period")
    team_size: int = Field(
        default=4, ge=1, le=16, description="robots per team: the capacity of mates vectors"
    )
    parameters: dict[Name, Scalar] = {}
    states: list[StateDecl] = []
    processors: list[ProcessorDecl] = []
    layout: dict[str, tuple[float, float]] = Field(default={}, description="editor positions, optional")
