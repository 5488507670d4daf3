"""A ship wired with its pose alone moves the platform as a ship wired with
its pose, velocities and accelerations, in every master that reads the
shipped SSP archive: libcosim, Ecos and fmpy's simulate_ssp (all three
exchange Jacobi-style). ShipDeck derives the twist it is not given
(velocity_source auto, the default).

The archive is StewartShipSystem.ssp with the controller in mode 2 (the
uncontrolled twin: the controller's feedforward would cancel a wrong twist
that the plant and the controller were both given), and, for the pose-only
variant, the ship-to-deck connections and the deck's connectors of the
velocities and accelerations removed, so that no master sets them."""

import json
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import fmi2
from fmpy.ssp.ssd import read_ssd
from fmpy.ssp.simulation import simulate_ssp
from lxml import etree

from conftest import FMU_DIR, require

HERE = Path(__file__).resolve().parent
SCENARIO = "sea_hs1_tp8_scale25"
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
TWIST = ("cog_velocity_body", "cog_angular_velocity_body", "cog_acceleration_body", "cog_angular_acceleration_body")
SECONDS = 10.0
# fmpy's log printer as a C callback, alive for the whole process.
_FMPY_PRINTER = fmi2.fmi2CallbackLoggerTYPE(fmi2.printLogMessage)


def _uncontrolled(name, text, velocity_source):
    """An .ssv with the controller's mode set to 2 and, if given, the deck's
    velocity_source."""
    root = etree.fromstring(text)
    for p in root.iter(f"{SSV}Parameter"):
        if p.get("name") in ("mode", "controller.mode"):
            p[0].set("value", "2")
    if velocity_source is not None and name.endswith(("_deck.ssv", f"{SCENARIO}.ssv")):
        prefix = "" if name.endswith("_deck.ssv") else "deck."
        parameter = etree.SubElement(root.find(f"{SSV}Parameters"), f"{SSV}Parameter", name=f"{prefix}velocity_source")
        etree.SubElement(parameter, f"{SSV}Integer", value=str(velocity_source))
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8")


def _pose_only(text, keep_connectors=False):
    """The SSD without the velocity and acceleration wiring into the deck
    (and, unless `keep_connectors`, without the deck's connectors of them)."""
    root = etree.fromstring(text)
    connections = root.find(f".//{SSD}Connections")
    for c in list(connections):
        if c.get("endElement") == "deck" and c.get("endConnector").startswith(TWIST):
            connections.remove(c)
    for component in root.iter(f"{SSD}Component"):
        if component.get("name") == "deck" and not keep_connectors:
            connectors = component.find(f"{SSD}Connectors")
            for c in list(connectors):
                if c.get("name").startswith(TWIST):
                    connectors.remove(c)
    return etree.tostring(root, xml_declaration=True, encoding="UTF-8")


def _variant(directory, pose_only, velocity_source=None, keep_connectors=False):
    """The shipped archive, uncontrolled, and with `pose_only` its pose alone wired."""
    path = directory / f"{'pose_only' if pose_only else 'full'}_{velocity_source}_{keep_connectors}.ssp"
    with zipfile.ZipFile(require(FMU_DIR / "StewartShipSystem.ssp")) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename.endswith(".ssv"):
                data = _uncontrolled(item.filename, data, velocity_source)
            elif item.filename == "SystemStructure.ssd" and pose_only:
                data = _pose_only(data, keep_connectors)
            dst.writestr(item, data)
    return path


@pytest.fixture(scope="module")
def archives(tmp_path_factory):
    directory = tmp_path_factory.mktemp("wiring")
    return {pose_only: _variant(directory, pose_only) for pose_only in (False, True)}


def _residual(t, p):
    """RMS of the plant's position error over the run's second half (m)."""
    late = t >= SECONDS / 2
    return float(np.sqrt(np.mean(np.sum((p[late] - [0.0, 0.0, 0.18]) ** 2, axis=1))))


def _external(script, archive, *extra):
    done = subprocess.run([sys.executable, str(HERE / script), str(archive), str(SECONDS), "0.01", *extra],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    out = json.loads(done.stdout.strip().splitlines()[-1])
    rows = np.array(out["rows"])
    return _residual(rows[:, 0], rows[:, 1:4])


def _simulate_ssp(archive):
    ssd = read_ssd(str(archive))
    values = ssd.system.parameterBindings[0].parameterValues[0]
    r = simulate_ssp(str(archive), stop_time=SECONDS, step_size=1e-3, parameter_set=values)
    return _residual(r["time"], np.column_stack([r[f"plant.p[{i}]"] for i in (1, 2, 3)]))


MASTERS = {
    "libcosim": lambda a: _external("libcosim_run.py", a),
    "Ecos": lambda a: _external("ecos_run.py", a, SCENARIO),
    "simulate_ssp": _simulate_ssp,
}


@pytest.mark.parametrize("master", MASTERS)
def test_a_pose_only_ship_moves_the_uncontrolled_platform_as_a_fully_wired_one(archives, master):
    full, pose = (MASTERS[master](archives[k]) for k in (False, True))
    print(f"{master}: uncontrolled residual {full:.4e} m wired fully, {pose:.4e} m with the pose alone")
    assert full > 1e-3, "the sea moves the uncontrolled platform"
    assert abs(pose / full - 1.0) < 0.02


def test_a_deck_told_to_use_velocity_inputs_it_is_not_given_loses_the_disturbance(tmp_path):
    """The same pose-only archive with ShipDeck told to use its velocity
    inputs (velocity_source 0), in libcosim: the legs' friction then sees a
    deck at rest and the uncontrolled residual collapses: the fault the
    test above would catch (ShipDeck's warning for it is tested in
    test_ship_motion.py)."""
    archive = _variant(tmp_path, True, velocity_source=0)
    told = _external("libcosim_run.py", archive)
    full = _external("libcosim_run.py", _variant(tmp_path, False))
    print(f"libcosim, velocity_source 0 with the pose alone: {told:.4e} m against {full:.4e} m wired fully")
    assert told < 0.5 * full


def test_velocities_of_the_low_frequency_motion_alone_are_replaced_and_warned_about(tmp_path):
    """A DP-style vessel gives body velocities of its low-frequency motion
    only (0 for a ship at rest in waves). simulate_ssp sets every declared
    connector at every step, 0.0 when nothing feeds it: keeping the deck's
    twist connectors but not their connections is such a vessel. ShipDeck
    sees the set velocities disagree with the pose, warns (once in 10 s:
    again every 60 s while it lasts), and moves the deck on the derived
    twist: the uncontrolled residual within 2 % of full wiring, which says
    nothing of a disagreement (neither ShipDeck nor the plant)."""
    archive = _variant(tmp_path, True, keep_connectors=True)
    messages = []
    # simulate_ssp instantiates with fmpy's default callbacks: listen there.
    # The structure holds only a function's address: what it points at must
    # stay alive, the listener while it listens and fmpy's own printer after
    # (the printer fmpy made is dropped when the field is overwritten, so a
    # new one, kept for the process, goes back in its place).
    listen = fmi2.fmi2CallbackLoggerTYPE(lambda env, name, status, category, message: messages.append(
        (name, status, message)))
    fmi2.defaultCallbacks.logger = listen
    try:
        full = _simulate_ssp(_variant(tmp_path, False))
        said_full = [m for _, st, m in messages if b"disagree" in m]
        messages.clear()
        dp = _simulate_ssp(archive)
    finally:
        fmi2.defaultCallbacks.logger = _FMPY_PRINTER
    warned = [m for _, st, m in messages if b"velocity inputs disagree" in m]
    print(f"simulate_ssp, DP-style velocities: {dp:.4e} m against {full:.4e} m wired fully; {warned}")
    assert abs(dp / full - 1.0) < 0.02
    assert len(warned) == 1 and b"derived" in warned[0]
    assert said_full == [], "full wiring of the shipped case warns of no disagreement"
