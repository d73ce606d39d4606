"""`dd-designer verify` (its JSON contract and exit codes) and `dd-designer bench codegen`."""

from __future__ import annotations

import json
from pathlib import Path

from backend.cli import main

REPO = Path(__file__).resolve().parents[3]
GOALKEEPER = str(REPO / "examples" / "goalkeeper.yaml")


def test_verify_json_contract(capsys):
    assert main(["verify", GOALKEEPER, "--cycles", "200", "--seed", "5", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"cycles", "states", "mismatches", "first_mismatch"}
    assert out["cycles"] == 200 and out["states"] == 44 and out["mismatches"] == 0
    assert out["first_mismatch"] is None


def test_verify_reports_a_mismatch_and_exits_1(capsys, monkeypatch):
    import codegen.targets.cpp.controller as cc

    real = cc.load_cpp_controller

    def skewed(program):
        cls = real(program)

        class Skewed(cls):
            def __init__(self, params=None):
                super().__init__({**(params or {}), "H": 2.5})

        return Skewed

    monkeypatch.setattr(cc, "load_cpp_controller", skewed)
    assert main(["verify", GOALKEEPER, "--cycles", "100", "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    first = out["first_mismatch"]
    assert out["mismatches"] > 0 and set(first) == {"cycle", "state", "python", "cpp"}
    assert first["cycle"] >= 1 and first["python"] != first["cpp"]


def test_verify_of_a_broken_or_missing_model(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("dd: 1\nname: x\nplatform: gmd-robot\nprocessors: [{name: p, kind: nope}]\n")
    assert main(["verify", str(bad)]) == 1
    assert main(["verify", str(tmp_path / "missing.yaml")]) == 2
    assert "not verified" in capsys.readouterr().err


def test_bench_codegen_json(capsys):
    assert main(["bench", "codegen", "--cycles", "2000", "--synthetic", "40", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"python", "cpp"} <= set(out["generation_ms"]["goalkeeper"])
    assert "synthetic40" in out["generation_ms"]
    assert out["cycle"]["python_us"] > 0 and out["cycle"]["cpp_us"] > 0 and out["cycle"]["ratio"] > 1
    assert out["compile_s"]["library"] > 0
