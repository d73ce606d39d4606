"""Synthetic, valid model documents of any size, for benchmarks and stress tests.

`synthetic_model(1000)` gives a document of about 1,000 processors in a realistic mix: sensor
filters in a dependency chain (30 %), higher-level behaviors on three levels with finite state
machines (10 %), and elementary behaviors (activation and target dynamics, 60 %), with arrays,
for loops, ifs and derivatives, on the gmd-robot platform.
"""

from __future__ import annotations

import random
from typing import Any

Json = dict[str, Any]  # a part of a model document, as read from YAML

_ACTUATORS = ("u", "w", "kick")
_FLOAT_SENSORS = ("ball_angle", "ball_dist", "goal_opp_angle", "odo_x", "odo_y", "odo_phi")


def _filter(i: int, rng: random.Random, earlier: list[str]) -> tuple[Json, list[Json]]:
    """Sensor filter i: writes sv{i} (float) and, every third one, an array sva{i}."""
    sensor = rng.choice(_FLOAT_SENSORS)
    prev = rng.sample(earlier, min(len(earlier), 2))
    reads = ["ir", sensor, *prev]
    terms = " + ".join(f"0.5 * {p}" for p in prev) or "0.0"
    code = [
        "float acc = 0.0;",
        "for (int k = 0; k < 8; k++) {",
        f"  if (ir[k] < {rng.uniform(0.2, 1.0):.3f}) {{ acc += ir[k] * {rng.uniform(0.1, 2):.3f}; }}",
        "}",
        f"sv{i} = acc + {terms} + sin({sensor}) * {rng.uniform(0.1, 3):.3f};",
    ]
    states = [{"name": f"sv{i}", "class": "sensor_var", "unit": "m"}]
    writes = [f"sv{i}"]
    if i % 3 == 0:
        code += [
            "for (int k = 0; k < 4; k++) {",
            f"  sva{i}[k] = clamp(ir[k] - ir[k + 4], -1.0, 1.0) * float(k);",
            "}",
        ]
        states.append({"name": f"sva{i}", "class": "sensor_var", "type": "float[4]"})
        writes.append(f"sva{i}")
    proc = {
        "name": f"filter{i}",
        "kind": "sensor_filter",
        "reads": reads,
        "writes": writes,
        "code": "\n".join(code) + "\n",
    }
    return proc, states


def _higher(
    h: int, rng: random.Random, sensor_vars: list[str], mine: list[int], levels: list[int]
) -> tuple[Json, list[Json]]:
    """Higher-level behavior h: a finite state machine on two sensor variables that writes its
    activation h{h} and the target activations f{b} of its elementary behaviors `mine`."""
    inputs = rng.sample(sensor_vars, min(2, len(sensor_vars)))
    above = [f"h{g}" for g in range(h) if levels[g] > levels[h]][:2]
    cond = f"{inputs[0]} - {inputs[-1]} > {rng.uniform(-1, 1):.3f}"
    code = [
        "static int mode = 0;",
        f"if (mode == 0) {{ if ({cond}) {{ mode = 1; }} }} else {{ if (!({cond})) {{ mode = 0; }} }}",
        f"h{h}' = (-h{h} + float(mode){''.join(f' + 0.1 * {a}' for a in above)}) / GAMMA;",
    ]
    for k, b in enumerate(mine):
        code.append(f"f{b} = (mode + {k}) % {max(2, len(mine))} == 0 ? 1.0 : 0.0;")
    states = [{"name": f"h{h}", "class": "activation"}]
    states += [{"name": f"f{b}", "class": "activation"} for b in mine]
    proc = {
        "name": f"higher{h}",
        "kind": "higher_activation",
        "level": levels[h],
        "reads": [*inputs, *above],
        "writes": [f"h{h}", *(f"f{b}" for b in mine)],
        "code": "\n".join(code) + "\n",
    }
    return proc, states


def _behavior(b: int, rng: random.Random, sensor_vars: list[str]) -> tuple[list[Json], list[Json]]:
    """Elementary behavior b: its activation dynamics and its target dynamics for one or two
    actuators."""
    beh = f"beh{b}"
    states: list[Json] = [{"name": f"a{b}", "class": "activation", "init": 0.0, "public": b == 0}]
    activation = {
        "name": f"act{b}",
        "kind": "elementary_activation",
        "behavior": beh,
        "reads": [f"f{b}"],
        "writes": [f"a{b}"],
        "code": f"a{b}' = (-a{b} + f{b}) / GAMMA;\n",
    }
    actuators = rng.sample(_ACTUATORS, rng.randint(1, 2))
    inputs = rng.sample(sensor_vars, min(2, len(sensor_vars)))
    code, writes = [], []
    for a in actuators:
        t = f"t{b}_{a}"
        writes.append(t)
        states.append({"name": t, "class": "target", "actuator": a})
        code += [
            f"if ({inputs[0]} > {inputs[-1]}) {{",
            f"  {t} = clamp(K * ({inputs[0]} - {inputs[-1]}), -1.0, 1.0);",
            "} else {",
            f"  {t} = -0.5 * {inputs[-1]};",
            "}",
        ]
    target = {
        "name": f"target{b}",
        "kind": "elementary_target",
        "behavior": beh,
        "reads": list(dict.fromkeys(inputs)),
        "writes": writes,
        "code": "\n".join(code) + "\n",
    }
    return [activation, target], states


def synthetic_model(n_processors: int, seed: int = 0) -> Json:
    """A valid model document with about `n_processors` processors of all four kinds."""
    rng = random.Random(seed)
    n = max(n_processors, 4)
    n_filters = max(1, round(n * 0.3))
    n_higher = max(1, round(n * 0.1))
    n_behaviors = max(1, (n - n_filters - n_higher) // 2)

    states: list[Json] = []
    processors: list[Json] = []
    sensor_vars: list[str] = []
    for i in range(n_filters):
        proc, new = _filter(i, rng, sensor_vars)
        processors.append(proc)
        states += new
        sensor_vars.append(f"sv{i}")

    # Each behavior's target activation f{b} is written by one higher-level processor.
    owners = [b % n_higher for b in range(n_behaviors)]
    levels = [1 + (h % 3) for h in range(n_higher)]
    for h in range(n_higher):
        mine = [b for b in range(n_behaviors) if owners[b] == h]
        proc, new = _higher(h, rng, sensor_vars, mine, levels)
        processors.append(proc)
        states += new

    for b in range(n_behaviors):
        procs, new = _behavior(b, rng, sensor_vars)
        processors += procs
        states += new

    return {
        "dd": 1,
        "name": f"synthetic{n_processors}",
        "doc": f"A synthetic model of about {n_processors} processors (seed {seed}).",
        "platform": "gmd-robot",
        "cycle": 0.02,
        "parameters": {"GAMMA": 0.1, "K": 0.8},
        "states": states,
        "processors": processors,
    }
