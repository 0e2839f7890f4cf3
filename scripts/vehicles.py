#!/usr/bin/env python3
"""Writes the built-in vehicles' URDFs in assets/vehicles/ (their vehicle files, *.toml, are
written by hand beside them). Each vehicle's numbers and where they come from are in its
function's docstring and in the URDF's header comment. Usage: python3 scripts/vehicles.py

The URDFs use RotorS' motor-model plugin tags for their rotors (except the paper's, whose
rotors are in paper.toml: Table 1 gives per-rotor coefficients), so they load as they are in
RotorS, PX4's Gazebo models and Pinocchio (which ignores <gazebo>)."""

import math
import os

OUT = os.path.join(os.path.dirname(__file__), "..", "assets", "vehicles")


def num(x):
    return repr(float(x))


def vec(v):
    return " ".join(num(x) for x in v)


def inertial(mass, com, ixx, iyy, izz, ixy=0.0, ixz=0.0, iyz=0.0, rpy=(0, 0, 0)):
    return (
        f'    <inertial>\n      <origin xyz="{vec(com)}" rpy="{vec(rpy)}"/>\n'
        f'      <mass value="{num(mass)}"/>\n'
        f'      <inertia ixx="{num(ixx)}" ixy="{num(ixy)}" ixz="{num(ixz)}" iyy="{num(iyy)}" iyz="{num(iyz)}" izz="{num(izz)}"/>\n'
        "    </inertial>\n"
    )


def visual(geometry, xyz=(0, 0, 0), rpy=(0, 0, 0), rgba=None):
    mat = ""
    if rgba:
        mat = f'      <material name=""><color rgba="{vec(rgba)}"/></material>\n'
    return (
        f'    <visual>\n      <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n'
        f"      <geometry>{geometry}</geometry>\n{mat}    </visual>\n"
    )


def link(name, body=""):
    return f'  <link name="{name}">\n{body}  </link>\n'


def joint(name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, limit=None, damping=None):
    s = f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    s += f'    <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n'
    if axis is not None:
        s += f'    <axis xyz="{vec(axis)}"/>\n'
    if limit is not None:
        lo, hi, effort, vel = limit
        s += f'    <limit lower="{num(lo)}" upper="{num(hi)}" effort="{num(effort)}" velocity="{num(vel)}"/>\n'
    if damping is not None:
        s += f'    <dynamics damping="{num(damping)}" friction="0.0"/>\n'
    return s + "  </joint>\n"


def rod(mass, length, axis):
    """A uniform slender rod from the link origin along `axis` (0, 1, 2)."""
    com = [0.0, 0.0, 0.0]
    com[axis] = length / 2
    i = [mass * length * length / 12] * 3
    i[axis] = 0.0
    return inertial(mass, com, *i)


def rod_down(mass, length):
    """A uniform slender rod from the link origin down its -z."""
    i = mass * length * length / 12
    return inertial(mass, (0, 0, -length / 2), i, i, 0.0)


def rotor(prefix, k, parent, xyz, rpy, ccw, motor):
    """A RotorS rotor: a continuous joint about z, a light rotor link, its motor plugin."""
    name = f"{prefix}rotor_{k}"
    body = inertial(motor["rotor_mass"], (0, 0, 0), motor["rotor_ixx"], motor["rotor_ixx"], motor["rotor_izz"])
    body += visual(f'<cylinder radius="{num(motor["radius"])}" length="0.005"/>', rgba=(0.2, 0.2, 0.2, 0.6))
    s = link(name, body)
    s += joint(f"{name}_joint", "continuous", parent, name, xyz, rpy, axis=(0, 0, 1))
    s += (
        f'  <gazebo>\n    <plugin name="{name}_model" filename="librotors_gazebo_motor_model.so">\n'
        f"      <jointName>{name}_joint</jointName>\n      <linkName>{name}</linkName>\n"
        f'      <turningDirection>{"ccw" if ccw else "cw"}</turningDirection>\n'
        f'      <timeConstantUp>{num(motor["up"])}</timeConstantUp>\n'
        f'      <timeConstantDown>{num(motor["down"])}</timeConstantDown>\n'
        f'      <maxRotVelocity>{num(motor["max"])}</maxRotVelocity>\n'
        f'      <motorConstant>{num(motor["kf"])}</motorConstant>\n'
        f'      <momentConstant>{num(motor["km"])}</momentConstant>\n'
        f"      <motorNumber>{k}</motorNumber>\n"
        f'      <rotorDragCoefficient>{num(motor["drag"])}</rotorDragCoefficient>\n'
        f'      <rollingMomentCoefficient>{num(motor["rolling"])}</rollingMomentCoefficient>\n'
        "    </plugin>\n  </gazebo>\n"
    )
    return s


# RotorS' AscTec Firefly and Hummingbird motors (rotors_description/urdf/firefly.xacro,
# hummingbird.xacro): motorConstant 8.54858e-06 N s^2, momentConstant 0.016 m, maxRotVelocity
# 838 rad/s, time constants 0.0125 / 0.025 s, rotor mass 0.005 kg, rotorDragCoefficient
# 8.06428e-05, rollingMomentCoefficient 1e-06; the rotor's inertia about its axis RotorS'
# 4.17041e-05 kg m^2, about a diameter half of that (a thin disc's: RotorS' 9.75e-07 breaks the
# triangle inequality).
ROTORS_MOTOR = dict(
    kf=8.54858e-06, km=0.016, max=838.0, up=0.0125, down=0.025, rotor_mass=0.005,
    rotor_ixx=4.17041e-05 / 2, rotor_izz=4.17041e-05, drag=8.06428e-05, rolling=1e-06, radius=0.1,
)
# RotorS' Firefly body: 1.5 kg, ixx 0.0347563, iyy 0.0458929 kg m^2; its izz 0.0977 is above
# ixx + iyy (no rigid body has such moments), so izz is taken as ixx + iyy (a flat body's).
FIREFLY = (1.5, 0.0347563, 0.0458929, 0.0347563 + 0.0458929)


def robot(name, header, body):
    return f'<?xml version="1.0"?>\n<!-- {header} -->\n<robot name="{name}">\n{body}</robot>\n'


def paper():
    """The paper's vehicle (Khalifa and Fanni, Table 1, and docs/model.md's assumptions): the
    quadrotor's 1 kg at its origin with diag(Ix, Iy, Iz); link 0 a 30 g rod from the origin
    down to joint 1; links 1 and 2 uniform rods (55 g, 70 mm; 112 g, 85 mm) on the DH frames:
    joint 1 about the body's x (frame 0: z0 = x_B, x0 = -y_B), joint 2 about frame 1's z. The
    rotors are in paper.toml."""
    g = 0.5
    b = link("base_link", inertial(1.0, (0, 0, 0), 0.013215, 0.012522, 0.023527)
             + visual('<box size="0.12 0.12 0.04"/>', rgba=(0.3, 0.3, 0.35, 1)))
    b += link("link0", rod_down(0.03, 0.03)
              + visual('<cylinder radius="0.006" length="0.03"/>', xyz=(0, 0, -0.015), rgba=(g, g, g, 1)))
    b += joint("link0_fixed", "fixed", "base_link", "link0")
    b += link("link1", rod(0.055, 0.07, 0)
              + visual('<cylinder radius="0.006" length="0.07"/>', xyz=(0.035, 0, 0), rpy=(0, math.pi / 2, 0), rgba=(0.8, 0.4, 0.1, 1)))
    b += joint("joint1", "revolute", "link0", "link1", xyz=(0, 0, -0.03), rpy=(-math.pi / 2, 0, -math.pi / 2),
               axis=(0, 0, 1), limit=(0.0, math.pi, 0.63, 10.0))
    b += link("link2", rod(0.112, 0.085, 0)
              + visual('<cylinder radius="0.005" length="0.085"/>', xyz=(0.0425, 0, 0), rpy=(0, math.pi / 2, 0), rgba=(0.1, 0.4, 0.8, 1)))
    b += joint("joint2", "revolute", "link1", "link2", xyz=(0.07, 0, 0), rpy=(math.pi / 2, 0, 0),
               axis=(0, 0, 1), limit=(-math.pi / 2, math.pi / 2, 0.4, 10.0))
    return robot("paper", "The paper's aerial manipulator: Khalifa and Fanni, Table 1; written by scripts/vehicles.py", b)


def hexa_arm3():
    """A hexarotor with a 3-joint arm. The body: RotorS' AscTec Firefly (firefly.xacro: 1.5 kg,
    arm 0.215 m, inertia 0.0347563, 0.0458929 kg m^2, izz as FIREFLY says, its motors); rotors every 60
    degrees from +x, alternating ccw and cw. The arm (QMS's design, sized like the paper's):
    a yaw joint under the body (80 g), a prismatic reach of 0 to 0.12 m down (100 g), a wrist
    pitch (60 g, 90 mm), servo limits as the paper's (0.63 N m, 0.4 N m; 10 N for the slide)."""
    b = link("base_link", inertial(FIREFLY[0], (0, 0, 0), *FIREFLY[1:])
             + visual('<cylinder radius="0.08" length="0.05"/>', rgba=(0.2, 0.3, 0.5, 1)))
    for k in range(6):
        a = k * math.pi / 3
        b += rotor("", k, "base_link", (0.215 * math.cos(a), 0.215 * math.sin(a), 0.03), (0, 0, 0), k % 2 == 0, ROTORS_MOTOR)
    b += link("arm_yaw", inertial(0.08, (0, 0, -0.02), 4e-5, 4e-5, 2e-5)
              + visual('<cylinder radius="0.02" length="0.04"/>', xyz=(0, 0, -0.02), rgba=(0.6, 0.6, 0.6, 1)))
    b += joint("yaw", "revolute", "base_link", "arm_yaw", xyz=(0, 0, -0.04), axis=(0, 0, 1),
               limit=(-math.pi, math.pi, 0.63, 6.0), damping=0.001)
    b += link("arm_slide", rod_down(0.1, 0.1)
              + visual('<box size="0.02 0.02 0.1"/>', xyz=(0, 0, -0.05), rgba=(0.8, 0.5, 0.1, 1)))
    b += joint("reach", "prismatic", "arm_yaw", "arm_slide", xyz=(0, 0, -0.04), axis=(0, 0, -1),
               limit=(0.0, 0.12, 10.0, 0.5), damping=0.5)
    b += link("wrist", rod_down(0.06, 0.09)
              + visual('<cylinder radius="0.005" length="0.09"/>', xyz=(0, 0, -0.045), rgba=(0.1, 0.4, 0.8, 1)))
    b += joint("wrist_pitch", "revolute", "arm_slide", "wrist", xyz=(0, 0, -0.1), axis=(0, 1, 0),
               limit=(-math.pi / 2, math.pi / 2, 0.4, 6.0), damping=0.001)
    b += link("gripper", visual('<sphere radius="0.01"/>', rgba=(0.1, 0.8, 0.2, 1)))
    b += joint("gripper_fixed", "fixed", "wrist", "gripper", xyz=(0, 0, -0.09))
    return robot("hexa-arm3", "A hexarotor (RotorS' AscTec Firefly body and motors) with a 3-joint arm; written by scripts/vehicles.py", b)


def x8_arm6():
    """A coaxial X8: four arms at 45, 135, 225, 315 degrees, 0.25 m, a rotor above (z +0.04)
    and below (z -0.04) on each, the pair spinning opposite ways; the body 2.4 kg with the
    inertia of a 0.3 m x 0.3 m x 0.1 m box; 13-inch-class motors: kf 1.6e-5 N s^2, momentConstant
    0.016 m, 900 rad/s, time constants 0.02 / 0.04 s (QMS's sizing, as 3DR's X8 class). The
    6-joint arm (QMS's design, a small manipulator's proportions): shoulder yaw, shoulder
    pitch, elbow pitch, wrist roll, wrist pitch, wrist roll, 0.6 kg in all, link frames offset
    with rpy (the joint axes of a real arm's zero pose)."""
    motor = dict(ROTORS_MOTOR, kf=1.6e-05, max=900.0, up=0.02, down=0.04, rotor_mass=0.012,
                 rotor_ixx=4.25e-05, rotor_izz=8.5e-05, radius=0.16)
    b = link("base_link", inertial(2.4, (0, 0, 0), 2.4 * (0.09 + 0.01) / 12, 2.4 * (0.09 + 0.01) / 12, 2.4 * 0.18 / 12)
             + visual('<box size="0.3 0.3 0.1"/>', rgba=(0.25, 0.25, 0.3, 1)))
    k = 0
    for arm in range(4):
        a = math.pi / 4 + arm * math.pi / 2
        for upper in (True, False):
            ccw = (arm % 2 == 0) == upper
            b += rotor("", k, "base_link", (0.25 * math.cos(a), 0.25 * math.sin(a), 0.04 if upper else -0.04), (0, 0, 0), ccw, motor)
            k += 1
    links = [
        ("shoulder", 0.15, (0, 0, -0.06), (0, 0, 0), (0, 0, 1), (-math.pi, math.pi, 2.0), 0.03),
        ("upper_arm", 0.15, (0, 0, -0.03), (math.pi / 2, 0, 0), (0, 0, 1), (-math.pi / 2, math.pi / 2, 2.0), 0.0),
        ("forearm", 0.12, (0.12, 0, 0), (0, 0, 0), (0, 0, -1), (-2.5, 2.5, 1.5), 0.0),
        ("wrist1", 0.07, (0.11, 0, 0), (0, math.pi / 2, 0), (0, 0, 1), (-math.pi, math.pi, 0.5), 0.0),
        ("wrist2", 0.06, (0, 0, 0.03), (0, -math.pi / 2, 0), (0.0, 0.6, 0.8), (-2.0, 2.0, 0.5), 0.0),
        ("wrist3", 0.05, (0.04, 0, 0), (0.3, 0.2, 0.1), (1, 0, 0), (-math.pi, math.pi, 0.3), 0.0),
    ]
    parent = "base_link"
    for i, (name, mass, xyz, rpy, axis, limit, extra) in enumerate(links):
        length = 0.1
        body = inertial(mass, (length / 2, 0, 0), mass * 1e-4 + extra * 1e-3, mass * length * length / 12, mass * length * length / 12,
                        ixy=mass * 1e-5)
        body += visual(f'<cylinder radius="0.015" length="{length}"/>', xyz=(length / 2, 0, 0), rpy=(0, math.pi / 2, 0), rgba=(0.7, 0.7 - 0.1 * i, 0.2, 1))
        b += link(name, body)
        b += joint(f"j{i + 1}", "revolute", parent, name, xyz, rpy, axis=axis, limit=(*limit, 3.0), damping=0.002)
        parent = name
    b += link("gripper", visual('<sphere radius="0.012"/>', rgba=(0.1, 0.8, 0.2, 1)))
    b += joint("gripper_fixed", "fixed", "wrist3", "gripper", xyz=(0.06, 0, 0))
    return robot("x8-arm6", "A coaxial X8 octocopter with a 6-joint arm (QMS's sizing); written by scripts/vehicles.py", b)


def hexa_tilted():
    """A hexarotor with its rotors tilted 20 degrees about their arms, alternately inward and
    outward (the fully actuated hexarotor of Rajappa, Ryll, Buelthoff and Franchi, ICRA 2015,
    whose tilt is about 20 degrees), on RotorS' Firefly body and motors (as hexa-arm3), with
    a 2-joint arm like the paper's (pitch then pitch, 0.1 m and 0.09 m)."""
    tilt = math.radians(20)
    b = link("base_link", inertial(FIREFLY[0], (0, 0, 0), *FIREFLY[1:])
             + visual('<cylinder radius="0.08" length="0.05"/>', rgba=(0.5, 0.3, 0.2, 1)))
    for k in range(6):
        a = k * math.pi / 3
        sign = 1 if k % 2 == 0 else -1
        b += rotor("", k, "base_link", (0.215 * math.cos(a), 0.215 * math.sin(a), 0.03), (sign * tilt, 0, a), k % 2 == 0, ROTORS_MOTOR)
    b += link("upper", rod_down(0.07, 0.1)
              + visual('<cylinder radius="0.006" length="0.1"/>', xyz=(0, 0, -0.05), rgba=(0.8, 0.4, 0.1, 1)))
    b += joint("shoulder", "revolute", "base_link", "upper", xyz=(0, 0, -0.04), axis=(0, 1, 0),
               limit=(-math.pi / 2, math.pi / 2, 0.63, 6.0))
    b += link("lower", rod_down(0.09, 0.09)
              + visual('<cylinder radius="0.005" length="0.09"/>', xyz=(0, 0, -0.045), rgba=(0.1, 0.4, 0.8, 1)))
    b += joint("elbow", "revolute", "upper", "lower", xyz=(0, 0, -0.1), axis=(0, 1, 0),
               limit=(-math.pi / 2, math.pi / 2, 0.4, 6.0))
    b += link("gripper", visual('<sphere radius="0.01"/>', rgba=(0.1, 0.8, 0.2, 1)))
    b += joint("gripper_fixed", "fixed", "lower", "gripper", xyz=(0, 0, -0.09))
    return robot("hexa-tilted", "A hexarotor with rotors tilted 20 degrees (Rajappa et al. 2015) on RotorS' Firefly; written by scripts/vehicles.py", b)


def quad_small():
    """A small quadrotor with no arm: RotorS' AscTec Hummingbird (hummingbird.xacro: 0.68 kg,
    arm 0.17 m, inertia 0.007, 0.007, 0.012 kg m^2, its motors), in the plus configuration, a
    gripper fixed 5 cm under the body."""
    b = link("base_link", inertial(0.68, (0, 0, 0), 0.007, 0.007, 0.012)
             + visual('<box size="0.1 0.1 0.03"/>', rgba=(0.3, 0.5, 0.3, 1)))
    for k, (x, y) in enumerate([(0.17, 0), (0, 0.17), (-0.17, 0), (0, -0.17)]):
        b += rotor("", k, "base_link", (x, y, 0.01), (0, 0, 0), k % 2 == 0, ROTORS_MOTOR)
    b += link("gripper", visual('<sphere radius="0.01"/>', rgba=(0.1, 0.8, 0.2, 1)))
    b += joint("gripper_fixed", "fixed", "base_link", "gripper", xyz=(0, 0, -0.05))
    return robot("quad-small", "A small quadrotor with no arm (RotorS' AscTec Hummingbird); written by scripts/vehicles.py", b)


def main():
    for name, make in [("paper", paper), ("hexa-arm3", hexa_arm3), ("x8-arm6", x8_arm6),
                       ("hexa-tilted", hexa_tilted), ("quad-small", quad_small)]:
        with open(os.path.join(OUT, f"{name}.urdf"), "w") as f:
            f.write(make())


if __name__ == "__main__":
    main()
