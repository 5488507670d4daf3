"""The peer of the plant bench: the same six-leg platform in MuJoCo.

Tables 1 and 2 (r_T 0.125 m, r_B 0.2 m, phi_T 90 deg, phi_B 45 deg, the
symmetric joint pairing), top platform 1.36 kg with its inertia, home height
0.18 m, g 9.85, 50 N s/m of viscous friction on each leg's slide joint
treated implicitly (integrator implicitfast), 1 ms step. Each leg is a
massless spatial tendon between its base and top joints, as the plant's
legs are (see mjcf). The base is a heavy body on six joints (surge, sway,
heave, then yaw, pitch, roll: R = Rz Ry Rx) whose positions and rates are
set to the (5.4) deck motion before every step, so that the legs'
friction sees the deck's velocity as it does in the plant bench. The plant bench holds the weight with leg forces through the
current Jacobian; here MuJoCo's own gravity compensation (gravcomp) holds
every body, and the six leg motors, evaluated every step, command 0: the
platform rides with the deck on its legs' friction in both.

Prints one JSON line: median microseconds per mj_step over `reps` runs of
`steps` steps (the Python loop's own cost, timed alone, taken off), and
how far the platform moved from home (a sanity check that the model holds
together: it rides with the deck, centimetres).

.venv/bin/python benches/mujoco_platform.py [steps] [reps]
"""

import json
import math
import sys
import time

import mujoco
import numpy as np


def joints(radius, gap):
    """(3.1)-(3.2) with the symmetric pairing."""
    out = []
    for i in range(1, 7):
        a = i * math.pi / 3 - gap / 2 if i % 2 else out[-1][1] + gap
        out.append((radius, a))
    return np.array([[r * math.cos(a), r * math.sin(a), 0.0] for r, a in out])


TOP = joints(0.125, math.pi / 2)
BASE = joints(0.2, math.pi / 4)
HOME = np.array([0.0, 0.0, 0.18])
MASS, GRAVITY, FRICTION = 1.36, 9.85, 50.0


def mjcf():
    """Massless legs, as in the plant: each leg is a spatial tendon from its
    base joint (a site on the mocap deck) to its top joint (a site on the
    platform), with the leg friction as tendon damping and a motor on the
    tendon (force along the leg)."""
    top_sites, base_sites, tendons, motors = [], [], [], []
    for i in range(6):
        top_sites.append(f'<site name="top_joint{i}" pos="{TOP[i][0]} {TOP[i][1]} 0"/>')
        base_sites.append(f'<site name="base_joint{i}" pos="{BASE[i][0]} {BASE[i][1]} 0"/>')
        tendons.append(f'<spatial name="leg{i}" damping="{FRICTION}"><site site="base_joint{i}"/><site site="top_joint{i}"/></spatial>')
        motors.append(f'<motor tendon="leg{i}" gear="1"/>')
    return f"""
<mujoco model="stewart">
  <option timestep="0.001" integrator="implicitfast" gravity="0 0 {-GRAVITY}"/>
  <worldbody>
    <body name="top" gravcomp="1" pos="{HOME[0]} {HOME[1]} {HOME[2]}">
      <freejoint/>
      <inertial pos="0 0 0" mass="{MASS}" diaginertia="1.705e-4 1.705e-4 3.408e-4"/>
      {''.join(top_sites)}
    </body>
    <body name="deck">
      <joint name="surge" type="slide" axis="1 0 0"/>
      <joint name="sway" type="slide" axis="0 1 0"/>
      <joint name="heave" type="slide" axis="0 0 1"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <joint name="pitch" type="hinge" axis="0 1 0"/>
      <joint name="roll" type="hinge" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="1e4" diaginertia="1e4 1e4 1e4"/>
      {''.join(base_sites)}
    </body>
  </worldbody>
  <tendon>{''.join(tendons)}</tendon>
  <actuator>{''.join(motors)}</actuator>
</mujoco>"""


# (5.4): amplitude (m, rad), frequency (rad/s), phase of x, y, z, roll, pitch, yaw.
EQ_5_4 = [
    (6e-3, 0.2 * math.pi, math.pi / 1.1),
    (3e-3, 0.02 * math.pi, math.pi / 3),
    (15e-3, 0.2 * math.pi, -math.pi / 4),
    (2 * math.pi / 45, 0.24 * math.pi, -math.pi / 8),
    (3 * math.pi / 45, 0.4 * math.pi, -math.pi / 5),
    (math.pi / 180, 0.12 * math.pi, 0.0),
]


def deck_motion(t):
    """(5.4): the deck's joint positions and rates, in the joints' order
    (surge, sway, heave, yaw, pitch, roll)."""
    x = [a * math.sin(w * t + phi) for a, w, phi in EQ_5_4]
    v = [a * w * math.cos(w * t + phi) for a, w, phi in EQ_5_4]
    order = [0, 1, 2, 5, 4, 3]
    return np.array([x[i] for i in order]), np.array([v[i] for i in order])


def run(model, steps, poses):
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    start = time.perf_counter()
    for k in range(steps):
        data.qpos[7:13], data.qvel[6:12] = poses[k]
        mujoco.mj_step(model, data)
    elapsed = time.perf_counter() - start
    return elapsed, data


def main():
    steps = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    still = len(sys.argv) > 3 and sys.argv[3] == "still"
    model = mujoco.MjModel.from_xml_string(mjcf())
    poses = []
    for k in range(steps):
        poses.append(deck_motion(0.0 if still else k * model.opt.timestep))
    run(model, min(steps, 1000), poses)
    times = []
    for _ in range(reps):
        elapsed, data = run(model, steps, poses)
        times.append(elapsed)
    # Setting the deck is Python work, not MuJoCo's: time it alone.
    data = mujoco.MjData(model)
    start = time.perf_counter()
    for k in range(steps):
        data.qpos[7:13], data.qvel[6:12] = poses[k]
    overhead = time.perf_counter() - start
    _, final = run(model, steps, poses)
    drift = float(np.linalg.norm(final.body("top").xpos - HOME))
    print(json.dumps({
        "mujoco": mujoco.__version__,
        "step_us": (float(np.median(times)) - overhead) / steps * 1e6,
        "python_overhead_us": overhead / steps * 1e6,
        "steps": steps,
        "reps": reps,
        "top_excursion_m": drift,
        "nv": int(model.nv),
        "neq": int(model.neq),
    }))


if __name__ == "__main__":
    main()
