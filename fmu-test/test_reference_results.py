"""Every model's reference result (`fmus/<model>/<Model>_ref.csv`, with its
`_ref.opt` experiment and `_in.csv` inputs) is what the packaged FMU gives
today: fmpy simulates each FMU again and every output column must agree
to 1e-9 of its largest magnitude. A change of behaviour fails here until
`python fmu-test/reference_results.py` writes the results again and the
change is reviewed in the diff."""

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.util import read_csv

import reference_results as rr

RELATIVE = 1e-9


@pytest.mark.parametrize("model", sorted(rr.EXPERIMENTS))
def test_the_fmu_reproduces_its_reference_result(model):
    ref = read_csv(str(rr.folder(model) / f"{model}_ref.csv"))
    got = rr.simulate(model)
    md = read_model_description(str(rr.FMU_DIR / f"{model}.fmu"))
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    assert list(ref.dtype.names) == ["time"] + outputs, "the reference holds every Real output"
    assert len(got) == len(ref) and np.array_equal(got["time"], ref["time"])
    worst = (0.0, "")
    for name in outputs:
        scale = max(np.max(np.abs(ref[name])), 1e-300)
        gap = np.max(np.abs(got[name] - ref[name])) / scale
        if gap > worst[0]:
            worst = (gap, name)
    assert worst[0] <= RELATIVE, f"{model}: '{worst[1]}' is {worst[0]:.3e} of its range off its reference"


@pytest.mark.parametrize("model", sorted(rr.EXPERIMENTS))
def test_a_model_with_inputs_ships_them_beside_its_reference(model):
    md = read_model_description(str(rr.FMU_DIR / f"{model}.fmu"))
    has_inputs = any(v.causality == "input" for v in md.modelVariables)
    inputs = rr.folder(model) / f"{model}_in.csv"
    if rr.EXPERIMENTS[model][-1] is None:
        assert not inputs.exists()
        return
    assert has_inputs and inputs.exists()
    names = set(read_csv(str(inputs)).dtype.names) - {"time"}
    declared = {v.name for v in md.modelVariables if v.causality == "input"}
    assert names <= declared, f"{model}_in.csv feeds no such inputs: {sorted(names - declared)}"
