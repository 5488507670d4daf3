"""Runs target/fmu/OspSystemStructure.xml (ShipMotion -> ShipDeck ->
StewartPlatform <-> StewartController) in libcosim through libcosimpy, or
with a path ending in .ssp that SSP archive (libcosim's `from_ssp_file`
with no other argument: the step comes from the archive's
DefaultExperiment), and prints as JSON, every
`interval` seconds, the plant's p and rpy and the deck's base_p, and the
parameters in masters.PARAMETERS as the run had them. Run in a subprocess by
test_libcosim.py: libcosim aborts the process on some errors."""

import json
import sys

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

from masters import DECK, PARAMETERS, PLANT, STEP


def main(directory, seconds, interval):
    log_output_level(CosimLogLevel.ERROR)
    if directory.endswith(".ssp"):
        ex = CosimExecution.from_ssp_file(ssp_path=directory)
    else:
        ex = CosimExecution.from_osp_config_file(osp_path=directory)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = lambda sim, names: [
        next(v.reference for v in ex.slave_variables(index[sim]) if v.name.decode() == n) for n in names
    ]
    names = lambda sim: {v.name.decode() for v in ex.slave_variables(index[sim])}
    p = refs("plant", PLANT)
    # The deck system has BaseMotion as its deck: no load outputs.
    d = refs("deck", [n for n in DECK if n in names("deck")])
    rows = []
    steps = int(round(interval / STEP))
    for k in range(int(round(seconds / interval))):
        if not ex.step(steps):
            print(json.dumps({"error": f"step failed at {k * interval} s"}))
            return 1
        rows.append([(k + 1) * interval] + obs.last_real_values(index["plant"], p) + obs.last_real_values(index["deck"], d))
    parameters = {f"{sim}.{name}": obs.last_real_values(index[sim], refs(sim, [name]))[0]
                  for sim, name in PARAMETERS if sim in index and name in names(sim)}
    print(json.dumps({"rows": rows, "parameters": parameters}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3])))
