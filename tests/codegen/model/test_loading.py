"""Loading files: malformed YAML/JSON, missing files and platform problems get messages naming the place."""

import json

import yaml

from backend.cli.modelfile import read_model, result_for
from codegen.check import check_document
from codegen.model.loading import LoadError, read_structured
from codegen.model.platform import PLATFORM_DIR, load_platform_file
from tests.codegen.models import base


def load_problems(path):
    return [d.message for d in result_for(read_model(str(path))).diagnostics]


def test_yaml_syntax_error_names_file_line_and_column(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("dd: 1\nname: [unclosed\n")
    (message,) = load_problems(f)
    assert str(f) in message and "line" in message and "column" in message


def test_json_syntax_error_names_line(tmp_path):
    f = tmp_path / "bad.json"
    f.write_text('{"dd": 1,\n "name": }')
    (message,) = load_problems(f)
    assert str(f) in message and "line 2" in message


def test_missing_file_and_folder(tmp_path):
    assert "no such file" in load_problems(tmp_path / "nope.yaml")[0]
    assert "folder" in load_problems(tmp_path)[0]


def test_binary_file(tmp_path):
    f = tmp_path / "x.yaml"
    f.write_bytes(b"\xff\xfe\x00garbage")
    assert "UTF-8" in load_problems(f)[0]


def test_json_and_yaml_give_the_same_answer(tmp_path):
    (tmp_path / "m.json").write_text(json.dumps(base()))
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(base()))
    a = result_for(read_model(str(tmp_path / "m.json")))
    b = result_for(read_model(str(tmp_path / "m.yaml")))
    assert a.ok and b.ok and a.to_json() == b.to_json()


def test_inline_platform_and_its_errors():
    platform = yaml.safe_load((PLATFORM_DIR / "gmd-robot.yaml").read_text())
    doc = base()
    doc["platform"] = platform
    assert check_document(doc).ok
    platform["sensors"][0]["type"] = "float[x]"
    result = check_document(doc)
    assert not result.ok
    assert any("sensors[0].type" in d.message for d in result.diagnostics)


def test_platform_file_loads_with_its_wrappers():
    p = load_platform_file(PLATFORM_DIR / "gmd-robot.yaml")
    assert {s.name for s in p.sensors} >= {"ir", "laser", "ball_angle", "odo_x", "bumper"}
    assert [a.name for a in p.actuators] == ["u", "w", "kick"]
    assert p.implementation_path("python").is_file() and p.implementation_path("cpp").is_file()


def test_nested_yaml_bomb_is_refused(tmp_path):
    f = tmp_path / "deep.yaml"
    f.write_text("[" * 100000 + "]" * 100000)
    try:
        read_structured(f)
    except LoadError as exc:
        assert str(f) in str(exc)
    else:  # pragma: no cover - PyYAML parsed it; the checker must still answer
        assert not check_document(read_structured(f)).ok


def test_an_unquoted_yaml_boolean_as_a_name_says_to_quote_it():
    doc = base()
    doc["parameters"] = yaml.safe_load("{ON: true, G: 0.1, N: 3}")
    (d,) = check_document(doc).diagnostics
    assert "parameters, the name True" in d.message and "quote the name" in d.message


def test_an_extension_implementation_name_must_be_an_identifier():
    platform = yaml.safe_load((PLATFORM_DIR / "gmd-robot.yaml").read_text())
    platform["functions"][0]["cpp"] = 'x; system("rm -rf /"); //'
    platform["functions"][1]["python"] = "__import__('os').system"
    doc = base()
    doc["platform"] = platform
    messages = [d.message for d in check_document(doc).diagnostics]
    assert any("functions[0].cpp" in m for m in messages) and any(
        "functions[1].python" in m for m in messages
    )
