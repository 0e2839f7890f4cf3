#!/usr/bin/env python3
"""The reference data of QMS's general dynamics: Pinocchio's numbers for the same URDFs.

Writes tests/data/vehicles/*.urdf (test vehicles made for this: joints with rpy offsets,
negative and skewed axes, off-diagonal inertias, prismatic joints, a branch, fixed joints
mid-chain, zero-mass frames, tilted rotors, a continuous arm joint) and, for those and the
built-in vehicles, tests/data/vehicles/pinocchio_NAME.json: random states with Pinocchio's
`crba` (the mass matrix), `nonLinearEffects` (the bias) and `aba` (the acceleration) for the
URDF on a `JointModelFreeFlyer`, the rotor joints locked (welded to their parent) with
`buildReducedModel`, the rotors' wrench applied to the base as an external force in its frame.
The rotors' wrench is computed here from the RotorS plugin tags (or the vehicle file's
[[rotors]]), independently of QMS: thrust motorConstant w^2 along the axis at the hub, drag
moment -direction momentConstant thrust (ccw +1), gyroscopic -omega x sum(direction I_r w axis).

Usage: pip install pin && python3 scripts/pinocchio_reference.py   (tests/vehicles/pinocchio.rs
reads what it writes; the data is committed, so the tests need no Pinocchio.)"""

import json
import math
import os
import tomllib
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

ROOT = os.path.join(os.path.dirname(__file__), "..")
DATA = os.path.join(ROOT, "tests", "data", "vehicles")
BUILTINS = os.path.join(ROOT, "assets", "vehicles")
STATES = 12


def f(x):
    return repr(float(x))


def vec(v):
    return " ".join(f(x) for x in v)


def random_inertia(rng, mass, skew=True):
    """A physical inertia: random principal moments satisfying the triangle inequality, rotated
    by a random rotation (off-diagonal terms)."""
    a, b = rng.uniform(0.2, 1.0, 2) * mass * 1e-3
    c = rng.uniform(abs(a - b) + 1e-6 * mass, a + b)
    d = np.diag([a, b, c])
    if skew:
        r = pin.rpy.rpyToMatrix(*rng.uniform(-math.pi, math.pi, 3))
        d = r @ d @ r.T
    return d


def inertial(rng, mass, com, skew=True, rpy=None):
    i = random_inertia(rng, mass, skew)
    rpy = rng.uniform(-1, 1, 3) if rpy is None else rpy
    return (
        f'    <inertial><origin xyz="{vec(com)}" rpy="{vec(rpy)}"/><mass value="{f(mass)}"/>'
        f'<inertia ixx="{f(i[0,0])}" ixy="{f(i[0,1])}" ixz="{f(i[0,2])}" iyy="{f(i[1,1])}" iyz="{f(i[1,2])}" izz="{f(i[2,2])}"/></inertial>\n'
    )


def link(name, body=""):
    return f'  <link name="{name}">\n{body}  </link>\n'


def joint(name, kind, parent, child, xyz, rpy, axis=None, limit=None):
    s = f'  <joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
    s += f'<origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>'
    if axis is not None:
        s += f'<axis xyz="{vec(axis)}"/>'
    if limit is not None:
        s += f'<limit lower="{f(limit[0])}" upper="{f(limit[1])}" effort="{f(limit[2])}" velocity="5.0"/>'
    return s + "</joint>\n"


def rotors(rng, n, radius, tilt_deg, parent="base_link"):
    s = ""
    for k in range(n):
        a = 2 * math.pi * k / n
        tilt = math.radians(tilt_deg) * (1 if k % 2 == 0 else -1)
        name = f"rotor{k}"
        s += link(name, inertial(rng, 0.01, (0, 0, 0.002), skew=False, rpy=(0, 0, 0)))
        s += joint(f"{name}_joint", "continuous", parent, name,
                   (radius * math.cos(a), radius * math.sin(a), rng.uniform(-0.02, 0.04)),
                   (tilt, rng.uniform(-0.1, 0.1), a), axis=(0, 0, 1))
        s += (f'  <gazebo><plugin name="{name}_model" filename="librotors_gazebo_motor_model.so">'
              f"<jointName>{name}_joint</jointName><linkName>{name}</linkName>"
              f'<turningDirection>{"ccw" if k % 2 == 0 else "cw"}</turningDirection>'
              f"<timeConstantUp>0.0125</timeConstantUp><timeConstantDown>0.025</timeConstantDown>"
              f"<maxRotVelocity>{f(rng.uniform(700, 1000))}</maxRotVelocity>"
              f"<motorConstant>{f(rng.uniform(6e-6, 1.2e-5))}</motorConstant>"
              f"<momentConstant>{f(rng.uniform(0.01, 0.03))}</momentConstant>"
              f"<motorNumber>{k}</motorNumber></plugin></gazebo>\n")
    return s


def random_axis(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v) * rng.uniform(0.5, 2.0)  # not unit: the reader normalizes


def tree_vehicle(rng):
    """A hexarotor with tilted rotors and a branched arm: a fixed joint mid-chain, a zero-mass
    frame, a prismatic joint, a continuous (unlimited) arm joint, skewed and negative axes."""
    b = link("base_link", inertial(rng, 1.4, (0.003, -0.002, 0.01)))
    b += rotors(rng, 6, 0.22, 15)
    b += link("a1", inertial(rng, 0.08, (0.01, 0, -0.02)))
    b += joint("a1_j", "revolute", "base_link", "a1", (0.01, 0.0, -0.05), (0.3, -0.2, 0.5), random_axis(rng), (-2, 2, 1))
    b += link("a1_frame")  # zero mass, carries the rest
    b += joint("a1_fixed", "fixed", "a1", "a1_frame", (0.0, 0.02, -0.04), (0.1, 0.2, -0.3))
    b += link("a2", inertial(rng, 0.06, (0, 0.01, -0.03)))
    b += joint("a2_j", "prismatic", "a1_frame", "a2", (0.0, 0.0, -0.01), (0.0, 0.4, 0.0), (0, 0, -1), (0.0, 0.1, 10))
    b += link("a3", inertial(rng, 0.05, (0.02, 0, -0.01)))
    b += joint("a3_j", "continuous", "a2", "a3", (0.0, 0.0, -0.06), (-0.5, 0.0, 0.2), -np.array([0.0, 1.0, 0.0]))
    b += link("gripper")
    b += joint("gripper_fixed", "fixed", "a3", "gripper", (0.05, 0.0, 0.0), (0, 0, 0))
    # A second branch: a camera arm.
    b += link("c1", inertial(rng, 0.04, (0.02, 0.0, 0.0)))
    b += joint("c1_j", "revolute", "base_link", "c1", (0.1, 0.0, -0.02), (0.0, 0.0, 0.7), random_axis(rng), (-1.5, 1.5, 0.5))
    b += link("c2", inertial(rng, 0.03, (0.01, 0.0, -0.01)))
    b += joint("c2_j", "revolute", "c1", "c2", (0.04, 0.0, 0.0), (1.0, 0.0, 0.0), random_axis(rng), (-1.5, 1.5, 0.5))
    return f'<?xml version="1.0"?>\n<!-- scripts/pinocchio_reference.py -->\n<robot name="tree">\n{b}</robot>\n'


def chain_vehicle(rng, n_joints, n_rotors, name):
    """A multirotor with an n-joint serial arm, random offsets and axes."""
    b = link("base_link", inertial(rng, 1.8, (0.0, 0.0, 0.005)))
    b += rotors(rng, n_rotors, 0.25, 0)
    parent = "base_link"
    for k in range(n_joints):
        child = f"l{k + 1}"
        b += link(child, inertial(rng, rng.uniform(0.03, 0.12), rng.uniform(-0.03, 0.03, 3)))
        kind = "prismatic" if k == 2 else "revolute"
        limit = (-0.05, 0.1, 10) if kind == "prismatic" else (-2.5, 2.5, 1)
        xyz = (0, 0, -0.05) if k == 0 else rng.uniform(-0.08, 0.08, 3)
        b += joint(f"j{k + 1}", kind, parent, child, xyz, rng.uniform(-1.5, 1.5, 3), random_axis(rng), limit)
        parent = child
    return f'<?xml version="1.0"?>\n<!-- scripts/pinocchio_reference.py -->\n<robot name="{name}">\n{b}</robot>\n'


def plugin_rotors(urdf_path):
    """(joint name, ccw, kf, momentConstant * kf, max speed) of the URDF's motor plugins, in
    motorNumber order."""
    root = ET.parse(urdf_path).getroot()
    out = []
    for g in root.iter("gazebo"):
        for p in g.iter("plugin"):
            if "motor_model" not in p.get("filename", ""):
                continue
            t = lambda tag: p.find(tag).text.strip()
            num = int(t("motorNumber")) if p.find("motorNumber") is not None else 10**9
            kf = float(t("motorConstant"))
            out.append((num, t("jointName"), t("turningDirection") == "ccw", kf, float(t("momentConstant")) * kf,
                        float(t("maxRotVelocity"))))
    out.sort(key=lambda r: r[0])
    return [r[1:] for r in out]


def rotor_geometry(model, data, joint_names, urdf_path):
    """Each rotor joint's hub, axis (base frame) and axial inertia, from the full model at q0."""
    q0 = pin.neutral(model)
    pin.forwardKinematics(model, data, q0)
    root = ET.parse(urdf_path).getroot()
    axes = {j.get("name"): np.array([float(x) for x in j.find("axis").get("xyz").split()]) for j in root.iter("joint")
            if j.find("axis") is not None}
    base = data.oMi[1]
    out = []
    for name in joint_names:
        jid = model.getJointId(name)
        pose = base.inverse() * data.oMi[jid]
        a_local = axes[name] / np.linalg.norm(axes[name])
        inertia = model.inertias[jid].inertia  # about the rotor's centre of mass, joint axes
        out.append((pose.translation.copy(), pose.rotation @ a_local, float(a_local @ inertia @ a_local)))
    return out


def rotor_wrench(rotors, speeds, omega):
    f = np.zeros(3)
    m = np.zeros(3)
    spin = np.zeros(3)
    for (pos, axis, ccw, kf, km, inertia), w in zip(rotors, speeds):
        sign = 1.0 if ccw else -1.0
        thrust = kf * w * w * axis
        f += thrust
        m += np.cross(pos, thrust) - sign * km * w * w * axis
        spin += sign * inertia * w * axis
    m -= np.cross(omega, spin)
    return f, m


def reference(name, urdf_path, toml_path, rng):
    full = pin.buildModelFromUrdf(urdf_path, pin.JointModelFreeFlyer())
    full_data = full.createData()
    if toml_path:
        spec = tomllib.load(open(toml_path, "rb"))
        rotors = []
        for r in spec["rotors"]:
            axis = np.array(r.get("axis", [0, 0, 1.0]))
            axis = axis / np.linalg.norm(axis)
            km = r.get("moment_coefficient_n_m_s2", r.get("moment_constant_m", 0) * r["thrust_coefficient_n_s2"])
            rotors.append((np.array(r["position_m"]), axis, r["direction"] == "ccw", r["thrust_coefficient_n_s2"], km,
                           r.get("inertia_kg_m2", 0.0), r["max_speed_rad_s"]))
        locked = []
    else:
        plugins = plugin_rotors(urdf_path)
        geometry = rotor_geometry(full, full_data, [p[0] for p in plugins], urdf_path)
        rotors = [(pos, axis, p[1], p[2], p[3], inertia, p[4]) for p, (pos, axis, inertia) in zip(plugins, geometry)]
        locked = [full.getJointId(p[0]) for p in plugins]
    model = pin.buildReducedModel(full, locked, pin.neutral(full)) if locked else full
    data = model.createData()
    names = [model.names[j] for j in range(2, model.njoints)]
    states = []
    for _ in range(STATES):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        joints = []
        qp = [*rng.uniform(-2, 2, 3), *quat]  # x y z, then x y z w
        for j in range(2, model.njoints):
            lo, hi = model.lowerPositionLimit[model.idx_qs[j]], model.upperPositionLimit[model.idx_qs[j]]
            if model.nqs[j] == 2:  # continuous: cos, sin
                t = rng.uniform(-math.pi, math.pi)
                qp += [math.cos(t), math.sin(t)]
            else:
                t = rng.uniform(lo, hi) if np.isfinite(lo) and np.isfinite(hi) and hi - lo < 10 else rng.uniform(-2, 2)
                qp.append(t)
            joints.append(t)
        q = np.array(qp)
        v = rng.normal(size=model.nv) * np.array([1, 1, 1, 2, 2, 2] + [2] * (model.nv - 6))
        tau_joints = rng.normal(size=model.nv - 6) * 0.3
        speeds = [rng.uniform(0, r[6]) for r in rotors]
        f, m = rotor_wrench([r[:6] for r in rotors], speeds, v[3:6])
        fext = [pin.Force.Zero() for _ in range(model.njoints)]
        fext[1] = pin.Force(f, m)
        tau = np.concatenate([np.zeros(6), tau_joints])
        a = pin.aba(model, data, q, v, tau, fext)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        nle = pin.nonLinearEffects(model, data, q, v)
        states.append({
            "q": [*q[:7], *joints], "v": v.tolist(), "tau": tau_joints.tolist(),
            "rotor_speeds_rad_s": speeds, "rotor_wrench": [*f, *m],
            "a": a.tolist(), "mass_matrix": mass.tolist(), "bias": nle.tolist(),
        })
    out = {"vehicle": name, "pinocchio": pin.__version__, "joints": names, "states": states}
    with open(os.path.join(DATA, f"pinocchio_{name}.json"), "w") as fh:
        json.dump(out, fh, indent=None)
        fh.write("\n")


def main():
    os.makedirs(DATA, exist_ok=True)
    rng = np.random.default_rng(20261224)
    made = {"tree": tree_vehicle(rng), "chain5": chain_vehicle(rng, 5, 6, "chain5"),
            "chain7": chain_vehicle(rng, 7, 8, "chain7")}
    for name, text in made.items():
        with open(os.path.join(DATA, f"{name}.urdf"), "w") as fh:
            fh.write(text)
        reference(name, os.path.join(DATA, f"{name}.urdf"), None, rng)
    for name in ["hexa-arm3", "x8-arm6", "hexa-tilted", "quad-small"]:
        reference(name, os.path.join(BUILTINS, f"{name}.urdf"), None, rng)
    reference("paper", os.path.join(BUILTINS, "paper.urdf"), os.path.join(BUILTINS, "paper.toml"), rng)


if __name__ == "__main__":
    main()
