"""Plant + controller + BaseMotion (or ShipMotion -> ShipDeck) in an fmpy
FMU2Slave loop at 1 ms.

Order per step: ship outputs -> deck adapter inputs (with a ship); deck
outputs -> plant deck inputs and controller deck inputs; plant outputs ->
controller measurements and the legs' lengths, rates and forces; controller leg forces
(direct feedthrough) -> plant; then doStep on all three."""

import numpy as np

from conftest import BASE, CONTROLLER, PLANT, SHIP, SHIP_DECK, Unpacked

COG = [f"cog_{b}[{i}]" for b in ("position_ned", "rpy", "velocity_body", "angular_velocity_body", "acceleration_body", "angular_acceleration_body") for i in (1, 2, 3)]

MEASURED = [f"{b}[{i}]" for b, n in (("p", 3), ("q", 4), ("v", 3), ("w", 3)) for i in range(1, n + 1)]
DECK = [f"base_{b}[{i}]" for b in ("p", "rpy") for i in (1, 2, 3)]
DECK_PLANT = DECK + [f"base_{b}[{i}]" for b in ("v", "w") for i in (1, 2, 3)]
LEGS = [f"leg_force[{i}]" for i in range(1, 7)]
LENGTHS = [f"leg_length[{i}]" for i in range(1, 7)]
# The legs' own sensors, for the controller's friction estimate.
LEG_SENSORS = [f"leg_{b}[{i}]" for b in ("length", "rate", "force_applied", "force_total") for i in range(1, 7)]


def _start(u, name, params):
    f = u.slave(name)
    f.instantiate()
    f.setupExperiment(startTime=0.0)
    reals = {k: v for k, v in params.items() if u.var[k].type == "Real"}
    ints = {k: v for k, v in params.items() if u.var[k].type == "Integer"}
    if reals:
        f.setReal([u.vr[k] for k in reals], list(reals.values()))
    if ints:
        f.setInteger([u.vr[k] for k in ints], list(ints.values()))
    f.enterInitializationMode()
    return f


def run(seconds=20.0, h=1e-3, plant=None, controller=None, deck=None, measured=False, ship=None, ship_deck=None):
    """Returns (t, p (n,3), rpy (n,3), leg forces (n,6), controller inputs (n,13)).

    `measured`: feed the controller the plant's sensor outputs p_meas, q_meas,
    v_meas, w_meas (switch the noise on with plant={"sensor_noise": 1})
    instead of the true p, q, v, w. `ship`: ShipMotion's parameters, with
    ShipDeck (parameters `ship_deck`) in BaseMotion's place."""
    deck_fmu = BASE if ship is None else SHIP_DECK
    units = [Unpacked(str(x)) for x in (PLANT, CONTROLLER, deck_fmu)]
    pu, cu, bu = units
    try:
        pf = _start(pu, "plant", plant or {})
        cf = _start(cu, "controller", controller or {})
        bf = _start(bu, "deck", (deck or {}) if ship is None else (ship_deck or {}))
        vr = lambda u, names: [u.vr[n] for n in names]
        sf = None
        if ship is not None:
            su = Unpacked(str(SHIP))
            units.append(su)
            sf = _start(su, "ship", ship)
            s_out, d_in = vr(su, COG), vr(bu, COG)
        b_out, p_deck = vr(bu, DECK_PLANT), vr(pu, DECK_PLANT)
        c_deck, b_deck = vr(cu, DECK_PLANT), vr(bu, DECK_PLANT)
        sensed = [n.replace("[", "_meas[") for n in MEASURED] if measured else MEASURED
        p_meas, c_meas = vr(pu, sensed), vr(cu, MEASURED)
        p_true = vr(pu, ["p[1]", "p[2]", "p[3]"])
        c_legs, p_legs = vr(cu, LEGS), vr(pu, LEGS)
        p_len, c_len = vr(pu, LEG_SENSORS), vr(cu, LEG_SENSORS)
        wrench = [f"deck_{b}[{i}]" for b in ("force", "torque") for i in (1, 2, 3)]
        p_wrench, d_wrench = vr(pu, wrench), (vr(bu, wrench) if ship is not None else [])
        p_rpy = vr(pu, ["rpy[1]", "rpy[2]", "rpy[3]"])
        n = int(round(seconds / h))
        ts, ps, rs, fs, ys = [], [], [], [], []
        for k in range(n + 1):
            t = k * h
            if sf is not None:
                bf.setReal(d_in, sf.getReal(s_out))
            d = bf.getReal(b_out)
            pf.setReal(p_deck, d)
            cf.setReal(c_deck, bf.getReal(b_deck))
            y = pf.getReal(p_meas)
            cf.setReal(c_meas, y)
            cf.setReal(c_len, pf.getReal(p_len))
            f = cf.getReal(c_legs)
            pf.setReal(p_legs, f)
            if d_wrench:
                bf.setReal(d_wrench, pf.getReal(p_wrench))
            everyone = [x for x in (sf, bf, pf, cf) if x is not None]
            if k == 0:
                for x in everyone:
                    x.exitInitializationMode()
            ts.append(t)
            ps.append(pf.getReal(p_true))
            rs.append(pf.getReal(p_rpy))
            fs.append(f)
            ys.append(y)
            if k < n:
                for x in everyone:
                    x.doStep(t, h)
        for x in everyone:
            x.terminate()
            x.freeInstance()
        return np.array(ts), np.array(ps), np.array(rs), np.array(fs), np.array(ys)
    finally:
        for u in units:
            u.close()


def steady_state_error(t, p, rpy, home=(0.0, 0.0, 0.18), t0=10.0):
    """RMS and max position (m) and attitude (rad) errors for t >= t0."""
    m = t >= t0
    ep = np.linalg.norm(p[m] - np.array(home), axis=1)
    ea = np.linalg.norm(rpy[m], axis=1)
    return dict(pos_rms=float(np.sqrt(np.mean(ep**2))), pos_max=float(ep.max()), att_rms=float(np.sqrt(np.mean(ea**2))), att_max=float(ea.max()))
