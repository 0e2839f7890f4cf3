#!/usr/bin/env python3
"""QMS's general RK4 plant step against MuJoCo's on the same URDF, side by side in one run.

For each vehicle: MuJoCo compiles the URDF (its rotor joints made fixed, as QMS welds them; inertias bounded below by 1e-9 kg m^2, as MuJoCo needs positive ones (the paper's rods have none along their length);
visuals discarded, so no contact geometry; `fusestatic` merging fixed links as QMS does; a free
joint added to the root), RK4 at 1 ms, timed with `mujoco.rollout` (the steps in C, no Python
per step) from rest at 10 m; QMS is `qms bench --plant-only --vehicle V --json` (rotors at hover,
the median of rounds of 20,000 steps). The two are run in turn, ROUNDS times, and each round's
ratio QMS / MuJoCo printed, then the medians.

Usage: pip install mujoco && python3 scripts/mujoco_compare.py [QMS_BINARY] [ROUNDS]
(default target/release/qms, 5 rounds)."""

import json
import os
import re
import statistics
import subprocess
import sys
import time

import mujoco
import numpy as np
from mujoco import rollout

ROOT = os.path.join(os.path.dirname(__file__), "..")
VEHICLES = [
    ("paper", "assets/vehicles/paper.urdf"),
    ("tests/data/vehicles/chain5.urdf", "tests/data/vehicles/chain5.urdf"),
    ("x8-arm6", "assets/vehicles/x8-arm6.urdf"),
]
STEPS = 20_000


def mujoco_model(urdf_path):
    xml = open(os.path.join(ROOT, urdf_path)).read()
    rotor_joints = re.findall(r"<jointName>\s*([^<\s]+)\s*</jointName>", xml)
    for j in rotor_joints:
        xml = re.sub(rf'(<joint name="{re.escape(j)}" type=")continuous(")', r"\1fixed\2", xml)
    xml = re.sub(r"<gazebo>.*?</gazebo>", "", xml, flags=re.S)
    xml = re.sub(r"(<robot [^>]*>)",
                 r'\1<mujoco><compiler discardvisual="true" fusestatic="true" balanceinertia="false" boundinertia="1e-9"/></mujoco>',
                 xml, count=1)
    spec = mujoco.MjSpec.from_string(xml)
    spec.worldbody.first_body().add_freejoint()
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_RK4
    spec.option.timestep = 0.001
    return spec.compile()


def mujoco_step_ns(model):
    data = mujoco.MjData(model)
    data.qpos[2] = 10.0
    kind = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.zeros((1, mujoco.mj_stateSize(model, kind)))
    mujoco.mj_getState(model, data, state[0], kind)
    rollout.rollout(model, data, state, nstep=1000)  # warm-up
    t = time.perf_counter()
    rollout.rollout(model, data, state, nstep=STEPS)
    return (time.perf_counter() - t) / STEPS * 1e9


def qms_step_ns(qms, vehicle):
    out = subprocess.run([qms, "bench", "--plant-only", "--vehicle", vehicle, "--json", "--repeats", "3"],
                         check=True, capture_output=True, text=True, cwd=ROOT).stdout
    return json.loads(out)["plant_step_ns"]


def main():
    qms = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "target", "release", "qms")
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    print(f"mujoco {mujoco.__version__}; {rounds} rounds; ns per RK4 step at 1 ms")
    print("| vehicle | nv (MuJoCo) | MuJoCo median | QMS median | QMS / MuJoCo, each round |")
    print("|---|---|---|---|---|")
    for vehicle, urdf in VEHICLES:
        model = mujoco_model(urdf)
        mj, qm = [], []
        for _ in range(rounds):
            mj.append(mujoco_step_ns(model))
            qm.append(qms_step_ns(qms, vehicle))
        ratios = ", ".join(f"{q / m:.2f}" for q, m in zip(qm, mj))
        print(f"| {os.path.basename(vehicle)} | {model.nv} | {statistics.median(mj):.0f} | {statistics.median(qm):.0f} | {ratios} |")


if __name__ == "__main__":
    main()
