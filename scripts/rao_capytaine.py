"""Regenerates data/rao/generic_vessel.csv, the ship-motion FMU's default RAO
table, with the boundary element solver Capytaine (linear potential flow).

The vessel is a generic offshore vessel idealised as a box hull: length 80 m,
beam 18 m, draught 6 m (the main dimensions of a mid-size offshore supply or
walk-to-work vessel), centre of gravity 6.5 m above the keel on the centre
line amidships (GM = 1.0 m in closed form, 0.94 m from the meshed waterplane), radii of gyration 0.35 B (roll), 0.25 L (pitch)
and 0.26 L (yaw), deep water, zero forward speed (station keeping, as a vessel
that runs a motion-compensated gangway does). Potential flow has no viscous
roll damping: 5 % of the critical roll damping is added, a usual figure for a
hull with bilge keels.

The table's conventions are those docs/ship.md documents (section "RAO tables"):
ship axes of Fossen (x forward, y starboard, z down) at the centre of
gravity; wave heading = the direction the waves travel toward, measured from
the bow toward starboard (0 following seas, 90 waves travelling toward
starboard, i.e. coming from port, 180 head seas); response
x_j(t) = amp_j * a * cos(w t + phi + phase_j) for a wave whose elevation (up)
at the centre of gravity is a * cos(w t + phi); rotations in rad per metre of
wave amplitude.

Capytaine works in x forward, y port, z up, measures the wave direction
counterclockwise from x and uses the time factor exp(-i w t). So
beta_capytaine = -heading, sway, heave, pitch and yaw change sign, and
phase = -arg(X).

Run: python scripts/rao_capytaine.py [output.csv]   (pip install capytaine==3.0.0)
"""

import sys

import capytaine as cpt
import numpy as np
import xarray as xr

RHO, G = 1025.0, 9.81
LENGTH, BEAM, DRAUGHT, KG = 80.0, 18.0, 6.0, 6.5
RADII = (0.35 * BEAM, 0.25 * LENGTH, 0.26 * LENGTH)
ROLL_DAMPING_RATIO = 0.05
OMEGAS = np.round(np.arange(0.10, 2.5001, 0.025), 4)
HEADINGS = np.arange(0.0, 180.1, 15.0)
PANEL = 1.25
# Capytaine (y port, z up) to Fossen (y starboard, z down).
SIGN = np.array([1.0, -1.0, -1.0, 1.0, -1.0, -1.0])
DOFS = ["surge", "sway", "heave", "roll", "pitch", "yaw"]


def vessel():
    cog = np.array([0.0, 0.0, KG - DRAUGHT])
    nx, ny, nz = (int(round(s / PANEL)) for s in (LENGTH, BEAM, DRAUGHT))
    hull = cpt.mesh_parallelepiped(
        size=(LENGTH, BEAM, DRAUGHT),
        center=(0.0, 0.0, -DRAUGHT / 2),
        resolution=(nx, ny, nz),
        missing_sides={"top"},
    )
    # A lid on the waterplane, slightly below it, removes the irregular
    # frequencies (the first near 1.5 rad/s for this hull). Capytaine 3.0's
    # mesh_rectangle lays its first size along y.
    lid = cpt.mesh_rectangle(
        size=(BEAM, LENGTH), center=(0.0, 0.0, -0.05), resolution=(ny, nx), normal=(0.0, 0.0, -1.0)
    )
    spans = lid.vertices.max(axis=0) - lid.vertices.min(axis=0)
    assert np.allclose(spans[:2], (LENGTH, BEAM)), f"lid spans {spans}"
    mass = RHO * LENGTH * BEAM * DRAUGHT
    body = cpt.FloatingBody(
        mesh=hull,
        lid_mesh=lid,
        dofs=cpt.rigid_body_dofs(rotation_center=cog),
        center_of_mass=cog,
        mass=mass,
        name="generic_vessel",
    )
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    inertia = np.diag([mass, mass, mass] + [mass * r**2 for r in RADII])
    body.inertia_matrix = body.add_dofs_labels_to_matrix(inertia)
    return body


def roll_damping(data, body):
    """5 % of critical roll damping at the undamped roll natural frequency."""
    c44 = float(body.hydrostatic_stiffness.sel(influenced_dof="Roll", radiating_dof="Roll"))
    i44 = float(body.inertia_matrix.sel(influenced_dof="Roll", radiating_dof="Roll"))
    a44 = data.added_mass.sel(influenced_dof="Roll", radiating_dof="Roll")
    wn = np.sqrt(c44 / (i44 + a44))
    k = int(np.argmin(np.abs(wn.values - OMEGAS)))
    b44 = 2 * ROLL_DAMPING_RATIO * np.sqrt(c44 * (i44 + float(a44[k])))
    d = np.zeros((6, 6))
    d[3, 3] = b44
    gm = c44 / (RHO * G * LENGTH * BEAM * DRAUGHT)
    summary = f"GM {gm:.3f} m (from the meshed waterplane), roll period {2 * np.pi / float(wn[k]):.1f} s"
    print(summary)
    return body.add_dofs_labels_to_matrix(d), summary


def main(out):
    body = vessel()
    test_matrix = xr.Dataset(
        coords={
            "omega": OMEGAS,
            "wave_direction": np.radians(np.mod(-HEADINGS, 360.0)),
            "radiating_dof": list(body.dofs),
            "water_depth": [np.inf],
            "rho": [RHO],
            "g": [G],
        }
    )
    data = cpt.BEMSolver().fill_dataset(test_matrix, body, progress_bar=False)
    damping, summary = roll_damping(data, body)
    rao = cpt.post_pro.rao(data, dissipation=damping).squeeze()
    rows = []
    for h, beta in zip(HEADINGS, test_matrix.wave_direction.values):
        for w in OMEGAS:
            x = rao.sel(omega=w, wave_direction=beta).values * SIGN
            row = [w, h]
            for xj in x:
                row += [abs(xj), np.degrees(-np.angle(xj))]
            rows.append(row)
    header = ["omega_rad_s", "heading_deg"]
    for d in DOFS:
        unit = "m_per_m" if d in ("surge", "sway", "heave") else "rad_per_m"
        header += [f"{d}_amp_{unit}", f"{d}_phase_deg"]
    with open(out, "w") as f:
        f.write(f"# Generic offshore vessel: box hull L 80 m, B 18 m, T 6 m, KG 6.5 m, {summary},\n")
        f.write("# radii of gyration 6.3 / 20 / 20.8 m, 5 % critical roll damping, deep water, zero speed.\n")
        f.write("# Computed with Capytaine 3.0.0 by scripts/rao_capytaine.py; conventions in docs/ship.md, 'RAO tables'.\n")
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{v:.6g}" for v in r) + "\n")
    print(f"wrote {len(rows)} rows to {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "data/rao/generic_vessel.csv")
