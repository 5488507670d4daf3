"""Runs an SSP archive in Ecos (ecospy from PyPI, its own native engine)
and prints as JSON, every `interval` seconds, the plant's p and rpy and the
deck's base_p and load (the same columns as libcosim_run.py), and the
parameters in masters.PARAMETERS as the run had them.

Ecos reads an SSP's parameter bindings on its components and keeps them as
named parameter sets, applied when `init` names one: the archive's set is
named after its scenario (`ParameterSet name`), so the call is
`sim.init(parameter_set=<that name>)`; with a name of "" nothing is applied
(Ecos's own way, the FMUs' start values). Run in a subprocess by
test_ecos.py: a native engine may end the process on some errors.

    ecos_run.py ARCHIVE SECONDS INTERVAL [PARAMETER_SET]
"""

import json
import sys

from ecospy import EcosLib, EcosSimulation

from masters import DECK, PARAMETERS, PLANT, STEP


def main(archive, seconds, interval, parameter_set):
    EcosLib.set_log_level("warn")
    sim = EcosSimulation(step_size=STEP, ssp_path=archive)
    sim.init(parameter_set=parameter_set or None)
    # The deck system has BaseMotion in the ship's and the deck's place.
    deck = DECK if _has(sim, "deck::load_force_body[3]") else []
    rows = []
    steps = int(round(interval / STEP))
    for k in range(int(round(seconds / interval))):
        sim.step(steps)
        rows.append([(k + 1) * interval] + [sim.get_real(f"plant::{v}") for v in PLANT]
                    + [sim.get_real(f"deck::{v}") for v in deck])
    parameters = {f"{c}.{v}": sim.get_real(f"{c}::{v}") for c, v in PARAMETERS if _has(sim, f"{c}::{v}")}
    sim.terminate()
    print(json.dumps({"rows": rows, "parameters": parameters, "time": sim.get_time()}))
    return 0


def _has(sim, identifier):
    try:
        sim.get_real(identifier)
        return True
    except Exception:
        return False


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4] if len(sys.argv) > 4 else ""))
