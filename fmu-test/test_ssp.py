"""The SSP 1.0 system file: fmpy reads it (validating SystemStructure.ssd
against the SSP schema), and a master driven only by the SSD's component
and connection lists runs the closed loop.

fmpy's own simulate_ssp cannot run this system: it starts every connector at
0.0 instead of the FMUs' start values, so in its first step the controller
measures p = 0 and q = 0, a singular stance, and stops with fmi2Error (by
design: no leg forces are invented for a stance without a Jacobian)."""

import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import read_ssd
from lxml import etree

from conftest import FMU_DIR, require

SSP = FMU_DIR / "StewartSystem.ssp"


def test_ssd_lists_every_same_name_connection():
    ssd = read_ssd(require(SSP))
    pairs = {(c.startElement, c.startConnector, c.endElement) for c in ssd.system.connections}
    assert ("controller", "leg_force[1]", "plant") in pairs
    assert ("plant", "q[4]", "controller") in pairs
    assert ("deck", "base_w[3]", "plant") in pairs
    assert ("deck", "base_rpy[2]", "controller") in pairs
    assert len(pairs) == 6 + 13 + 12 + 6  # legs, measurements, deck to plant, deck to controller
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
