"""Random call sequences through the raw FMI 2.0 C ABI of one FMU (fmpy's
ctypes bindings), with a watchdog.

Each sequence instantiates the FMU, makes random calls (any function, in any
order, with values drawn from a pool of ordinary, extreme and non-finite
numbers, unknown value references, NULL arrays, corrupted serialized states)
and frees it. It checks what the FMU promises:

- no crash (the process survives: run this as a subprocess and check its exit
  status; a signal shows as a negative return code);
- no hang: a watchdog thread ends the process with exit status 3 when one call
  takes longer than --timeout seconds, naming the call;
- no non-finite output behind fmi2OK: after every successful doStep and
  getReal, every Real read must be finite;
- no corrupted state accepted: a serialized state with a flipped bit must be
  refused;
- parameters drawn inside their declared ranges (a few at a time, or all
  at once; log-uniform over ranges of decades) and an initialization after
  them finish within the watchdog's bound, accepted or refused by name;
- a serialized state with one of its numbers replaced and its CRC-32
  recomputed (so it passes the checksum and meets the model's own checks)
  is restored or refused within the bound, and nothing non-finite is read
  behind OK afterwards.

Usage: python fmu-test/fuzz.py target/fmu/StewartPlatform.fmu --sequences 2000 --seed 1
Prints one summary line of counts; exit status 0 when every check held.
"""

import argparse
import math
import os
import pathlib
import random
import re
import shutil
import sys
import tempfile
import struct
import threading
import time
import zlib

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2String,
    fmi2ValueReference,
)
from fmpy.fmi1 import FMICallException

POOL = [0.0, 1.0, -1.0, 0.5, 1e-3, 0.18, 2.0, 100.0, -100.0, 1e300, -1e300, 1e-300,
        math.nan, math.inf, -math.inf, 5e3, 1e6]
# A number in a JSON text.
NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


class Watchdog:
    """Ends the process when one call outlives its deadline."""

    def __init__(self, timeout):
        self.timeout = timeout
        self.history = []
        # The longest each FMI function took: (seconds, the call).
        self.slowest = {}
        self.call = None
        self.started = 0.0
        self.lock = threading.Lock()
        threading.Thread(target=self.run, daemon=True).start()

    def run(self):
        while True:
            time.sleep(0.05)
            with self.lock:
                if self.call and time.monotonic() - self.started > self.timeout:
                    print(f"HANG: {self.call} took more than {self.timeout} s; the sequence so far:", flush=True)
                    for h in self.history[-40:]:
                        print("   ", h, flush=True)
                    os._exit(3)

    def __call__(self, name, f, *args):
        self.history.append(f"{name} {args!r:.300}")
        with self.lock:
            self.call, self.started = name, time.monotonic()
        try:
            return f(*args)
        finally:
            took = time.monotonic() - self.started
            with self.lock:
                self.call = None
            function = name.split("(")[0]
            if took > self.slowest.get(function, (0.0, ""))[0]:
                self.slowest[function] = (took, name)


class Fuzzer:
    def __init__(self, path, seed, timeout):
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="fuzz")
        self.rng = random.Random(seed)
        self.watch = Watchdog(timeout)
        self.reals = [v for v in self.md.modelVariables if v.type == "Real"]
        self.ints = [v for v in self.md.modelVariables if v.type == "Integer"]
        self.strings = [v for v in self.md.modelVariables if v.type == "String"]
        # String values: empty, missing, not a table, a device, huge, valid.
        tables = [str(p) for p in pathlib.Path(self.dir, "resources").glob("*.csv")]
        self.texts = ["", "/nonexistent/rao.csv", "/etc/hostname", "/dev/zero", "/", "x" * 5000,
                      "r\u00e9sum\u00e9.csv"] + tables
        # Directory parameters (the controller's design_cache_dir): a fresh
        # directory of this fuzzer's own, and paths that are not directories;
        # never a real directory outside it.
        self.own_dir = tempfile.mkdtemp(prefix="fuzz_dir_")
        self.dir_texts = ["", self.own_dir, "/nonexistent/designs", "/etc/hostname", "x" * 5000,
                          "r\u00e9sum\u00e9", os.path.join(self.own_dir, "missing")]
        self.settable = [v for v in self.reals if v.causality in ("parameter", "input")]
        self.counts = dict(sequences=0, calls=0, ok=0, refused=0, nonfinite_behind_ok=0, corrupt_accepted=0,
                           in_range_initialized=0, edited_restored=0, edited_refused=0)
        self.time = 0.0
        self.problems = []
        # The FMU's log messages (thousands of refusals) are not printed.
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(lambda *args: None)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def value(self, var):
        r = self.rng.random()
        if r < 0.15 and var.min is not None and var.max is not None:
            # The edges of the declared range: legal, and where the
            # physics is most extreme (a 1 g platform on 1e8 N s/m legs).
            return float(self.rng.choice([var.min, var.max]))
        if r < 0.5 and var.start is not None:
            s = float(var.start)
            return s * (1 + self.rng.choice([0.0, 0.01, -0.3, 2.0]))
        return self.rng.choice(POOL)

    def call(self, name, f, *args):
        self.counts["calls"] += 1
        try:
            out = self.watch(name, f, *args)
            self.counts["ok"] += 1
            return True, out
        except FMICallException:
            self.counts["refused"] += 1
            return False, None

    def check_outputs(self, after):
        vrs = [v.valueReference for v in self.reals]
        ok, values = self.call("fmi2GetReal(all)", self.fmu.getReal, vrs)
        if ok:
            bad = [(v.name, x) for v, x in zip(self.reals, values) if not math.isfinite(x)]
            if bad:
                self.counts["nonfinite_behind_ok"] += 1
                self.problems.append(f"after {after}: OK with non-finite {bad[:3]}; last calls: " + " / ".join(self.watch.history[-12:]))

    def op_set_real(self):
        vars_ = self.rng.sample(self.settable, k=min(len(self.settable), self.rng.randint(1, 4)))
        self.call("fmi2SetReal", self.fmu.setReal, [v.valueReference for v in vars_], [self.value(v) for v in vars_])

    def op_set_integer(self):
        if not self.ints:
            return
        v = self.rng.choice(self.ints)
        x = self.rng.choice([0, 1, 2, -1, 5, 9, 2**31 - 1, -2**31])
        # n_harmonics = 3 and 4 are valid, but the friction-aware design at 4
        # takes 22 s (docs/fmi.md, Call bounds), beyond the watchdog: not drawn.
        self.call("fmi2SetInteger", self.fmu.setInteger, [v.valueReference], [x])

    def op_set_string(self):
        if not self.strings:
            return
        v = self.rng.choice(self.strings)
        if self.rng.random() < 0.1:
            # Not UTF-8: straight through the C function.
            raw = (fmi2String * 1)(b"\xff\xfe.csv")
            self.call("fmi2SetString(not UTF-8)", self.fmu.fmi2SetString, self.fmu.component,
                      (fmi2ValueReference * 1)(v.valueReference), 1, raw)
            return
        texts = self.dir_texts if v.name.endswith("_dir") else self.texts
        self.call("fmi2SetString", self.fmu.setString, [v.valueReference], [self.rng.choice(texts)])

    def in_range(self, var):
        """A value inside the variable's declared range."""
        lo, hi = float(var.min), float(var.max)
        if self.rng.random() < 0.1:
            return self.rng.choice([lo, hi])
        if lo >= 0.0 and hi > 100.0 * max(lo, 1e-12):
            # Decades: log-uniform from the range's low end (or 1e-9 of
            # its top for a range from 0), and 0 itself now and then.
            if lo == 0.0 and self.rng.random() < 0.1:
                return 0.0
            a = math.log(max(lo, hi * 1e-9))
            return math.exp(self.rng.uniform(a, math.log(hi)))
        return self.rng.uniform(lo, hi)

    def op_draw_parameters(self):
        """In-range parameters (a few, or every one), then an initialization."""
        ranged = [v for v in self.reals if v.causality == "parameter" and v.min is not None and v.max is not None
                  and v.variability != "constant"]
        if not ranged:
            return
        k = len(ranged) if self.rng.random() < 0.2 else self.rng.randint(1, min(6, len(ranged)))
        vars_ = self.rng.sample(ranged, k=k)
        self.call("fmi2Reset", self.fmu.reset)
        self.call("fmi2SetupExperiment", lambda: self.fmu.setupExperiment(startTime=0.0))
        self.time = 0.0
        self.call("fmi2SetReal(in range)", self.fmu.setReal, [v.valueReference for v in vars_],
                  [self.in_range(v) for v in vars_])
        self.call("fmi2EnterInitializationMode", self.fmu.enterInitializationMode)
        self.op_get()
        ok, _ = self.call("fmi2ExitInitializationMode(in range)", self.fmu.exitInitializationMode)
        if ok:
            self.counts["in_range_initialized"] += 1
            self.op_step()

    def edited_state(self, blob):
        """The serialized state with one number replaced and the CRC-32
        recomputed: half the time one 8-byte number from the values on (the
        magic, version and names are left), else, where the model's own
        state is a struct (JSON text), one number of that text, its length
        field rewritten to match."""
        body = bytearray(blob[:-4])
        x = self.rng.choice(POOL + [5.3e-315, 1e-6, -0.0, 0.99, 1e-12])
        edited = self.rng.random() < 0.5 and self.edited_model_number(bytes(body), x)
        if edited:
            body = bytearray(edited)
        else:
            start = min(len(body) - 8, 64)
            i = self.rng.randrange(start, len(body) - 7)
            body[i:i + 8] = struct.pack("<d", x)
        return bytes(body) + struct.pack("<I", zlib.crc32(body))

    def edited_model_number(self, body, x):
        """`body` with one number of the model's JSON state replaced by `x`
        (written as JSON writes it; a non-finite one as the invalid `NaN`),
        or None when the model's state is not JSON."""
        start = body.find(b'{"')
        if start < 8:
            return None
        (n,) = struct.unpack_from("<Q", body, start - 8)
        text = body[start:start + n]
        numbers = list(NUMBER.finditer(text))
        if not numbers:
            return None
        m = self.rng.choice(numbers)
        written = repr(float(x)).encode() if math.isfinite(x) else b"NaN"
        text = text[:m.start()] + written + text[m.end():]
        return body[:start - 8] + struct.pack("<Q", len(text)) + text + body[start + n:]

    def op_unknown_vr(self):
        self.call("fmi2SetReal(unknown vr)", self.fmu.setReal, [len(self.reals) + self.rng.randint(0, 10**6)], [1.0])

    def op_null_arrays(self):
        ok, _ = self.call("fmi2GetReal(NULL arrays)", self.fmu.fmi2GetReal, self.fmu.component, None, 3, None)
        if ok:
            self.problems.append("fmi2GetReal with NULL arrays returned OK")

    def op_get(self):
        ok, _ = self.call("fmi2GetReal", self.fmu.getReal, [v.valueReference for v in self.reals])
        if ok:
            self.check_outputs("fmi2GetReal")

    def op_step(self):
        h = self.rng.choice([1e-3, 1e-3, 1e-3, 1e-4, 0.02, 0.5, 100.0, 1e300, -1e-3, 0.0, math.nan])
        ok, _ = self.call(f"fmi2DoStep(h={h})", self.fmu.doStep, self.time, h)
        if ok:
            self.time += h
            self.check_outputs(f"fmi2DoStep(h={h})")

    def op_lifecycle(self):
        name, f = self.rng.choice([
            ("fmi2EnterInitializationMode", self.fmu.enterInitializationMode),
            ("fmi2ExitInitializationMode", self.fmu.exitInitializationMode),
            ("fmi2Terminate", self.fmu.terminate),
            ("fmi2Reset", self.fmu.reset),
            ("fmi2SetupExperiment", lambda: self.fmu.setupExperiment(startTime=0.0)),
        ])
        ok, _ = self.call(name, f)
        if ok and name in ("fmi2Reset", "fmi2SetupExperiment"):
            self.time = 0.0

    def op_state(self):
        ok, state = self.call("fmi2GetFMUstate", self.fmu.getFMUstate)
        if not ok:
            return
        ok, blob = self.call("fmi2SerializeFMUstate", self.fmu.serializeFMUstate, state)
        if ok:
            bad = bytearray(blob)
            i = self.rng.randrange(len(bad))
            bad[i] ^= 1 << self.rng.randrange(8)
            accepted, s2 = self.call("fmi2DeSerializeFMUstate(corrupt)", self.fmu.deSerializeFMUstate, bytes(bad))
            if accepted:
                self.counts["corrupt_accepted"] += 1
                self.problems.append(f"a state with byte {i} corrupted was accepted")
                self.call("fmi2FreeFMUstate", self.fmu.freeFMUstate, s2)
            ok2, s3 = self.call("fmi2DeSerializeFMUstate", self.fmu.deSerializeFMUstate, bytes(blob))
            if ok2:
                self.call("fmi2SetFMUstate", self.fmu.setFMUstate, s3)
                self.call("fmi2FreeFMUstate", self.fmu.freeFMUstate, s3)
            ok3, s4 = self.call("fmi2DeSerializeFMUstate(edited, CRC recomputed)", self.fmu.deSerializeFMUstate,
                                self.edited_state(blob))
            if ok3:
                restored, _ = self.call("fmi2SetFMUstate(edited)", self.fmu.setFMUstate, s4)
                self.counts["edited_restored" if restored else "edited_refused"] += 1
                self.call("fmi2FreeFMUstate", self.fmu.freeFMUstate, s4)
                if restored:
                    self.check_outputs("fmi2SetFMUstate(edited)")
        self.call("fmi2FreeFMUstate", self.fmu.freeFMUstate, state)

    def sequence(self, length):
        self.counts["sequences"] += 1
        self.watch.history = []
        self.watch("fmi2Instantiate", lambda: self.fmu.instantiate(callbacks=self.callbacks))
        self.time = 0.0
        ops = [self.op_set_real] * 4 + [self.op_set_integer, self.op_set_string, self.op_unknown_vr, self.op_null_arrays,
                                         self.op_get, self.op_state, self.op_draw_parameters] + [self.op_step] * 4 + [self.op_lifecycle] * 3
        # Most sequences first get the instance going, so the steps run.
        if self.rng.random() < 0.7:
            self.call("fmi2SetupExperiment", lambda: self.fmu.setupExperiment(startTime=0.0))
            for _ in range(self.rng.randint(0, 3)):
                self.op_set_real()
            self.call("fmi2EnterInitializationMode", self.fmu.enterInitializationMode)
            self.call("fmi2ExitInitializationMode", self.fmu.exitInitializationMode)
        for _ in range(length):
            self.rng.choice(ops)()
        # Free the instance but keep the library loaded (fmpy's freeInstance
        # would also unload it).
        self.watch("fmi2FreeInstance", self.fmu.fmi2FreeInstance, self.fmu.component)

    def close(self):
        self.fmu.freeLibrary()
        shutil.rmtree(self.dir, ignore_errors=True)
        shutil.rmtree(self.own_dir, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu")
    ap.add_argument("--sequences", type=int, default=2000)
    ap.add_argument("--length", type=int, default=20, help="calls per sequence")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=5.0, help="seconds one call may take")
    a = ap.parse_args()
    fz = Fuzzer(a.fmu, a.seed, a.timeout)
    t0 = time.monotonic()
    for _ in range(a.sequences):
        fz.sequence(a.length)
    fz.close()
    c = fz.counts
    print(" ".join(f"{k}={v}" for k, v in c.items()) + f" problems={len(fz.problems)} seconds={time.monotonic() - t0:.1f}")
    worst = sorted(fz.watch.slowest.items(), key=lambda kv: -kv[1][0])
    print("slowest calls: " + ", ".join(f"{name} {t * 1e3:.1f} ms" for name, (t, _) in worst[:6]))
    for p in fz.problems[:20]:
        print("PROBLEM:", p)
    sys.exit(1 if fz.problems else 0)


if __name__ == "__main__":
    main()
