"""The architecture template: which processor kind may read and write which class of state.

Dual Dynamics (paper 3.1, 3.2) as data, kept in one place so that another architecture is another
table. `phase` orders the static schedule: sensor filters, higher levels (highest first),
elementary activation dynamics, elementary target dynamics, then the actuator superposition.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from codegen.model.document import ProcessorKind, StateClass


class Access(StrEnum):
    OK = "ok"
    WARN = "warn"
    FORBIDDEN = "forbidden"


@dataclass(frozen=True)
class KindRule:
    kind: ProcessorKind
    title: str
    phase: int
    reads: dict[StateClass, Access]
    writes: frozenset[StateClass]
    behavior: bool  # belongs to an elementary behavior (shares `behavior` with its partner)
    levelled: bool  # has a level >= 1
    # Why a WARN read is worth a look, keyed by the state class.
    read_notes: dict[StateClass, str]


S = StateClass
_ALL_OK = {S.SENSOR: Access.OK, S.SENSOR_VAR: Access.OK, S.ACTIVATION: Access.OK, S.ACTUATOR: Access.OK}

ARCHITECTURE: dict[ProcessorKind, KindRule] = {
    rule.kind: rule
    for rule in (
        KindRule(
            ProcessorKind.SENSOR_FILTER,
            "sensor filter",
            phase=0,
            reads={**_ALL_OK, S.ACTIVATION: Access.WARN, S.TARGET: Access.FORBIDDEN},
            writes=frozenset({S.SENSOR_VAR}),
            behavior=False,
            levelled=False,
            read_notes={
                S.ACTIVATION: "sensor filters pre-process signals and usually do not read activations (paper 3.1)"
            },
        ),
        KindRule(
            ProcessorKind.HIGHER_ACTIVATION,
            "higher-level behavior",
            phase=1,
            reads={**_ALL_OK, S.TARGET: Access.FORBIDDEN},
            writes=frozenset({S.ACTIVATION}),
            behavior=False,
            levelled=True,
            read_notes={},
        ),
        KindRule(
            ProcessorKind.ELEMENTARY_ACTIVATION,
            "elementary activation dynamics",
            phase=2,
            reads={**_ALL_OK, S.TARGET: Access.WARN},
            writes=frozenset({S.ACTIVATION}),
            behavior=True,
            levelled=False,
            read_notes={
                S.TARGET: "targets are computed after all activations: this reads the previous cycle's value"
            },
        ),
        KindRule(
            ProcessorKind.ELEMENTARY_TARGET,
            "elementary target dynamics",
            phase=3,
            reads={**_ALL_OK, S.TARGET: Access.OK},
            writes=frozenset({S.TARGET}),
            behavior=True,
            levelled=False,
            read_notes={},
        ),
    )
}

SUPERPOSITION_PHASE = 4


def phase_key(kind: ProcessorKind, level: int) -> tuple[int, int]:
    """Sort key of the static schedule: the phase, and within higher levels the highest first."""
    return (ARCHITECTURE[kind].phase, -level)
