"""The controller's design directory (`design_cache_dir`): a design solved
in one process is read back, bit-exact, by another, which does not solve it
again; what the directory cannot hold is refused by name."""

import json
import subprocess
import sys

from conftest import CONTROLLER, ROOT, require

HERE = ROOT / "fmu-test"

RUN = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
from conftest import CONTROLLER, Unpacked
u = Unpacked(str(CONTROLLER))
f = u.slave("controller")
f.instantiate()
f.setupExperiment(startTime=0.0)
f.setString([u.vr["design_cache_dir"]], [sys.argv[2]])
f.setReal([u.vr["design_friction"]], [44.0])
f.enterInitializationMode()
t0 = time.perf_counter()
f.exitInitializationMode()
took = time.perf_counter() - t0
legs = [u.vr[f"leg_force[{i}]"] for i in range(1, 7)]
out = []
for k in range(50):
    f.setReal([u.vr["p[3]"]], [0.18 + 1e-4 * k])
    f.doStep(k * 1e-3, 1e-3)
    out += [x.hex() for x in f.getReal(legs)]
print(json.dumps({"source": f.getInteger([u.vr["design_source"]])[0],
                  "solve_time": f.getReal([u.vr["solve_time"]])[0].hex(),
                  "init": took, "forces": out}))
f.terminate(); f.freeInstance(); u.close()
"""


def run(directory):
    done = subprocess.run([sys.executable, "-c", RUN, str(HERE), str(directory)],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_a_design_solved_in_one_process_is_read_back_bit_exact_in_another(tmp_path):
    require(CONTROLLER)
    cache = tmp_path / "designs"
    cache.mkdir()
    first, second = run(cache), run(cache)
    files = list(cache.glob("design-*.json"))
    print(f"first process: solved in {first['init']:.3f} s; second: from the directory in {second['init']:.3f} s")
    assert (first["source"], second["source"]) == (0, 2)
    assert len(files) == 1
    # What it cost when it was solved, and the same commands to the bit.
    assert first["solve_time"] == second["solve_time"]
    assert first["forces"] == second["forces"]
    assert second["init"] < first["init"]
    # A damaged file is replaced by a solve, with a warning, and the result is the same.
    files[0].write_text(files[0].read_text()[:100])
    third = run(cache)
    assert third["source"] == 0 and third["forces"] == first["forces"]
    # One mantissa bit of one gain changed: the file's checksum finds it,
    # the design is solved again (not used with the altered gain).
    design = json.loads(files[0].read_text())
    design["translation"][2]["k"][0] ^= 1
    files[0].write_text(json.dumps(design))
    fourth = run(cache)
    assert fourth["source"] == 0 and fourth["forces"] == first["forces"]
    assert json.loads(files[0].read_text())["translation"][2]["k"][0] == design["translation"][2]["k"][0] ^ 1


def test_a_design_directory_that_cannot_be_one_is_refused_by_name(tmp_path, controller, log):
    # A path under a file: not a directory, and nothing is created.
    blocker = tmp_path / "a file"
    blocker.write_text("not a directory")
    fmu = controller.slave()
    fmu.instantiate(callbacks=log.callbacks)
    fmu.setupExperiment(startTime=0.0)
    fmu.setString([controller.vr["design_cache_dir"]], [str(blocker / "designs")])
    fmu.enterInitializationMode()
    try:
        fmu.exitInitializationMode()
        raise AssertionError("accepted")
    except Exception as e:
        assert "exitInitializationMode" in str(e) or "status 3" in str(e), e
    said = " ".join(m for _, _, m in log.messages)
    assert "parameter 'design_cache_dir':" in said and "is not an existing directory" in said, said
    assert not (blocker / "designs").exists()
    fmu.freeInstance()


SAVE = r"""
import sys
sys.path.insert(0, sys.argv[1])
from conftest import CONTROLLER, Unpacked
u = Unpacked(str(CONTROLLER))
f = u.slave("controller")
f.instantiate()
f.setupExperiment(startTime=0.0)
f.setReal([u.vr["design_friction"]], [43.0])
f.enterInitializationMode()
f.exitInitializationMode()
for k in range(20):
    f.setReal([u.vr["p[3]"]], [0.18 + 1e-4 * k])
    f.doStep(k * 1e-3, 1e-3)
open(sys.argv[2], "wb").write(f.serializeFMUstate(f.getFMUstate()))
legs = [u.vr[f"leg_force[{i}]"] for i in range(1, 7)]
out = []
for k in range(20, 50):
    f.setReal([u.vr["p[3]"]], [0.18 + 1e-4 * k])
    f.doStep(k * 1e-3, 1e-3)
    out += [x.hex() for x in f.getReal(legs)]
print(" ".join(out))
"""

RESTORE = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
from conftest import CONTROLLER, Unpacked
u = Unpacked(str(CONTROLLER))
f = u.slave("controller")
f.instantiate()
blob = open(sys.argv[2], "rb").read()
t0 = time.perf_counter()
f.setFMUstate(f.deSerializeFMUstate(blob))
took = time.perf_counter() - t0
legs = [u.vr[f"leg_force[{i}]"] for i in range(1, 7)]
out = []
for k in range(20, 50):
    f.setReal([u.vr["p[3]"]], [0.18 + 1e-4 * k])
    f.doStep(k * 1e-3, 1e-3)
    out += [x.hex() for x in f.getReal(legs)]
print(json.dumps({"source": f.getInteger([u.vr["design_source"]])[0], "restore": took, "forces": " ".join(out)}))
"""


def test_a_state_restored_in_a_fresh_process_carries_its_design(tmp_path):
    """A state serialized in one process and restored in another (a fresh
    library, an empty design cache, no design directory) solves nothing:
    the design travels in the state; the run goes on bit for bit."""
    require(CONTROLLER)
    blob = tmp_path / "state.bin"

    def python(code):
        done = subprocess.run([sys.executable, "-c", code, str(HERE), str(blob)],
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr[-2000:]
        return done.stdout.strip().splitlines()[-1]

    reference = python(SAVE)
    restored = json.loads(python(RESTORE))
    print(f"restored in {restored['restore'] * 1e3:.2f} ms")
    assert restored["source"] == 3
    assert restored["forces"] == reference
    assert restored["restore"] < 0.05, "a restore that solves takes 0.3 s or more"
