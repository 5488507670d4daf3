"""fmpy's validator and the modelDescription's promises (units, descriptions)."""

from fmpy import read_model_description
from fmpy.validation import validate_fmu


def test_plant_validates(plant_fmu):
    assert validate_fmu(plant_fmu) == []


def test_base_motion_validates(base_fmu):
    assert validate_fmu(base_fmu) == []


def test_controller_validates(controller_fmu):
    assert validate_fmu(controller_fmu) == []


def test_ship_motion_validates(ship_fmu):
    assert validate_fmu(ship_fmu) == []


def test_ship_deck_validates(ship_deck_fmu):
    assert validate_fmu(ship_deck_fmu) == []


def test_every_variable_is_described_with_si_units(plant_fmu, base_fmu, controller_fmu, ship_fmu, ship_deck_fmu):
    for path in (plant_fmu, base_fmu, controller_fmu, ship_fmu, ship_deck_fmu):
        md = read_model_description(path)
        units = {u.name for u in md.unitDefinitions}
        assert {"m", "rad", "s"} <= units
        for v in md.modelVariables:
            assert v.description, v.name
            if v.type == "Real":
                assert v.unit in units, v.name


def test_display_units_mm_and_deg(plant_fmu):
    md = read_model_description(plant_fmu)
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["p[1]"].displayUnit == "mm"
    assert by_name["rpy[1]"].displayUnit == "deg"
    m = next(u for u in md.unitDefinitions if u.name == "m")
    assert any(d.name == "mm" and abs(d.factor - 1000) < 1e-12 for d in m.displayUnits)


def test_outputs_and_inputs_share_names(plant_fmu, base_fmu):
    plant = {v.name for v in read_model_description(plant_fmu).modelVariables if v.causality == "input"}
    base = {v.name for v in read_model_description(base_fmu).modelVariables if v.causality == "output"}
    wired = plant & base
    assert {f"base_{k}[{i}]" for k in ("p", "rpy", "v", "w") for i in (1, 2, 3)} <= wired


def test_controller_wires_by_name(plant_fmu, base_fmu, controller_fmu):
    ins = {v.name for v in read_model_description(controller_fmu).modelVariables if v.causality == "input"}
    plant = read_model_description(plant_fmu).modelVariables
    outs = {v.name for v in plant if v.causality == "output"}
    outs |= {v.name for v in read_model_description(base_fmu).modelVariables if v.causality == "output"}
    assert {f"p[{i}]" for i in (1, 2, 3)} | {f"q[{i}]" for i in (1, 2, 3, 4)} <= ins & outs
    legs_in = {v.name for v in plant if v.causality == "input" and v.name.startswith("leg_force")}
    legs_out = {v.name for v in read_model_description(controller_fmu).modelVariables if v.causality == "output"}
    assert len(legs_in & legs_out) == 6
