"""fmpy simulates each FMU on its own."""

import math

import numpy as np
from fmpy import simulate_fmu


def test_base_motion_matches_eq_5_4(base_fmu):
    res = simulate_fmu(base_fmu, stop_time=10.0, step_size=1e-3, output_interval=0.01)
    t = res["time"]
    # (5.4) in SI: z = 15 mm sin(0.2 pi t - pi/4), pitch = 3 pi/45 sin(0.4 pi t - pi/5)
    np.testing.assert_allclose(res["base_p[3]"], 0.015 * np.sin(0.2 * math.pi * t - math.pi / 4), atol=1e-12)
    np.testing.assert_allclose(res["base_rpy[2]"], 3 * math.pi / 45 * np.sin(0.4 * math.pi * t - math.pi / 5), atol=1e-12)
    np.testing.assert_allclose(res["base_v[3]"], 0.015 * 0.2 * math.pi * np.cos(0.2 * math.pi * t - math.pi / 4), atol=1e-12)


def test_base_motion_preset_5_5(base_fmu):
    res = simulate_fmu(base_fmu, stop_time=5.0, step_size=1e-3, output_interval=0.01, start_values={"preset": 2})
    t = res["time"]
    np.testing.assert_allclose(res["base_p[1]"], 0.006 * np.sin(0.4 * math.pi * t), atol=1e-12)


def test_plant_alone_on_its_start_values_holds_its_home_stance(plant_fmu):
    # The leg-force start values are the gravity compensation at home.
    res = simulate_fmu(plant_fmu, stop_time=2.0, step_size=1e-3, output_interval=0.01)
    assert np.max(np.abs(res["p[3]"] - 0.18)) < 1e-9
    assert np.max(np.abs(res["rpy[2]"])) < 1e-9


def test_plant_alone_over_its_default_experiment_tips_as_documented(plant_fmu):
    """The whole DefaultExperiment (20 s) at fmpy's default communication
    step (20 s / 625 = 32 ms) and at 1 ms: constant leg forces are an
    unstable equilibrium, so the stance holds to 1e-9 for 2 s and to 1e-6
    for 5 s, then the tilt that round-off started grows until a leg meets
    its end stop after 10 s. The model has no contact between the top
    platform and the base: the platform falls through the base plane and
    ends hanging from its legs at full stroke, z = -0.252 m, finite. The
    step is not the cause: both steps tip within 0.2 s of each other."""
    first_stop = {}
    for interval in (None, 1e-3):
        res = simulate_fmu(plant_fmu, output_interval=interval)
        t = res["time"]
        assert abs(t[-1] - 20.0) < 1e-9
        tilt = np.hypot(res["rpy[1]"], res["rpy[2]"])
        dz = np.abs(res["p[3]"] - 0.18)
        assert np.all(np.isfinite(tilt)) and np.all(np.isfinite(res["p[3]"]))
        assert max(tilt[t <= 2.0].max(), dz[t <= 2.0].max()) < 1e-9
        assert max(tilt[t <= 5.0].max(), dz[t <= 5.0].max()) < 1e-6
        stroke = np.array([res[f"leg_length[{i}]"] for i in range(1, 7)])
        beyond = np.any((stroke > 0.27) | (stroke < 0.14), axis=0)
        assert beyond.any()
        first_stop[interval] = t[np.argmax(beyond)]
        assert first_stop[interval] > 10.0, first_stop
        assert abs(res["p[3]"][-1] + 0.252) < 1e-3 and np.all(stroke[:, -1] > 0.2699)
    assert abs(first_stop[None] - first_stop[1e-3]) < 0.2, first_stop


def test_plant_alone_settles_on_its_legs(plant_fmu):
    # No leg forces: the platform sinks against leg friction until the lower end stops hold it.
    zero = {f"leg_force[{i}]": 0.0 for i in range(1, 7)}
    res = simulate_fmu(plant_fmu, stop_time=3.0, step_size=1e-3, output_interval=0.01, start_values=zero)
    z = res["p[3]"]
    assert np.all(np.isfinite(z))
    assert z[-1] < 0.18
    lengths = np.array([res[f"leg_length[{i}]"][-1] for i in range(1, 7)])
    assert np.all(lengths > 0.13)
    assert abs(res["v[3]"][-1]) < 1e-3


def test_plant_holds_still_with_gravity_forces(plant_fmu):
    # The six legs share the weight equally at the symmetric home stance (docs/dissertation.md, note 16).
    res0 = simulate_fmu(plant_fmu, stop_time=0.001, step_size=1e-3, output_interval=1e-3)
    l0 = res0["leg_length[1]"][0]
    # weight m g split over six legs along n_i: f = m g / (6 n_z), n_z = 0.18 / l0
    f = 1.36 * 9.85 / (6 * 0.18 / l0)
    start = {f"leg_force[{i}]": f for i in range(1, 7)}
    res = simulate_fmu(plant_fmu, stop_time=2.0, step_size=1e-3, output_interval=0.01, start_values=start)
    assert abs(res["p[3]"][-1] - 0.18) < 1e-9
