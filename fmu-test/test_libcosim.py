"""libcosim (libcosimpy from PyPI) runs the shipped OSP system structure:
ShipMotion -> ShipDeck -> StewartPlatform <-> StewartController from
target/fmu/OspSystemStructure.xml and the *_OspModelDescription.xml
variable groups beside the FMUs. libcosim exchanges values Jacobi-style
(every unit steps on the others' outputs of the last communication point);
the fmpy loop (loop.py), like the Rust master, exchanges them in order.
Measured (10 s, RMS over 5..10 s): 4.44e-7 m / 5.89e-5 deg ordered against
4.56e-7 m / 5.95e-5 deg in libcosim, pointwise within 4.3e-8 m and
1.0e-5 deg."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from conftest import FMU_DIR, require, ship_archive_controller
from loop import run

HERE = Path(__file__).resolve().parent
SHIP = {"hs": 1.0, "tp": 8.0, "froude_scale": 25.0, "ramp_duration": 4.0}
SHIP_DECK = {"mount_position_body[1]": 0.8, "mount_position_body[3]": -0.32, "slow_motion_period": 20.0}
REF = np.array([0.0, 0.0, 0.18])


@pytest.fixture(scope="module")
def libcosim_rows():
    require(FMU_DIR / "OspSystemStructure.xml")
    done = subprocess.run([sys.executable, str(HERE / "libcosim_run.py"), str(FMU_DIR), "10", "0.01"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    return np.array(json.loads(done.stdout.strip().splitlines()[-1])["rows"])


def test_the_osp_structure_carries_the_sea_scenario():
    # The initial values come from scenarios/sea_hs1_tp8_scale25.toml.
    text = (FMU_DIR / "OspSystemStructure.xml").read_text()
    for name in list(SHIP) + list(SHIP_DECK):
        assert f'variable="{name}"' in text, name
    for model in ("ShipMotion", "ShipDeck", "StewartPlatform", "StewartController", "BaseMotion"):
        assert (FMU_DIR / f"{model}_OspModelDescription.xml").exists(), model


def test_libcosim_and_the_ordered_master_agree_with_the_ship_in_the_loop(libcosim_rows):
    rows = libcosim_rows
    controller = ship_archive_controller()
    assert controller["measurement"] == 1, "the archive's platform measures as at sea"
    t, p, rpy, _, _ = run(seconds=10.0, ship=SHIP, ship_deck=SHIP_DECK, controller=controller)
    p, rpy = p[10::10], rpy[10::10]
    assert len(p) == len(rows) and abs(rows[-1, 0] - 10.0) < 1e-9
    lc_p, lc_rpy = rows[:, 1:4], rows[:, 4:7]
    late = rows[:, 0] >= 5.0
    rms = lambda x: np.sqrt(np.mean(np.sum(x[late] ** 2, axis=1)))
    ours, theirs = (rms(p - REF), rms(rpy)), (rms(lc_p - REF), rms(lc_rpy))
    print(f"ordered {ours[0]:.4e} m / {np.degrees(ours[1]):.4e} deg, libcosim {theirs[0]:.4e} m / {np.degrees(theirs[1]):.4e} deg, "
          f"pointwise within {np.abs(p - lc_p).max():.3e} m and {np.degrees(np.abs(rpy - lc_rpy).max()):.3e} deg")
    # Within 5 %: under libcosim's Jacobi exchange the controller reads a
    # measurement one exchange old and extrapolates its stance and the deck's
    # twist over that age. The residual is the sensors' (the same noise in
    # both runs, drawn per step), and the platform answers it one exchange
    # apart: pointwise within 10 % of the residual's RMS (measured: 1.9 %
    # in position, 6.9 % in attitude).
    assert abs(theirs[0] / ours[0] - 1) < 0.05 and abs(theirs[1] / ours[1] - 1) < 0.05
    assert np.abs(p - lc_p).max() < 0.1 * ours[0] and np.abs(rpy - lc_rpy).max() < 0.1 * ours[1]
    # The deck moved: the sea reached the platform through the adapter.
    assert np.abs(rows[:, 7:10]).max() > 1e-3
    # The mechanical port carried the plant's deck wrench back to ShipDeck:
    # the hull bears the platform's weight (body z down) and its bow-down
    # moment (mount 0.8 m forward), on average over the run.
    weight = 1.36 * 9.85
    heave, pitch = rows[:, 10].mean(), rows[:, 11].mean()
    print(f"load on the hull: {heave:.3f} N heave (weight {weight:.3f} N), {pitch:.3f} N m pitch")
    assert abs(heave / weight - 1) < 0.05 and abs(pitch / (-0.8 * weight) - 1) < 0.05


def test_libcosim_runs_the_ship_ssp_with_its_scenarios_values():
    """libcosim's `from_ssp_file`, given nothing but the archive (the 1 ms
    step is in its DefaultExperiment), applies the scenario's values, which each component binds in its
    own names: the parameters read back are the scenario's (the ship's
    full-scale defaults, Hs 2.5 m at 1:1, once took their place), and the
    run is the OSP structure's run in libcosim, point for point."""
    def rows_of(path):
        done = subprocess.run([sys.executable, str(HERE / "libcosim_run.py"), str(path), "3", "0.01"],
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
        return json.loads(done.stdout.strip().splitlines()[-1])
    ssp = rows_of(require(FMU_DIR / "StewartShipSystem.ssp"))
    osp = rows_of(FMU_DIR)
    expected = {"ship.hs": 1.0, "ship.tp": 8.0, "ship.froude_scale": 25.0, "deck.mount_position_body[1]": 0.8,
                "deck.slow_motion_period": 20.0, "controller.communication_step": 1e-3}
    assert ssp["parameters"] == expected and osp["parameters"] == expected
    a, b = np.array(ssp["rows"]), np.array(osp["rows"])
    print(f"SSP against OSP in libcosim: largest difference {np.abs(a - b).max():.3e}")
    assert a.shape == b.shape and np.abs(a[:, 1:] - b[:, 1:]).max() <= 1e-12


def test_libcosim_connects_a_ships_pose_as_one_group_of_six(tmp_path):
    """Public vessel FMUs publish their pose as one Generic group of six
    (north, east, down, roll, pitch, yaw). ShipDeck takes it as
    `cog_pose_ned`: the OSP structure with the ship's pose connected through
    that group instead of the two typed groups of three runs exactly as the
    shipped structure does."""
    ns = "{http://opensimulationplatform.com/MSMI/OSPSystemStructure}"
    for f in FMU_DIR.iterdir():
        if f.suffix in (".fmu", ".xml"):
            shutil.copy(f, tmp_path / f.name)
    tree = etree.parse(str(require(FMU_DIR / "OspSystemStructure.xml")))
    connections = tree.getroot().find(f"{ns}Connections")
    for c in list(connections):
        if {g.get("name") for g in c} & {"cog_position_ned", "cog_rpy"}:
            connections.remove(c)
    pose = etree.SubElement(connections, f"{ns}VariableGroupConnection")
    for simulator in ("ship", "deck"):
        etree.SubElement(pose, f"{ns}VariableGroup", simulator=simulator, name="cog_pose_ned")
    tree.write(str(tmp_path / "OspSystemStructure.xml"), xml_declaration=True, encoding="UTF-8")

    def rows_of(path):
        done = subprocess.run([sys.executable, str(HERE / "libcosim_run.py"), str(path), "2", "0.01"],
                              capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
        return np.array(json.loads(done.stdout.strip().splitlines()[-1])["rows"])
    six, typed = rows_of(tmp_path), rows_of(FMU_DIR)
    assert six.shape == typed.shape and np.abs(six - typed).max() == 0.0
    assert np.abs(typed[:, 9]).max() > 1e-4, "the deck moves: the pose arrived"
