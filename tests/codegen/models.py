"""Small model documents for the checker tests: one valid model, and ways to break it."""

import copy
from pathlib import Path

import yaml

from codegen.check import check_document

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def base() -> dict:
    """A valid model of every processor kind: filter -> higher level -> activation -> target."""
    return copy.deepcopy(
        {
            "dd": 1,
            "name": "m",
            "platform": "gmd-robot",
            "parameters": {"G": 0.1, "N": 3},
            "states": [
                {"name": "s", "class": "sensor_var"},
                {"name": "f", "class": "activation"},
                {"name": "a", "class": "activation"},
                {"name": "t", "class": "target", "actuator": "u"},
            ],
            "processors": [
                {
                    "name": "filt",
                    "kind": "sensor_filter",
                    "reads": ["ball_dist"],
                    "writes": ["s"],
                    "code": "s = ball_dist;",
                },
                {
                    "name": "top",
                    "kind": "higher_activation",
                    "level": 1,
                    "reads": ["s"],
                    "writes": ["f"],
                    "code": "f = s > 1.0 ? 1.0 : 0.0;",
                },
                {
                    "name": "act",
                    "kind": "elementary_activation",
                    "behavior": "b",
                    "reads": ["f"],
                    "writes": ["a"],
                    "code": "a' = (-a + f) / G;",
                },
                {
                    "name": "tgt",
                    "kind": "elementary_target",
                    "behavior": "b",
                    "reads": ["s"],
                    "writes": ["t"],
                    "code": "t = s;",
                },
            ],
        }
    )


def processor(doc: dict, name: str) -> dict:
    return next(p for p in doc["processors"] if p["name"] == name)


def state(doc: dict, name: str) -> dict:
    return next(s for s in doc["states"] if s["name"] == name)


def with_code(name: str, code: str, reads=None, writes=None):
    """A mutation that replaces one processor's code (and optionally its reads/writes)."""

    def mutate(doc):
        p = processor(doc, name)
        p["code"] = code
        if reads is not None:
            p["reads"] = reads
        if writes is not None:
            p["writes"] = writes

    return mutate


def add_filter(name: str, reads: list, writes: list, code: str, state_names=()):
    def mutate(doc):
        for s in state_names:
            doc["states"].append({"name": s, "class": "sensor_var"})
        doc["processors"].append(
            {"name": name, "kind": "sensor_filter", "reads": reads, "writes": writes, "code": code}
        )

    return mutate


def example(name: str) -> dict:
    """The document of a shipped example model (examples/NAME.yaml)."""
    return yaml.safe_load((EXAMPLES / f"{name}.yaml").read_text())


def checked(doc: dict):
    """The checked program (IR) of a document that must pass the checker, next to the examples."""
    result = check_document(doc, base_dir=EXAMPLES)
    assert result.ok, [str(d) for d in result.diagnostics]
    return result.program


def example_program(name: str):
    """The checked program of a shipped example model."""
    return checked(example(name))
