"""Plant driven by BaseMotion in an fmpy FMU2Slave loop, with leg forces that
compensate gravity through the current Jacobian, computed here in numpy
independently of the Rust code (eqs. 3.1-3.6)."""

import math

import numpy as np


def rot_rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def joints(radius, gap):
    """(3.1)-(3.2) with the symmetric pairing of docs/dissertation.md, note 16."""
    out = []
    for i in range(1, 7):
        a = i * math.pi / 3 - gap / 2 if i % 2 else out[-1][1] + gap
        out.append((radius, a))
    return np.array([[r * math.cos(a), r * math.sin(a), 0.0] for r, a in out])


TOP = joints(0.125, math.pi / 2)
BOTTOM = joints(0.2, math.pi / 4)


def top_jacobian(p, rpy, bp, brpy):
    """Rows [n_i, R_T T_i x n_i] of (3.4)."""
    rt, rb = rot_rpy(*rpy), rot_rpy(*brpy)
    jt = np.zeros((6, 6))
    for i in range(6):
        arm = rt @ TOP[i]
        leg = arm + p - (rb @ BOTTOM[i] + bp)
        n = leg / np.linalg.norm(leg)
        jt[i, :3] = n
        jt[i, 3:] = np.cross(arm, n)
    return jt


def gravity_forces(p, rpy, bp, brpy, mass=1.36, g=9.85):
    jt = top_jacobian(p, rpy, bp, brpy)
    return np.linalg.solve(jt.T, np.array([0, 0, mass * g, 0, 0, 0]))


def test_the_jacobians_singular_values_follow_the_state_and_the_inputs(plant):
    """jacobian_sigma_min and jacobian_condition are computed only when read;
    read after a step and after the deck pose input changes (no step
    between), they are numpy's SVD of (3.4) at the pose of that moment."""
    fmu = plant.slave("sv")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    base = [f"base_{k}[{i}]" for k in ("p", "rpy") for i in (1, 2, 3)]
    pose_vr = plant.vrs("p", 3) + plant.vrs("rpy", 3)
    sv_vr = [plant.vr["jacobian_sigma_min"], plant.vr["jacobian_condition"]]

    def expected(deck):
        y = fmu.getReal(pose_vr)
        s = np.linalg.svd(top_jacobian(np.array(y[:3]), y[3:], np.array(deck[:3]), deck[3:]), compute_uv=False)
        return [s.min(), s.max() / s.min()]

    for k, deck in enumerate([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.01, -0.02, 0.015, 0.05, -0.08, 0.1], [-0.02, 0.01, -0.01, -0.1, 0.06, -0.05]]):
        fmu.setReal([plant.vr[n] for n in base], deck)
        assert np.allclose(fmu.getReal(sv_vr), expected(deck), rtol=1e-9), f"after the input change {k}"
        fmu.doStep(k * 0.01, 0.01)
        assert np.allclose(fmu.getReal(sv_vr), expected(deck), rtol=1e-9), f"after the step {k}"
    fmu.terminate()
    fmu.freeInstance()


def run(plant, base, seconds=10.0, h=1e-3):
    p_fmu, b_fmu = plant.slave("plant"), base.slave("deck")
    for f in (p_fmu, b_fmu):
        f.instantiate()
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
    names = [f"base_{k}[{i}]" for k in ("p", "rpy", "v", "w") for i in (1, 2, 3)]
    src, dst = [base.vr[n] for n in names], [plant.vr[n] for n in names]
    legs = plant.vrs("leg_force", 6)
    out_vr = plant.vrs("p", 3) + plant.vrs("rpy", 3) + plant.vrs("leg_length", 6)
    rows = []
    n = int(round(seconds / h))
    for k in range(n + 1):
        t = k * h
        deck = b_fmu.getReal(src)
        p_fmu.setReal(dst, deck)
        y = p_fmu.getReal(out_vr)
        f = gravity_forces(np.array(y[0:3]), y[3:6], np.array(deck[0:3]), deck[3:6])
        p_fmu.setReal(legs, list(f))
        if k == 0:
            b_fmu.exitInitializationMode()
            p_fmu.exitInitializationMode()
        rows.append((t, y, deck))
        if k < n:
            b_fmu.doStep(t, h)
            p_fmu.doStep(t, h)
    for f in (p_fmu, b_fmu):
        f.terminate()
        f.freeInstance()
    return rows


def test_plant_rides_with_the_deck(plant, base):
    rows = run(plant, base)
    t0, y0, d0 = rows[0]
    rb0 = rot_rpy(*d0[3:6])
    p_rel = rb0.T @ (np.array(y0[0:3]) - np.array(d0[0:3]))
    worst, moved = 0.0, 0.0
    for _, y, d in rows:
        p_ref = np.array(d[0:3]) + rot_rpy(*d[3:6]) @ p_rel
        worst = max(worst, np.linalg.norm(np.array(y[0:3]) - p_ref))
        moved = max(moved, np.linalg.norm(np.array(y[0:3]) - np.array(y0[0:3])))
        assert all(0.14 < l < 0.27 for l in y[6:12])
    print(f"fmpy loop, 10 s of (5.4): moved {moved * 1e3:.1f} mm, off the locked-leg ride {worst * 1e3:.2f} mm")
    assert moved > 0.02
    assert worst < 0.15 * moved
