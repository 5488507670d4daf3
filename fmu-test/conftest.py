"""Shared fixtures for the fmpy tests: the packaged FMUs and a logger that
collects the messages the FMU sends."""

import pathlib
import shutil
import tempfile
from ctypes import byref

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "target" / "fmu"
PLANT = FMU_DIR / "StewartPlatform.fmu"
BASE = FMU_DIR / "BaseMotion.fmu"
CONTROLLER = FMU_DIR / "StewartController.fmu"
SHIP = FMU_DIR / "ShipMotion.fmu"
SHIP_DECK = FMU_DIR / "ShipDeck.fmu"


def require(path):
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo run --release -- package` first")
    return str(path)


@pytest.fixture(scope="session")
def plant_fmu():
    return require(PLANT)


@pytest.fixture(scope="session")
def base_fmu():
    return require(BASE)


@pytest.fixture(scope="session")
def controller_fmu():
    return require(CONTROLLER)


@pytest.fixture(scope="session")
def ship_fmu():
    return require(SHIP)


@pytest.fixture(scope="session")
def ship_deck_fmu():
    return require(SHIP_DECK)


class Unpacked:
    """An extracted FMU with its model description and value references."""

    def __init__(self, path):
        self.path = path
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}

    def vrs(self, base, n):
        return [self.vr[f"{base}[{k}]"] for k in range(1, n + 1)]

    def slave(self, name="inst"):
        return FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)


@pytest.fixture
def plant(plant_fmu):
    u = Unpacked(plant_fmu)
    yield u
    u.close()


@pytest.fixture
def base(base_fmu):
    u = Unpacked(base_fmu)
    yield u
    u.close()


@pytest.fixture
def ship(ship_fmu):
    u = Unpacked(ship_fmu)
    yield u
    u.close()


@pytest.fixture
def ship_deck(ship_deck_fmu):
    u = Unpacked(ship_deck_fmu)
    yield u
    u.close()


@pytest.fixture
def controller(controller_fmu):
    u = Unpacked(controller_fmu)
    yield u
    u.close()


# fmpy's addLoggerProxy keeps the last Python logger it was given in a global
# of its native proxy, which every proxied callback table (fmpy's default one
# included) then calls: a Log's callback freed after its test would leave that
# global dangling, and the next FMU that logs (a warning from simulate_fmu, say)
# would crash the process. Every Log's callbacks therefore live for the session.
_KEEP_ALIVE = []


class Log:
    """fmi2CallbackFunctions whose logger records (status, category, message)."""

    def __init__(self):
        self.messages = []
        _KEEP_ALIVE.append(self)

        def log(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        from fmpy import calloc, free

        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))

    def text(self):
        return "\n".join(m for _, _, m in self.messages)


@pytest.fixture
def log():
    return Log()


def ship_archive_controller():
    """The controller's values the ship archive binds (its scenario's,
    scenarios/sea_hs1_tp8_scale25.toml, the marine sensors among them),
    typed as the archive types them: what a master that runs the sea case
    sets on the controller."""
    from fmpy.ssp.ssd import read_ssd
    ssd = read_ssd(require(FMU_DIR / "StewartShipSystem.ssp"))
    (binding,) = ssd.system.parameterBindings
    (values,) = binding.parameterValues
    typed = lambda p: int(float(p.value)) if p.type == "Integer" else float(p.value)
    return {p.name[len("controller."):]: typed(p) for p in values.parameters if p.name.startswith("controller.")}
