"""Bad calls get an error status and a log message, never a crash; FMU
states restore bit for bit."""

import math

import pytest
from fmpy.fmi1 import FMICallException

FMI2_ERROR = 3


def started(u, log, name="inst"):
    fmu = u.slave(name)
    fmu.instantiate(callbacks=log.callbacks)
    fmu.setupExperiment(startTime=0.0)
    return fmu


def expect_error(log, call, *words):
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == FMI2_ERROR
    text = log.text()
    for w in words:
        assert w in text, f"{w!r} not in log:\n{text}"


def test_do_step_before_initialization(plant, log):
    fmu = started(plant, log)
    expect_error(log, lambda: fmu.doStep(0.0, 1e-3), "fmi2DoStep", "illegal call sequence")
    # Nothing was lost: the instance initializes and steps normally afterwards.
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 1e-3)
    fmu.freeInstance()


@pytest.mark.parametrize("h,bound", [(1e300, "time horizon"), (100.0, "substeps")])
def test_a_step_beyond_the_work_bound_is_refused_and_nothing_is_lost(plant, log, h, bound):
    """100 s needs more substeps than the plant's work bound; 1e300 s also
    passes every FMU's time horizon, which is checked first."""
    fmu = started(plant, log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    p = plant.vrs("p", 3)
    before = fmu.getReal(p)
    expect_error(log, lambda: fmu.doStep(0.0, h), "fmi2DoStep", "communicationStepSize", bound)
    assert fmu.getReal(p) == before
    fmu.doStep(0.0, 1e-3)  # the instance steps on from where it was
    fmu.freeInstance()


@pytest.mark.parametrize(
    "name,value,integrator",
    [("leg_friction", 1e8, 1), ("actuator_lag", 1e-300, 0), ("actuator_lag", 1e-300, 1), ("stop_stiffness", 1e12, 0)],
)
def test_parameters_that_would_hang_the_step_are_refused_at_initialization(plant, log, name, value, integrator):
    """Passive dynamics stiffer than the smallest substep are refused; leg
    friction only under RK4 (integrator 1): the exponential method solves
    it exactly (test_leg_friction_beyond_rk4s_reach_steps)."""
    fmu = started(plant, log)
    fmu.setInteger([plant.vr["integrator"]], [integrator])
    fmu.setReal([plant.vr[name]], [value])
    fmu.enterInitializationMode()
    expect_error(log, fmu.exitInitializationMode, f"parameter '{name}'", "substep")
    fmu.freeInstance()


def test_leg_friction_beyond_rk4s_reach_steps(plant, log):
    fmu = started(plant, log)
    fmu.setReal([plant.vr["leg_friction"]], [1e8])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    p = plant.vrs("p", 3)
    before = fmu.getReal(p)
    for k in range(10):
        fmu.doStep(k * 1e-3, 1e-3)
    after = fmu.getReal(p)
    assert all(math.isfinite(x) for x in after)
    assert max(abs(a - b) for a, b in zip(after, before)) < 1e-6  # the legs barely move against 1e8 N s/m
    fmu.freeInstance()


@pytest.mark.parametrize("which", ["plant", "controller", "base", "ship", "ship_deck"])
def test_every_number_beyond_its_physical_range_is_refused_at_the_set(which, plant, controller, base, ship, ship_deck, log):
    """1e300, -1e300 and a value just past each bound, for every Real and
    Integer parameter and input (Kp = 1e300, a negative gain, a 1e-30 kg
    platform, max_substep = 1e-12 ...): refused with the variable and its
    range named, nothing stored, and the instance initializes and steps."""
    u = {"plant": plant, "controller": controller, "base": base, "ship": ship, "ship_deck": ship_deck}[which]
    fmu = started(u, log)
    settable = [v for v in u.md.modelVariables if v.causality in ("parameter", "input") and v.type in ("Real", "Integer")]
    assert settable and all(v.min is not None and v.max is not None for v in settable)
    for v in settable:
        lo, hi = float(v.min), float(v.max)
        if v.type == "Real":
            bad = [1e300, -1e300, hi + max(abs(hi), 1.0) * 1e-6, lo - max(abs(lo), 1.0) * 1e-6]
            setter = fmu.setReal
        else:
            bad = [x for x in (int(hi) + 1, int(lo) - 1) if -2**31 <= x < 2**31]
            setter = fmu.setInteger
        for x in bad:
            log.messages.clear()
            expect_error(log, lambda: setter([v.valueReference], [x]), f"'{v.name}'", "outside")
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 1e-3)  # nothing was stored, nothing was lost
    fmu.freeInstance()


@pytest.mark.parametrize(
    "which,name,value",
    [
        ("plant", "base_p[3]", -1e300),
        ("plant", "base_v[1]", 1e4),
        ("plant", "leg_force[2]", 1e300),
        ("controller", "p[1]", 1e300),
        ("controller", "base_p[1]", 1e300),
        ("controller", "q[1]", 5.0),
    ],
)
def test_inputs_beyond_physical_bounds_are_refused_by_name(which, name, value, plant, controller, log):
    u = {"plant": plant, "controller": controller}[which]
    fmu = started(u, log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    expect_error(log, lambda: fmu.setReal([u.vr[name]], [value]), f"'{name}'", "outside")
    fmu.doStep(0.0, 1e-3)  # nothing was set, nothing was lost
    fmu.freeInstance()


def test_an_end_stop_episode_warns_once(plant, log):
    # No leg force: the platform sinks onto its lower end stops and stays there.
    fmu = started(plant, log)
    fmu.setReal(plant.vrs("leg_force", 6), [0.0] * 6)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    for k in range(2000):
        fmu.doStep(k * 1e-3, 1e-3)
    warnings = [m for st, _, m in log.messages if st == 1]
    stops = [m for m in warnings if "beyond its stroke" in m]
    assert len(stops) == 1, warnings
    assert "fmi2DoStep" in stops[0] and "end stop acts" in stops[0]
    fmu.freeInstance()


def test_the_nominal_ride_warns_nothing(plant, log):
    fmu = started(plant, log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    legs = plant.vrs("leg_force", 6)
    for k in range(500):
        fmu.setReal(legs, [2.233] * 6)  # about the gravity compensation at home
        fmu.doStep(k * 1e-3, 1e-3)
    assert not [m for st, _, m in log.messages if st == 1]
    fmu.freeInstance()


def test_unknown_value_reference(plant, log):
    fmu = started(plant, log)
    expect_error(log, lambda: fmu.setReal([99999], [1.0]), "unknown value reference 99999")
    expect_error(log, lambda: fmu.getReal([99999]), "unknown value reference 99999")
    fmu.freeInstance()


def test_nan_input_is_rejected_and_not_stored(plant, log):
    fmu = started(plant, log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    vr = plant.vr["leg_force[2]"]
    expect_error(log, lambda: fmu.setReal([vr], [math.nan]), "leg_force[2]", "not a finite number")
    expect_error(log, lambda: fmu.setReal([plant.vr["base_p[1]"]], [math.inf]), "base_p[1]")
    # The rejected values were not stored and the instance goes on.
    assert fmu.getReal([vr]) == [float(plant.var["leg_force[2]"].start)]
    fmu.setReal([vr], [1.0])
    fmu.doStep(0.0, 1e-3)
    fmu.freeInstance()


def test_negative_and_zero_step_size(plant, log):
    for h in (-1e-3, 0.0):
        fmu = started(plant, log)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        expect_error(log, lambda: fmu.doStep(0.0, h), "communicationStepSize")
        fmu.freeInstance()


@pytest.mark.parametrize(
    "name,value,words",
    [
        ("m", -1.0, ["'m'", "positive"]),
        ("I_xx", -1e-4, ["I_xx"]),
        ("leg_friction", -5.0, ["leg_friction"]),
        ("stroke_max", 0.15, ["stroke"]),
    ],
)
def test_out_of_range_parameters(plant, log, name, value, words):
    fmu = started(plant, log)
    try:
        fmu.setReal([plant.vr[name]], [value])
    except FMICallException:
        # Rejected at once (min/max of the modelDescription); the log names it.
        assert name in log.text() and "outside" in log.text()
        fmu.freeInstance()
        return
    fmu.enterInitializationMode()
    expect_error(log, fmu.exitInitializationMode, *words)
    # Nothing lost: still in initialization mode, the parameter can be fixed.
    fmu.setReal([plant.vr[name]], [plant.var[name].start and float(plant.var[name].start)])
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 1e-3)
    fmu.freeInstance()


def test_singular_geometry(plant, log):
    fmu = started(plant, log)
    fmu.setReal([plant.vr["r_T"], plant.vr["phi_T"]], [0.2, math.pi / 4])
    fmu.enterInitializationMode()
    expect_error(log, fmu.exitInitializationMode, "singular geometry")
    fmu.freeInstance()


def test_fixed_parameter_after_initialization(plant, log):
    fmu = started(plant, log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    expect_error(log, lambda: fmu.setReal([plant.vr["m"]], [2.0]), "'m'", "fixed parameter")
    fmu.freeInstance()


def test_setting_an_output_is_refused(plant, log):
    fmu = started(plant, log)
    expect_error(log, lambda: fmu.setReal([plant.vr["p[1]"]], [1.0]), "'p[1]'", "cannot be set")
    fmu.freeInstance()


def test_model_exchange_calls_are_errors(plant, log):
    fmu = started(plant, log)
    from ctypes import c_int, c_void_p

    f = fmu.dll.fmi2EnterEventMode
    f.argtypes, f.restype = [c_void_p], c_int
    status = f(fmu.component)
    assert status == FMI2_ERROR
    assert "Co-Simulation only" in log.text()
    fmu.freeInstance()


def test_unknown_guid_is_refused(plant, log):
    from fmpy.fmi2 import FMU2Slave

    fmu = FMU2Slave(guid="{not-ours}", unzipDirectory=plant.dir, modelIdentifier="StewartPlatform", instanceName="x")
    with pytest.raises(Exception):
        fmu.instantiate(callbacks=log.callbacks)
    assert "unknown GUID" in log.text()
    fmu.freeLibrary()


def test_a_null_empty_or_blank_instance_name_is_refused(plant, log):
    import pathlib
    from ctypes import byref

    from fmpy.fmi2 import FMU2Slave, fmi2CoSimulation

    fmu = FMU2Slave(guid=plant.md.guid, unzipDirectory=plant.dir, modelIdentifier="StewartPlatform", instanceName="x")
    resources = pathlib.Path(plant.dir, "resources").as_uri().encode()
    for name in (None, b"", b" \t "):
        c = fmu.fmi2Instantiate(name, fmi2CoSimulation, plant.md.guid.encode(), resources, byref(log.callbacks), 0, 0)
        assert not c, f"instanceName {name!r} was accepted"
    said = log.text()
    assert "instanceName is NULL" in said and "instanceName is empty or blank" in said
    fmu.freeLibrary()


def drive(fmu, plant, t0, steps, h=1e-3):
    legs = plant.vrs("leg_force", 6)
    ext = plant.vrs("torque_ext", 3)
    out = plant.vrs("p", 3) + plant.vrs("q", 4) + plant.vrs("w", 3) + plant.vrs("p_meas", 3)
    ys = []
    for k in range(steps):
        t = t0 + k * h
        fmu.setReal(legs, [2.7 + 0.3 * math.sin(7 * t + i) for i in range(6)])
        fmu.setReal(ext, [1e-4 * math.cos(3 * t), 0.0, 5e-5])
        fmu.doStep(t, h)
        ys.append(fmu.getReal(out))
    return ys


@pytest.mark.parametrize("noise", [0, 1])
def test_state_restored_into_a_fresh_instance_is_bit_exact(plant, log, noise):
    a = started(plant, log, "a")
    a.setInteger([plant.vr["sensor_noise"]], [noise])
    a.enterInitializationMode()
    a.exitInitializationMode()
    drive(a, plant, 0.0, 300)
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    a.freeFMUstate(state)
    ref = drive(a, plant, 0.3, 300)

    b = started(plant, log, "b")
    b.setInteger([plant.vr["sensor_noise"]], [noise])
    restored = b.deSerializeFMUstate(blob)
    b.setFMUstate(restored)
    b.freeFMUstate(restored)
    again = drive(b, plant, 0.3, 300)
    assert again == ref  # exact float equality, bit for bit
    a.freeInstance()
    b.freeInstance()


@pytest.mark.parametrize("which", ["plant", "base", "controller"])
def test_every_corrupted_byte_of_a_serialized_state_is_refused(which, plant, base, controller, log):
    u = {"plant": plant, "base": base, "controller": controller}[which]
    a = started(u, log, "a")
    a.enterInitializationMode()
    a.exitInitializationMode()
    a.doStep(0.0, 1e-3)
    state = a.getFMUstate()
    blob = bytes(a.serializeFMUstate(state))
    a.freeFMUstate(state)
    refused = 0
    for i in range(len(blob)):
        bad = bytearray(blob)
        bad[i] ^= 1 << (i % 8)
        log.messages.clear()
        with pytest.raises(FMICallException) as e:
            a.deSerializeFMUstate(bytes(bad))
        assert e.value.status == FMI2_ERROR
        assert "corrupt" in log.text() or "magic" in log.text(), log.text()
        refused += 1
    assert refused == len(blob)
    # Nothing was lost: the intact state still restores and the instance steps on.
    good = a.deSerializeFMUstate(blob)
    a.setFMUstate(good)
    a.freeFMUstate(good)
    a.doStep(1e-3, 1e-3)
    a.freeInstance()


def test_state_rollback_in_the_same_instance(plant, log):
    a = started(plant, log)
    a.enterInitializationMode()
    a.exitInitializationMode()
    drive(a, plant, 0.0, 100)
    s = a.getFMUstate()
    first = drive(a, plant, 0.1, 100)
    a.setFMUstate(s)
    second = drive(a, plant, 0.1, 100)
    a.freeFMUstate(s)
    assert first == second
    a.freeInstance()


def initialized_controller(controller, log, params):
    fmu = started(controller, log)
    for k, v in params.items():
        if controller.var[k].type == "Integer":
            fmu.setInteger([controller.vr[k]], [v])
        else:
            fmu.setReal([controller.vr[k]], [v])
    fmu.enterInitializationMode()
    return fmu


def test_controller_rejects_violated_l2_conditions(controller, log):
    fmu = initialized_controller(controller, log, {"rho1": 5.0})
    expect_error(log, fmu.exitInitializationMode, "(4.39b)")
    fmu.freeInstance()


def test_controller_reports_an_infeasible_lmi(controller, log):
    fmu = initialized_controller(controller, log, {"design_friction": 0.0, "trans_radius": 0.5, "trans_centre": 1.0, "trans_xi": 0.9})
    expect_error(log, fmu.exitInitializationMode, "translational synthesis")
    fmu.freeInstance()


def test_controller_refuses_a_singular_stance(controller, log):
    fmu = initialized_controller(controller, log, {"mode": 2, "r_T": 0.2, "phi_T": math.pi / 4})
    expect_error(log, fmu.exitInitializationMode, "singular stance")
    fmu.freeInstance()


def test_controller_reports_its_design(controller, log):
    fmu = initialized_controller(controller, log, {})
    fmu.exitInitializationMode()
    mu, slowest, solve = fmu.getReal([controller.vr[n] for n in ("mu", "slowest_pole", "solve_time")])
    assert mu > 0 and slowest < -1.0 and solve > 0
    fmu.freeInstance()


@pytest.mark.parametrize("wire_twist,expected", [(True, 0), (False, 1)])
def test_a_deck_pose_wired_without_its_velocity_warns_once(plant, base, log, wire_twist, expected):
    """The known wiring trap: a master wiring only base_p and base_rpy leaves
    base_v and base_w at 0 and the legs' friction blind to the deck. The
    plant compares them with the change of the pose and warns once."""
    fmu = started(plant, log, "plant")
    deck = base.slave("deck")
    deck.instantiate()
    deck.setupExperiment(startTime=0.0)
    for f in (fmu, deck):
        f.enterInitializationMode()
    pose = [f"base_{k}[{i}]" for k in ("p", "rpy") for i in (1, 2, 3)]
    names = pose + ([f"base_{k}[{i}]" for k in ("v", "w") for i in (1, 2, 3)] if wire_twist else [])
    src, dst = [base.vr[n] for n in names], [plant.vr[n] for n in names]
    statuses = []
    for k in range(3000):
        t = k * 1e-3
        fmu.setReal(dst, deck.getReal(src))
        if k == 0:
            for f in (fmu, deck):
                f.exitInitializationMode()
        statuses.append(fmu.fmi2DoStep(fmu.component, t, 1e-3, 1))
        deck.doStep(t, 1e-3)
    twist_warnings = [m for st, _, m in log.messages if st == 1 and "velocity inputs disagree" in m]
    assert len(twist_warnings) == expected, twist_warnings
    if expected:
        assert "base_v gives 0.0000 m/s" in twist_warnings[0]
    for f in (fmu, deck):
        f.terminate()
        f.freeInstance()


def test_a_communication_step_the_design_is_not_certified_for_is_refused(controller, log):
    """The design is certified at communication_step under ordered and
    Jacobi exchange: a step at which the sampled loop is unstable (0.2 s) is
    refused at initialization, naming the parameter; a doStep of such a size
    is refused before anything changes, naming the largest step that is
    certified, and that step runs."""
    fmu = started(controller, log)
    fmu.setReal([controller.vr["communication_step"]], [0.2])
    fmu.enterInitializationMode()
    expect_error(log, fmu.exitInitializationMode, "parameter 'communication_step'", "not certified", "Jacobi")
    fmu.setReal([controller.vr["communication_step"]], [1e-3])
    fmu.exitInitializationMode()
    ordered, jacobi = fmu.getReal([controller.vr["sampled_radius_ordered"], controller.vr["sampled_radius_jacobi"]])
    assert 0.99 < ordered < 1.0 and 0.99 < jacobi < 1.0, (ordered, jacobi)
    legs = controller.vrs("leg_force", 6)
    before = fmu.getReal(legs)
    log.messages.clear()
    # fmpy's default step for a 20 s experiment (32 ms): refused, and the
    # message names the largest step the design holds at, which then runs.
    expect_error(log, lambda: fmu.doStep(0.0, 0.032), "communicationStepSize 0.032 s", "not certified",
                 "the largest step this design is certified for is")
    largest = float(log.text().split("the largest step this design is certified for is ")[1].split(" s")[0])
    assert 1e-3 < largest < 0.032, largest
    assert fmu.getReal(legs) == before
    fmu.doStep(0.0, largest)
    fmu.doStep(largest, 1e-3)
    fmu.freeInstance()


def test_a_disturbance_observer_the_envelope_does_not_certify_is_refused(controller, log):
    """The disturbance observer is part of the certified sampled loop: on
    the default envelope (20 ms of actuator lag) 20 rad/s is refused at
    initialization, naming the parameter, the corner and the largest
    bandwidth that is certified; that bandwidth then initializes, and with
    a 5 ms envelope 20 rad/s does."""
    fmu = started(controller, log)
    fmu.setReal([controller.vr["observer_bandwidth"]], [20.0])
    fmu.enterInitializationMode()
    expect_error(log, fmu.exitInitializationMode, "parameter 'communication_step'", "actuator lag 0.02 s", "observer_bandwidth up to")
    message = [m for st, _, m in log.messages if "observer_bandwidth up to" in m][0]
    largest = float(message.split("observer_bandwidth up to ")[1].split(" rad/s")[0])
    assert 1.0 < largest < 20.0, message
    fmu.freeInstance()
    for settings in ({"observer_bandwidth": largest}, {"observer_bandwidth": 20.0, "envelope_lag": 0.005}):
        fmu = started(controller, log, name="certified")
        fmu.setReal([controller.vr[k] for k in settings], list(settings.values()))
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 1e-3)
        estimate = fmu.getReal(controller.vrs("disturbance_force", 3) + controller.vrs("disturbance_torque", 3))
        assert all(math.isfinite(x) for x in estimate), estimate
        fmu.terminate()
        fmu.freeInstance()


def test_scheduled_resonators_are_refused_where_they_are_not_certified(controller, log):
    """resonator_range: on the friction-aware design (which schedules no
    gains) it is refused naming the parameter; a range of 3 on the default
    envelope (20 ms of lag) is refused by the sampled certificate naming the
    share of the range where it fails; a range of 2 initializes, steps and
    reports its resonator frequency (sigma_r on a still deck)."""
    fmu = started(controller, log)
    fmu.setReal([controller.vr["resonator_range"]], [2.0])
    fmu.setInteger([controller.vr["design"]], [1])
    fmu.enterInitializationMode()
    expect_error(log, fmu.exitInitializationMode, "resonator_range", "robust design")
    fmu.freeInstance()
    fmu = started(controller, log, name="wide")
    fmu.setReal([controller.vr["resonator_range"]], [3.0])
    fmu.enterInitializationMode()
    expect_error(log, fmu.exitInitializationMode, "parameter 'communication_step'", "times sigma_r")
    fmu.freeInstance()
    fmu = started(controller, log, name="certified")
    fmu.setReal([controller.vr["resonator_range"]], [2.0])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 1e-3)
    [frequency] = fmu.getReal([controller.vr["resonator_frequency"]])
    assert abs(frequency - 0.4 * math.pi) < 1e-12, frequency
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("which", ["base", "ship", "ship_deck"])
def test_the_motion_fmus_refuse_a_step_past_their_bounds_and_lose_nothing(which, base, ship, ship_deck, log):
    u = {"base": base, "ship": ship, "ship_deck": ship_deck}[which]
    fmu = started(u, log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 1e-3)
    before = fmu.getReal([0])
    expect_error(log, lambda: fmu.doStep(1e-3, 1e300), "fmi2DoStep", "time horizon", "the step was not taken")
    assert fmu.getReal([0]) == before
    fmu.doStep(1e-3, 1e-3)
    fmu.freeInstance()


def test_a_state_is_freed_only_by_the_instance_that_made_it(plant, controller, log):
    a = started(plant, log, "a")
    b = started(plant, log, "b")
    other = started(controller, log, "controller")
    for fmu in (a, b):
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    state = a.getFMUstate()
    # Another FMU's library and another instance of the same FMU both refuse
    # to free it; its owner then restores and frees it.
    expect_error(log, lambda: other.freeFMUstate(state), "fmi2FreeFMUstate", "not a live state of this FMU")
    expect_error(log, lambda: b.freeFMUstate(state), "fmi2FreeFMUstate", "another instance")
    a.doStep(0.0, 1e-3)
    a.setFMUstate(state)
    a.freeFMUstate(state)
    for fmu in (a, b, other):
        fmu.freeInstance()


@pytest.mark.parametrize("bandwidth, step", [(1e-6, 1e-3), (1e-300, 1e-3), (1e-5, 1.01e-6)])
def test_an_observer_too_slow_for_the_step_is_refused_at_once(controller, log, bandwidth, step):
    """An observer_bandwidth inside its range but too slow to be certified
    at the communication step (these once kept fmi2ExitInitializationMode,
    and a fmi2GetReal in initialization mode, spinning for good) is refused
    by name within a second, in both calls; a bandwidth the message offers
    then initializes."""
    import time
    fmu = started(controller, log)
    fmu.setReal([controller.vr["observer_bandwidth"], controller.vr["communication_step"]], [bandwidth, step])
    fmu.enterInitializationMode()
    for call in (lambda: fmu.getReal([controller.vr["leg_force[1]"]]), fmu.exitInitializationMode):
        log.messages.clear()
        t = time.perf_counter()
        expect_error(log, call, "observer_bandwidth", "rad/s is too slow", "at least")
        assert time.perf_counter() - t < 1.0
    message = [m for _, _, m in log.messages if "at least" in m][0]
    least = float(message.split("at least ")[1].split(" rad/s")[0])
    assert least >= 1e-6 / step
    fmu.freeInstance()
    if step == 1e-3:
        fmu = started(controller, log, "least")
        fmu.setReal([controller.vr["observer_bandwidth"]], [least])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        fmu.doStep(0.0, 1e-3)
        fmu.freeInstance()


def real_offset(blob, vr):
    """Byte offset of Real `vr` in a serialized state (the layout in
    crates/fmi2-export/src/snapshot.rs: magic, version, two texts with
    their lengths, the instance state, the time, the Reals' count)."""
    import struct
    at = 10
    for _ in range(2):
        (n,) = struct.unpack_from("<Q", blob, at)
        at += 8 + n
    return at + 1 + 8 + 8 + 8 * vr


def resealed(body):
    import struct
    import zlib
    return bytes(body) + struct.pack("<I", zlib.crc32(bytes(body)))


def test_a_state_edited_with_its_crc_recomputed_meets_initializations_checks(controller, log):
    """A restore re-checks what initialization checks: a serialized
    controller state whose observer_bandwidth was edited to 5.3e-315 (its
    CRC recomputed, so only the model's own checks can find it) is refused
    by name within a second (it once spun for over 90 s); one whose
    design_friction was edited under its carried design is refused by the
    design's checksum; a clean edit of feedforward_lead restores; the
    instance keeps its state through every refusal."""
    import struct
    import time
    fmu = started(controller, log)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 1e-3)
    state = fmu.getFMUstate()
    blob = bytes(fmu.serializeFMUstate(state))[:-4]
    fmu.freeFMUstate(state)
    legs = controller.vrs("leg_force", 6)
    before = fmu.getReal(legs)
    for name, value, words in [
        ("observer_bandwidth", 5.3e-315, ["observer_bandwidth 5.3e-315 rad/s is too slow"]),  # noqa: E501
        ("design_friction", 49.0, ["the design in the controller state", "other design parameters"]),
    ]:
        body = bytearray(blob)
        struct.pack_into("<d", body, real_offset(blob, controller.vr[name]), value)
        edited = fmu.deSerializeFMUstate(resealed(body))
        log.messages.clear()
        t = time.perf_counter()
        expect_error(log, lambda: fmu.setFMUstate(edited), *words)
        assert time.perf_counter() - t < 1.0
        fmu.freeFMUstate(edited)
        assert fmu.getReal(legs) == before
    body = bytearray(blob)
    struct.pack_into("<d", body, real_offset(blob, controller.vr["feedforward_lead"]), 0.5)
    edited = fmu.deSerializeFMUstate(resealed(body))
    fmu.setFMUstate(edited)
    fmu.freeFMUstate(edited)
    assert fmu.getReal([controller.vr["feedforward_lead"]]) == [0.5]
    fmu.doStep(1e-3, 1e-3)
    fmu.freeInstance()
