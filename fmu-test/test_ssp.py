"""The SSP 1.0 system file: fmpy reads it (validating SystemStructure.ssd
against the SSP schema), a master driven only by the SSD's component and
connection lists runs the closed loop, and fmpy's own simulate_ssp runs it
and agrees with the ordered master.

simulate_ssp starts every declared connector at 0.0 instead of the FMUs'
start values and exchanges Jacobi-style (every FMU steps on the outputs of
the step before). So in its first step the controller receives q = 0: it
warns that it has no measurement yet and commands the gravity compensation
of its reference stance with its integrators frozen. The SSD declares only
the inputs a connection feeds, so p_ref and rpy_ref keep their start
values."""

import zipfile
from types import SimpleNamespace

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import read_ssd
from lxml import etree

from fmpy.ssp.simulation import simulate_ssp

from conftest import FMU_DIR, require
from loop import run, steady_state_error

SSP = FMU_DIR / "StewartSystem.ssp"


def test_ssd_lists_every_same_name_connection():
    ssd = read_ssd(require(SSP))
    pairs = {(c.startElement, c.startConnector, c.endElement) for c in ssd.system.connections}
    assert ("controller", "leg_force[1]", "plant") in pairs
    assert ("plant", "q[4]", "controller") in pairs
    assert ("deck", "base_w[3]", "plant") in pairs
    assert ("deck", "base_rpy[2]", "controller") in pairs
    assert ("plant", "leg_length[6]", "controller") in pairs
    assert ("plant", "leg_force_total[6]", "controller") in pairs
    # legs, measurements, leg lengths, deck to plant, deck to controller
    # (its pose, and its twist for the feedforward), the legs' rates and
    # forces to the controller (the friction estimate)
    assert len(pairs) == 6 + 13 + 6 + 12 + 12 + 18
    connectors = {c.name for comp in ssd.system.elements if comp.name == "controller" for c in comp.connectors}
    assert "p_ref[3]" not in connectors and "leg_force[1]" in connectors
    with zipfile.ZipFile(require(SSP)) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    exp = root.find("{http://ssp-standard.org/SSP1/SystemStructureDescription}DefaultExperiment")
    assert float(exp.get("stopTime")) == 20.0


def test_the_ssd_alone_is_enough_to_run_the_system(tmp_path):
    ssp_dir = extract(require(SSP))
    ssd = read_ssd(require(SSP))
    fmus, vrs = {}, {}
    for comp in ssd.system.elements:
        path = f"{ssp_dir}/{comp.source}"
        md = read_model_description(path)
        f = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=comp.name)
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        fmus[comp.name] = f
        vrs[comp.name] = {v.name: v.valueReference for v in md.modelVariables}
    # Gauss-Seidel in the order the outputs become known: deck, plant, controller.
    rank = {"deck": 0, "plant": 1, "controller": 2}
    conns = sorted(((c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections), key=lambda c: rank[c[0]])
    h, z = 1e-3, []
    for k in range(3001):
        t = k * h
        for a, ca, b, cb in conns:
            fmus[b].setReal([vrs[b][cb]], fmus[a].getReal([vrs[a][ca]]))
        if k == 0:
            for f in fmus.values():
                f.exitInitializationMode()
        z.append(fmus["plant"].getReal([vrs["plant"]["p[3]"]])[0])
        if k < 3000:
            for name in ("deck", "plant", "controller"):
                fmus[name].doStep(t, h)
    for f in fmus.values():
        f.terminate()
        f.freeInstance()
    z = np.array(z)
    assert np.all(np.isfinite(z))
    assert np.max(np.abs(z[2000:] - 0.18)) < 1e-3


def test_fmpy_simulate_ssp_holds_the_dissertations_exact_design_as_the_ordered_master_does():
    """The dissertation's exact design on the plant it was designed for
    (ideal actuators: leg_friction 0, design_friction 0), 20 s of (5.4),
    under simulate_ssp's Jacobi exchange (each FMU steps, then its outputs
    are read, before its next inputs are set). With the leg forces mapped
    through the Jacobian of the stance one exchange old it drifted to about
    a millimetre and tens of degrees; the controller now moves the stance
    forward by the measurement's age and holds as the ordered loop does."""
    given = SimpleNamespace(parameters=[
        SimpleNamespace(name="plant.leg_friction", value=0.0),
        SimpleNamespace(name="controller.design_friction", value=0.0),
    ])
    r = simulate_ssp(str(require(SSP)), stop_time=20.0, step_size=1e-3, parameter_set=given)
    t = r["time"]
    p = np.column_stack([r[f"plant.p[{i}]"] for i in (1, 2, 3)])
    rpy = np.column_stack([r[f"plant.rpy[{i}]"] for i in (1, 2, 3)])
    ssp = steady_state_error(t, p, rpy)
    t2, p2, rpy2, _, _ = run(seconds=20.0, plant={"leg_friction": 0.0}, controller={"design_friction": 0.0})
    ordered = steady_state_error(t2, p2, rpy2)
    print(f"exact design: simulate_ssp {ssp['pos_rms']:.4e} m {np.degrees(ssp['att_rms']):.4e} deg; "
          f"ordered {ordered['pos_rms']:.4e} m {np.degrees(ordered['att_rms']):.4e} deg")
    assert ordered["pos_rms"] < 1e-6 and np.degrees(ordered["att_rms"]) < 0.1
    for key in ("pos_rms", "att_rms"):
        assert abs(ssp[key] / ordered[key] - 1.0) < 0.05, key


SHIP_SSP = FMU_DIR / "StewartShipSystem.ssp"


def test_fmpy_simulate_ssp_runs_the_ship_system_with_its_bound_parameters():
    """StewartShipSystem.ssp: ShipMotion -> ShipDeck -> plant <-> controller
    with the parameter set its SSD binds (scenarios/sea_hs1_tp8_scale25.toml),
    run by simulate_ssp for 10 s against the ordered loop with the same
    parameters: RMS over 5..10 s within 2 %, pointwise within 0.1 mm (the
    Jacobi exchange's step of delay through ShipDeck and the controller)."""
    ssd = read_ssd(str(require(SHIP_SSP)))
    (binding,) = ssd.system.parameterBindings
    (values,) = binding.parameterValues
    given = {p.name: float(p.value) for p in values.parameters}
    assert given["ship.hs"] == 1.0 and given["deck.mount_position_body[1]"] == 0.8
    # Each component binds the same values in its own names (what libcosim
    # and Ecos read; test_libcosim.py runs the archive in libcosim).
    own = {e.name: e.parameterBindings[0].parameterValues[0].parameters for e in ssd.system.elements if e.parameterBindings}
    assert {f"{c}.{p.name}": float(p.value) for c, ps in own.items() for p in ps} == given
    r = simulate_ssp(str(SHIP_SSP), stop_time=10.0, step_size=1e-3, parameter_set=values)
    t = r["time"]
    p = np.column_stack([r[f"plant.p[{i}]"] for i in (1, 2, 3)])
    ship = {k[5:]: v for k, v in given.items() if k.startswith("ship.")}
    ship_deck = {k[5:]: v for k, v in given.items() if k.startswith("deck.")}
    integers = {p.name for p in values.parameters if p.type == "Integer"}
    controller = {k[11:]: int(v) if k in integers else v for k, v in given.items() if k.startswith("controller.")}
    t2, p2, _, _, _ = run(seconds=10.0, ship=ship, ship_deck=ship_deck, controller=controller)
    late, late2 = t >= 5.0, t2 >= 5.0
    rms = lambda x, m: float(np.sqrt(np.mean(np.sum((x[m] - [0.0, 0.0, 0.18]) ** 2, axis=1))))
    a, b = rms(p, late), rms(p2, late2)
    gap = float(np.abs(p - p2[: len(t)]).max())
    print(f"ship system: simulate_ssp {a * 1e3:.3f} mm, ordered {b * 1e3:.3f} mm RMS, pointwise within {gap * 1e3:.3f} mm")
    assert abs(a / b - 1.0) < 0.02 or abs(a - b) < 1e-5
    assert gap < 1e-4
    assert np.abs(r["deck.base_p[3]"]).max() > 1e-3, "the sea moved the deck"
