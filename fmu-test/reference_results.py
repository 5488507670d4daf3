"""Each model's reference result, kept in its folder as the FMI
Cross-Check did and the Reference-FMUs do: `<Model>_ref.opt` (the
experiment: start, stop and communication step), `<Model>_in.csv` (its
inputs, for a model that has any) and `<Model>_ref.csv` (its outputs as fmpy
simulates the packaged FMU on this machine).

`python fmu-test/reference_results.py` writes them from target/fmu;
`test_reference_results.py` simulates every FMU again and compares.
"""

import pathlib
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.util import read_csv, write_csv

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "target" / "fmu"


def plant_inputs():
    """The top platform held at its home stance by the gravity-compensating
    leg forces (the inputs' start values), kicked by 10 N more on leg 1
    from t = 0.1 s to 0.11 s: it heaves, tilts and drifts off the unstable
    equilibrium slowly, a smooth motion that every line of the dynamics
    takes part in."""
    md = read_model_description(str(FMU_DIR / "StewartPlatform.fmu"))
    start = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("leg_force[")}
    t = np.array([0.0, 0.1, 0.1, 0.11, 0.11, 1.0])
    kick = np.array([0.0, 0.0, 10.0, 10.0, 0.0, 0.0])
    forces = {f"leg_force[{k}]": start[f"leg_force[{k}]"] + (kick if k == 1 else 0.0) for k in range(1, 7)}
    return t, forces


def controller_inputs():
    """The controller (the default proposed law) on a deck at rest, the
    top platform measured 5 mm above its home and rolled 0.01 rad, still:
    its commanded forces and their resonant and integral states respond
    to a constant error."""
    t = np.array([0.0, 1.0])
    roll = 0.01
    q = [np.cos(roll / 2), np.sin(roll / 2), 0.0, 0.0]
    columns = {f"p[{k}]": np.full(2, [0.0, 0.0, 0.185][k - 1]) for k in range(1, 4)}
    columns.update({f"q[{k}]": np.full(2, q[k - 1]) for k in range(1, 5)})
    return t, columns


def ship_deck_inputs():
    """The ship's CoG motion of ShipMotion's reference result, at its
    points (the adapter's cog_* inputs have the ship's output names)."""
    ref = read_csv(str(ROOT / "fmus" / "ship-motion" / "ShipMotion_ref.csv"))
    names = [n for n in ref.dtype.names if n.startswith("cog_")]
    return ref["time"], {n: ref[n] for n in names}


# Model identifier -> (folder, start, stop, communication step, inputs).
# fmpy's co-simulation steps at the output interval: every row is a
# communication point.
EXPERIMENTS = {
    "BaseMotion": ("base-motion", 0.0, 10.0, 0.01, None),
    "ShipMotion": ("ship-motion", 0.0, 60.0, 0.1, None),
    "ShipDeck": ("ship-deck", 0.0, 60.0, 0.1, ship_deck_inputs),
    "StewartPlatform": ("stewart-platform", 0.0, 1.0, 0.005, plant_inputs),
    "StewartController": ("stewart-controller", 0.0, 1.0, 1e-3, controller_inputs),
}


def folder(model):
    return ROOT / "fmus" / EXPERIMENTS[model][0]


def structured(t, columns):
    dtype = [("time", np.float64)] + [(n, np.float64) for n in columns]
    out = np.zeros(len(t), dtype=dtype)
    out["time"] = t
    for n, x in columns.items():
        out[n] = x
    return out


def read_options(model):
    """The experiment of `<Model>_ref.opt`: `key, value` lines."""
    text = (folder(model) / f"{model}_ref.opt").read_text()
    pairs = (line.split(",") for line in text.splitlines() if line.strip())
    return {k.strip(): float(v) for k, v in pairs}


def simulate(model, inputs=None):
    """The packaged FMU over its reference experiment, every Real output
    recorded; `inputs` read from `<Model>_in.csv` when not given."""
    opt = read_options(model)
    path = FMU_DIR / f"{model}.fmu"
    if inputs is None and (folder(model) / f"{model}_in.csv").exists():
        inputs = read_csv(str(folder(model) / f"{model}_in.csv"))
    md = read_model_description(str(path))
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    return simulate_fmu(
        str(path),
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        step_size=opt["StepSize"],
        output_interval=opt["StepSize"],
        input=inputs,
        output=outputs,
    )


def write(model):
    _, start, stop, step, make_inputs = EXPERIMENTS[model]
    out = folder(model)
    (out / f"{model}_ref.opt").write_text(f"StartTime, {start!r}\nStopTime, {stop!r}\nStepSize, {step!r}\n")
    inputs = None
    if make_inputs is not None:
        inputs = structured(*make_inputs())
        write_csv(str(out / f"{model}_in.csv"), inputs)
    write_csv(str(out / f"{model}_ref.csv"), simulate(model, inputs))
    print(f"wrote {out / f'{model}_ref.csv'}")


if __name__ == "__main__":
    # ShipDeck's inputs are ShipMotion's result: the ship first.
    for model in sys.argv[1:] or ["BaseMotion", "ShipMotion", "ShipDeck", "StewartPlatform", "StewartController"]:
        write(model)
