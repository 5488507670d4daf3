"""ShipMotion through fmpy: validation, a run on its own start values, the
RAO table as a String parameter, and refusals that name the parameter."""

import math
import pathlib
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException

OUTPUTS = ["wave_elevation", "cog_position_ned[3]", "cog_rpy[1]", "cog_rpy[2]", "cog_velocity_body[3]"]


def test_the_archive_carries_the_default_rao_table(ship_fmu):
    with zipfile.ZipFile(ship_fmu) as z:
        table = z.read("resources/generic_vessel.csv").decode()
    ours = (pathlib.Path(__file__).resolve().parent.parent / "data" / "rao" / "generic_vessel.csv").read_text()
    assert table == ours


def run(ship_fmu, stop=600.0, **start):
    return simulate_fmu(ship_fmu, stop_time=stop, output_interval=0.25, start_values=start, output=OUTPUTS)


def test_on_its_start_values_it_rides_a_jonswap_sea_of_its_hs(ship_fmu):
    r = run(ship_fmu)
    eta = r["wave_elevation"]
    hs = 4 * np.std(eta)
    # Ten minutes hold about 70 peak periods: Hs within 10 % (an hour is
    # within 3 %, crates/seakeeping/tests/sea.rs).
    assert abs(hs / 2.5 - 1) < 0.10, hs
    # NED heave (down) moves against the elevation for these long waves.
    heave = r["cog_position_ned[3]"]
    assert np.corrcoef(heave, eta)[0, 1] < -0.8
    # Bow-quartering seas from port pitch the vessel (1.33 deg RMS measured)
    # and roll it a little (0.075 deg: the box hull's roll excitation has a
    # zero near 0.7 rad/s, the peak of this sea; docs/ship.md, "the shipped table").
    assert 0.5 < math.degrees(np.std(r["cog_rpy[2]"])) < 5
    assert 0.02 < math.degrees(np.std(r["cog_rpy[1]"])) < 1


def test_head_seas_pitch_and_beam_seas_roll_only(ship_fmu):
    head = run(ship_fmu, 300.0, wave_heading=math.pi)
    beam = run(ship_fmu, 300.0, wave_heading=math.pi / 2)
    assert np.max(np.abs(head["cog_rpy[1]"])) < 1e-12 < np.std(head["cog_rpy[2]"])
    assert np.max(np.abs(beam["cog_rpy[2]"])) < 1e-12 < np.std(beam["cog_rpy[1]"])


def test_the_same_seed_gives_the_same_record_and_froude_scaling_shrinks_it(ship_fmu):
    a, b = run(ship_fmu, 100.0), run(ship_fmu, 100.0)
    assert np.array_equal(a["wave_elevation"], b["wave_elevation"])
    other = run(ship_fmu, 100.0, seed=2)
    assert not np.array_equal(a["wave_elevation"], other["wave_elevation"])
    scaled = run(ship_fmu, 20.0, froude_scale=25.0)
    # Model time t is full-scale time 5 t; lengths are 25 times smaller.
    t = scaled["time"]
    full = np.interp(5 * t, a["time"], a["wave_elevation"])
    keep = (5 * t) <= a["time"][-1]
    assert np.allclose(scaled["wave_elevation"][keep], full[keep] / 25, atol=2e-3)


def test_a_user_rao_table_is_read_from_the_rao_file_parameter(ship_fmu, tmp_path):
    with zipfile.ZipFile(ship_fmu) as z:
        lines = z.read("resources/generic_vessel.csv").decode().splitlines()
    header = [l for l in lines if not l.startswith("#")][0].split(",")
    heave = header.index("heave_amp_m_per_m")
    doubled = []
    for line in lines:
        if line.startswith("#") or line.startswith("omega"):
            doubled.append(line)
            continue
        f = line.split(",")
        f[heave] = repr(2 * float(f[heave]))
        doubled.append(",".join(f))
    path = tmp_path / "doubled heave.csv"
    path.write_text("\n".join(doubled) + "\n")
    base = run(ship_fmu, 60.0)
    mine = run(ship_fmu, 60.0, rao_file=str(path))
    assert np.allclose(mine["cog_position_ned[3]"], 2 * base["cog_position_ned[3]"], rtol=1e-9, atol=1e-12)
    assert np.allclose(mine["cog_rpy[1]"], base["cog_rpy[1]"], rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("name,value,expected", [
    ("rao_file", "/nonexistent/rao.csv", "parameter 'rao_file': cannot read /nonexistent/rao.csv"),
    ("rao_file", "/dev/zero", "not a regular file"),
    ("sea_kind", 2, "variable 'sea_kind'"),
    ("rao_file", "/etc/hostname", "the header must be"),
    ("tp", 0.5, "variable 'tp'"),
    ("froude_scale", 0.5, "variable 'froude_scale'"),
])
def test_bad_parameters_are_refused_by_name_and_can_be_corrected(ship, log, name, value, expected):
    fmu = ship.slave()
    fmu.instantiate(callbacks=log.callbacks)
    fmu.setupExperiment(startTime=0.0)
    vr = [ship.vr[name]]
    setter = {str: fmu.setString, int: fmu.setInteger, float: fmu.setReal}[type(value)]
    fmu.enterInitializationMode()
    try:
        setter(vr, [value])
        set_ok = True
    except FMICallException:
        set_ok = False
    if set_ok:
        # Accepted by its range, refused by the model at initialization.
        with pytest.raises(FMICallException):
            fmu.exitInitializationMode()
    assert expected in log.text(), log.text()
    # Nothing was lost: corrected, the instance initializes and steps.
    start = ship.var[name].start
    if isinstance(value, str):
        fmu.setString(vr, [""])
    elif isinstance(value, int):
        fmu.setInteger(vr, [int(start)])
    else:
        fmu.setReal(vr, [float(start)])
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.05)
    fmu.terminate()
    fmu.freeInstance()


def test_outputs_are_ship_conventions_with_units_and_descriptions(ship_fmu):
    md = read_model_description(ship_fmu)
    var = {v.name: v for v in md.modelVariables}
    assert var["cog_rpy[1]"].unit == "rad" and var["cog_rpy[1]"].displayUnit == "deg"
    assert "NED" in var["cog_position_ned[1]"].description
    assert var["rao_file"].type == "String"
    for v in md.modelVariables:
        assert v.description


def test_the_deck_adapter_alone_on_its_start_values_holds_the_base_at_the_origin(ship_deck_fmu):
    r = simulate_fmu(ship_deck_fmu, stop_time=5.0, output_interval=0.1)
    for name in ("base_p[1]", "base_p[3]", "base_rpy[2]", "base_v[3]", "base_w[1]"):
        assert np.all(r[name] == 0.0), name
    assert np.all(r["base_q[1]"] == 1.0)


@pytest.mark.parametrize("velocity_source,warnings", [(None, 0), (0, 1)])
def test_a_pose_only_ship_is_derived_quietly_by_default_and_warned_about_when_inputs_are_demanded(
        ship_deck, log, velocity_source, warnings):
    """A ship wired with its pose alone (heaving at 0.6 rad/s): by default
    (velocity_source 2, auto) ShipDeck derives the twist from the pose, says
    nothing, and base_v follows the heave's rate; told to use the velocity
    inputs (0) it warns once in these 2 s, naming the settings that fix it.
    W is held (slow_motion_period 0) so that base_v is the heave's rate."""
    fmu = ship_deck.slave()
    fmu.instantiate(callbacks=log.callbacks)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([ship_deck.vr["slow_motion_period"]], [0.0])
    if velocity_source is not None:
        fmu.setInteger([ship_deck.vr["velocity_source"]], [velocity_source])
    fmu.exitInitializationMode()
    down, up_rate = ship_deck.vr["cog_position_ned[3]"], ship_deck.vr["base_v[3]"]
    statuses, worst = [], 0.0
    for k in range(200):
        t = k * 0.01
        fmu.setReal([down], [-math.sin(0.6 * t)])
        if velocity_source is None and k > 2:
            # Up is minus down: base_v[3] = 0.6 cos(0.6 t).
            worst = max(worst, abs(fmu.getReal([up_rate])[0] - 0.6 * math.cos(0.6 * t)))
        statuses.append(fmu.fmi2DoStep(fmu.component, t, 0.01, 1))
    assert statuses.count(1) == warnings, statuses  # fmi2Warning
    if warnings:
        assert "velocity_source = 2 (auto) or 1 (pose)" in log.text()
    else:
        assert worst < 1e-4, worst
    fmu.terminate()
    fmu.freeInstance()
