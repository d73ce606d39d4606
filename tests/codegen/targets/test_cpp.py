"""The C++ target: compiles warning-free, the ctypes wrapper has the Python API, and the robot
program runs: lock step with a (fake) simulator, the monitoring stream, team messages in and out."""

from __future__ import annotations

import importlib.util
import shutil
import socket
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

from codegen import __version__
from codegen.check import check_document
from codegen.targets import cpp, protocol
from codegen.targets.cpp.build import build_library, build_program
from codegen.targets.cpp.controller import load_cpp_controller
from codegen.targets.cpp.verify import Stimulus, same
from codegen.targets.python import load_controller
from tests.codegen.models import base, example_program, processor

REPO = Path(__file__).resolve().parents[3]


def test_files_headers_and_traceability():
    prog = example_program("goalkeeper")
    files = {f.path: f.content for f in cpp.render(prog)}
    expected = {"goalkeeper.hpp", "goalkeeper.cpp", "goalkeeper_capi.cpp", "ddrt.hpp", "platform.hpp"}
    expected |= {"platform_sim.cpp", "main.cpp", "CMakeLists.txt", "platform_ext.hpp"}
    assert set(files) == expected
    for name in files:
        head = "\n".join(files[name].splitlines()[:6])
        assert prog.revision in head and __version__ in head and "goalkeeper" in head
    assert "// --- keep_goal (elementary_target)" in files["goalkeeper.cpp"]
    assert "// line 2" in files["goalkeeper.cpp"]
    assert "std::array<double, 8> read_ir();" in files["platform.hpp"]
    assert "void write_u(double value);" in files["platform.hpp"]
    assert "-ffp-contract=off" in files["CMakeLists.txt"]


def test_library_and_program_compile_with_warnings_as_errors():
    prog = example_program("goalkeeper")
    assert build_library(prog).path.exists()
    assert build_program(prog).path.exists()  # main.cpp, platform_sim.cpp, the model, protocol.hpp


@pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake is not installed")
@pytest.mark.slow
def test_cmake_builds_it(tmp_path):
    prog = example_program("goalkeeper")
    for f in cpp.render(prog) + protocol.render(prog):
        (tmp_path / f.path).write_text(f.content)
    build = tmp_path / "build"
    subprocess.run(
        ["cmake", "-S", str(tmp_path), "-B", str(build)], check=True, capture_output=True, timeout=120
    )
    subprocess.run(["cmake", "--build", str(build), "-j2"], check=True, capture_output=True, timeout=300)
    assert (build / "goalkeeper").exists()


def test_ctypes_wrapper_has_the_python_api():
    prog = example_program("goalkeeper")
    py, cc = load_controller(prog)({"H": 2.5}), load_cpp_controller(prog)({"H": 2.5})
    assert py.MONITOR == cc.MONITOR and py.TRACE_SIZE == cc.TRACE_SIZE
    assert py.params == cc.params
    stim = Stimulus(prog, seed=4, special_rate=0.0)
    for _ in range(50):
        s, m = stim.sensors(), stim.mates()
        assert py.step(s, m) == cc.step(s, m)
    assert py.trace() == cc.trace() and py.public() == cc.public()
    for name in ("ir", "goalie.mode", "corner_ahead", "a_keep", "robot_id"):
        assert py.get(name) == cc.get(name), name
    cc.set("goalie.mode", 2)
    py.set("goalie.mode", 2)
    cc.set_param("K_U", 0.5)
    py.set_param("K_U", 0.5)
    assert py.step({"ball_angle": 0.1}) == cc.step({"ball_angle": 0.1})
    assert py.cycle_count == cc.cycle_count == 51
    cc.reset()
    assert cc.cycle_count == 0 and cc.get("a_keep") == 1.0 and cc.params["K_U"] == 0.5


# --- the robot program ---------------------------------------------------------------------------


def _listener() -> socket.socket:
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(4)
    s.settimeout(10)
    return s


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _flat(v):
    return [x for y in v for x in _flat(y)] if isinstance(v, list) else [float(v)]


class FakeSim:
    """The simulator's side of platform_sim.cpp's line protocol."""

    def __init__(self, program, sim: socket.socket):
        self.program = program
        conn, _ = sim.accept()
        conn.settimeout(10)
        self.conn = conn
        self.io = conn.makefile("rw")
        self.hello = self.io.readline().split()
        self.cycle = 0

    def cycle_once(self, sensors: dict, names) -> list[float]:
        self.cycle += 1
        values = [x for n in names for x in _flat(sensors[n])]
        self.io.write(f"SENSE {self.cycle} " + " ".join(repr(v) for v in values) + "\n")
        self.io.flush()
        reply = self.io.readline().split()
        assert reply[:2] == ["ACT", str(self.cycle)]
        return [float(x) for x in reply[2:]]

    def bye(self):
        self.io.write("BYE\n")
        self.io.flush()

    def close(self):
        self.io.close()
        self.conn.close()


@pytest.mark.slow
def test_robot_program_in_lock_step_with_monitoring():
    prog = example_program("goalkeeper")
    exe = build_program(prog).path
    sim, mon = _listener(), _listener()
    closing = [sim, mon]
    proc = subprocess.Popen(
        [
            str(exe),
            "--sim",
            f"127.0.0.1:{sim.getsockname()[1]}",
            "--monitor",
            f"127.0.0.1:{mon.getsockname()[1]}",
            "--param",
            "K_U=1.25",
        ],
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        fake = FakeSim(prog, sim)
        closing.append(fake)
        assert fake.hello[:3] == ["HELLO", "goalkeeper", prog.revision]
        py = load_controller(prog)({"K_U": 1.25})
        stim = Stimulus(prog, seed=9)  # with special values: they travel as text both ways
        for cycle in range(1, 101):
            s = stim.sensors()
            got = fake.cycle_once(s, py.SENSORS)
            out = py.step(s)
            want = [out[a] for a in py.ACTUATORS]
            assert all(same(a, b) for a, b in zip(got, want, strict=True)), (cycle, got, want)
        fake.bye()
        assert proc.wait(timeout=10) == 0
        assert "100 cycles" in proc.stderr.read()
        monitor, _ = mon.accept()  # it connected during the first cycle
        closing.append(monitor)
        data = b""
        monitor.settimeout(5)
        while chunk := monitor.recv(1 << 20):
            data += chunk
        size = 16 + 8 * py.TRACE_SIZE
        assert len(data) % size == 0 and len(data) >= size
        magic, version, cycle, n = struct.unpack("<4sIII", data[-size:][:16])
        assert (magic, version, cycle, n) == (b"DDMN", 1, 100, py.TRACE_SIZE)
        last = struct.unpack(f"<{n}d", data[-size:][16:])
        assert all(same(a, b) for a, b in zip(last, py.trace(), strict=True))
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stderr.close()
        for c in closing:
            c.close()


def team_model() -> dict:
    doc = base()
    doc["name"] = "teammate"
    doc["states"][2]["public"] = True  # a
    doc["states"][2]["init"] = 1.0  # with f = 1 (ball_dist > 1) a stays exactly 1: u = t
    tgt = processor(doc, "tgt")
    tgt["reads"] = ["s", "mates.a"]
    tgt["code"] = "t = 0.1 * float(count(mates.a)) + 0.01 * sum(mates.a);"
    return doc


def _protocol_module(program, tmp: Path):
    code = next(f.content for f in protocol.render(program) if f.path == "protocol.py")
    path = tmp / "team_protocol.py"
    path.write_text(code)
    spec = importlib.util.spec_from_file_location("team_protocol_test", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_team_messages_out_and_in_and_mates_vanish(tmp_path):
    result = check_document(team_model())
    assert result.ok, [str(d) for d in result.diagnostics]
    prog = result.program
    wire = _protocol_module(prog, tmp_path)
    exe = build_program(prog).path
    sim, mate_in = _listener(), _listener()
    closing = [sim, mate_in]
    listen = _free_port()
    args = ["--sim", f"127.0.0.1:{sim.getsockname()[1]}", "--id", "3", "--listen", str(listen)]
    args += ["--mate", f"127.0.0.1:{mate_in.getsockname()[1]}", "--mate-timeout", "0.3", "--quiet"]
    proc = subprocess.Popen(
        [str(exe), *args],
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        fake = FakeSim(prog, sim)
        closing.append(fake)
        names = [s.name for s in prog.states if str(s.cls) == "sensor"]
        sensors = {n: 0.0 for n in names} | {"ir": [0.5] * 8, "laser": [1.0] * 181, "ball_dist": 2.0}
        assert fake.cycle_once(sensors, names)[0] == 0.0  # nobody there yet
        senders = []
        for robot in (1, 2):
            c = socket.create_connection(("127.0.0.1", listen), timeout=5)
            c.sendall(wire.encode(robot, 7, {"a": 0.5 * robot}))
            senders.append(c)
            closing.append(c)
        time.sleep(0.1)
        assert fake.cycle_once(sensors, names)[0] == 0.1 * 2.0 + 0.01 * (0.0 + 0.5 + 1.0)
        # mates that stop sending vanish after the timeout
        for c in senders:
            c.close()
        time.sleep(0.5)
        assert fake.cycle_once(sensors, names)[0] == 0.0
        fake.bye()
        assert proc.wait(timeout=10) == 0
        # the robot sent its own public state to its mate every cycle once connected
        out, _ = mate_in.accept()
        closing.append(out)
        out.settimeout(5)
        data = b""
        while chunk := out.recv(1 << 16):
            data += chunk
        assert data and len(data) % wire.SIZE == 0
        robot_id, _, values = wire.decode(data[-wire.SIZE :])
        assert robot_id == 3 and values == {"a": 1.0}
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stderr.close()
        for c in closing:
            c.close()


NULL_PLATFORM = """
#include "platform.hpp"
namespace dd_platform_io {
bool open(int, char**) { return true; }
bool paced() { return false; }
bool sense() { return true; }
bool actuate() { return true; }
void close() {}
%s
}
"""


@pytest.mark.slow
def test_fixed_period_loop_sleeps_to_deadlines_and_counts_overruns(tmp_path):
    """With a platform that does not pace the loop, main sleeps to absolute deadlines."""
    from codegen.targets.cpp.build import FLAGS, WARNINGS, run_compiler
    from codegen.targets.cpp.printer import cpp_type

    prog = example_program("goalkeeper")
    for f in cpp.render(prog) + protocol.render(prog):
        (tmp_path / f.path).write_text(f.content)
    reads = "\n".join(
        f"{cpp_type(s.type)} read_{s.name}() {{ return {{}}; }}"
        for s in prog.states
        if str(s.cls) == "sensor"
    )
    writes = "\n".join(f"void write_{a.actuator}(double) {{}}" for a in prog.superposition)
    (tmp_path / "platform_null.cpp").write_text(NULL_PLATFORM % (reads + "\n" + writes))
    run_compiler(
        [*FLAGS, *WARNINGS, "main.cpp", "goalkeeper.cpp", "platform_null.cpp", "-o", "robot"], tmp_path
    )
    start = time.perf_counter()
    done = subprocess.run(
        [str(tmp_path / "robot"), "--cycles", "20", "--period", "0.01"],
        capture_output=True,
        text=True,
        timeout=30,
    )
    elapsed = time.perf_counter() - start
    assert done.returncode == 0 and "20 cycles" in done.stderr
    assert elapsed >= 0.19
    late = subprocess.run(
        [str(tmp_path / "robot"), "--cycles", "2000", "--period", "0.000001", "--quiet"],
        capture_output=True,
        text=True,
        timeout=30,
    )
    overruns = int(late.stderr.split(" overruns")[0].rsplit(" ", 1)[1])
    assert overruns > 0
    bad = subprocess.run(
        [str(tmp_path / "robot"), "--param", "NOPE=1"], capture_output=True, text=True, timeout=30
    )
    assert bad.returncode == 2 and "unknown parameter NOPE" in bad.stderr


def test_c_abi_by_name_and_index():
    import ctypes

    prog = example_program("goalkeeper")
    cls = load_cpp_controller(prog)
    lib = cls._lib
    h = lib.ddc_create()
    try:
        buf = (ctypes.c_double * 8)()
        assert lib.ddc_get_state(h, b"a_keep", buf, 8) == 1 and buf[0] == 1.0
        assert lib.ddc_get_state(h, b"nope", buf, 8) == -1
        buf[0] = 2.0
        assert lib.ddc_set_state(h, b"goalie.mode", buf, 1) == 0
        assert lib.ddc_get(h, lib.ddc_slot(b"goalie.mode"), buf, 8) == 1 and buf[0] == 2.0
        values = (ctypes.c_double * 8)(*[0.5] * 8)
        assert lib.ddc_set_sensor(h, 0, values, 8) == 0  # ir
        assert lib.ddc_set_sensor(h, 0, values, 7) == -1  # wrong size
        assert lib.ddc_set_sensor(h, lib.ddc_sensor_count(), values, 1) == -1  # not a sensor
        assert lib.ddc_get_state(h, b"ir", buf, 8) == 8 and list(buf) == [0.5] * 8
        assert lib.ddc_param(b"GAMMA") >= 0 and lib.ddc_get_param(h, lib.ddc_param(b"GAMMA")) == 0.1
        # the state table is the trace layout: names, offsets and sizes
        table = [
            (lib.ddc_slot_name(i).decode(), lib.ddc_slot_offset(i), lib.ddc_slot_size(i))
            for i in range(lib.ddc_slot_count())
        ]
        assert table == [(t.name, t.offset, t.type.size) for t in prog.trace_layout()]
    finally:
        lib.ddc_destroy(h)
