#!/usr/bin/env python3
"""Generate the bundled example trials of copzmp with the MuJoCo physics engine.

What it does, in order:

1. Describes a small biped of our own (the "robot" section below, the single source of truth for
   every length, mass and inertia) and writes it twice: ``examples/biped/biped.urdf`` (read by copzmp)
   and ``examples/biped/biped.xml`` (the MJCF MuJoCo simulates), plus one MJCF scene per trial
   (``scene_<trial>.xml``: the robot included, the terrain added).
2. Simulates three trials with position-controlled joints that follow an analytic leg inverse
   kinematics of a weight shift: both feet down, the centre of mass (CoM) moved over the left foot,
   the right foot lifted (single support) and put down again, the CoM moved back.
      flat   both feet on the floor;
      stair  the right foot on a stair tread 8 cm higher (parallel planes);
      slope  the right foot on a plate inclined 15 degrees, toe up (non-coplanar planes).
3. Logs, after a settling period, what a robot logs -- ``motion.csv`` (time, base pose, joints,
   MuJoCo's velocities and accelerations in the copzmp convention) and ``ft.csv`` (the two ankle
   force/torque sensors, in their sensor frames) -- plus ``contacts_truth.csv`` (MuJoCo's contact
   forces, for validation only), in the formats of ``docs/formats.md``, and the trial files
   ``examples/<trial>.toml``.
4. Validates the logs in Python and prints a table: CoP from the F/T sensors (mass below the
   sensor compensated) against the CoP of MuJoCo's true contact forces, and the ZMP from MuJoCo's
   own momentum (finite differences of ``subtree_linvel``/``subtree_angmom``) against both.

Sign conventions checked here (see ``docs/examples.md``):
- MuJoCo's ``force``/``torque`` sensors on a site report ``cfrc_int`` of the site's body, i.e. the
  wrench that the PARENT body (leg side) exerts on the site's body (foot side), in the site frame,
  moment about the site. copzmp wants the wrench exerted by the foot side on the leg side, so the
  generator NEGATES both. The generator asserts this against the true contact forces.
- ``mj_contactForce`` gives the force in the contact frame (normal = first row of
  ``contact.frame``, pointing from geom1 to geom2); it is the force on geom2. The generator flips
  it when the sole is geom1.
- Free-joint ``qvel[0:3]``/``qacc[0:3]`` are world-axes linear velocity/acceleration of the base
  origin; ``qvel[3:6]``/``qacc[3:6]`` are angular, in the BASE frame: rotated to world axes.

Deterministic: no random numbers, a fixed step count, single-threaded MuJoCo, fixed formatting.
Run time: about 14 s of CPU. Usage::

    python3 tools/generate_examples.py            # writes into examples/
    python3 tools/generate_examples.py --out DIR  # writes DIR/{flat,stair,slope}.toml, DIR/biped/...
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time as walltime
import xml.etree.ElementTree as ET

import mujoco
import numpy as np

# --------------------------------------------------------------------------------------------------
# The robot: one description, written as URDF and as MJCF.
# --------------------------------------------------------------------------------------------------

THIGH = 0.30  # m, hip centre to knee axis
SHANK = 0.30  # m, knee axis to ankle centre
HIP_Y = 0.09  # m, lateral offset of each hip centre from the pelvis origin
HIP_Z = -0.06  # m, vertical offset of the hip centres from the pelvis origin
# Foot, in the sole frame (origin at the sole centre on the ground face, z up out of the ground):
SOLE_LENGTH = 0.20  # m, x extent of the rectangular sole
SOLE_WIDTH = 0.10  # m, y extent
SOLE_THICKNESS = 0.02  # m, the sole plate (the collision box)
SENSOR_IN_SOLE = (-0.02, 0.0, 0.05)  # m, F/T sensor origin: above the sole, 2 cm behind its centre
ANKLE_IN_SOLE = (-0.02, 0.0, 0.09)  # m, ankle centre (pitch and roll axes intersect there)
FRICTION = 0.8  # sliding friction of soles and terrain
ARMATURE = 0.1  # kg m^2, reflected rotor inertia of every leg joint (MJCF only: joint-space term)
KP = 30000.0  # N m/rad, joint position servo stiffness
KV = 300.0  # N m s/rad, joint position servo damping
# The ankles are softer (as series-elastic or torque-controlled ankles are): with stiff ankles the
# closed chain of double support builds internal moments that roll a foot onto its edge.
KP_ANKLE = 5000.0  # N m/rad
KV_ANKLE = 150.0  # N m s/rad


def box_inertia(m, sx, sy, sz):
    """Principal moments of a solid box of full sizes sx, sy, sz about its centre."""
    return np.diag([m * (sy**2 + sz**2) / 12, m * (sx**2 + sz**2) / 12, m * (sx**2 + sy**2) / 12])


def cyl_inertia(m, r, h):
    """Solid cylinder of radius r and height h along z, about its centre."""
    ixx = m * (3 * r**2 + h**2) / 12
    return np.diag([ixx, ixx, m * r**2 / 2])


def combine(parts):
    """Mass, CoM and inertia about the CoM of rigid parts given as (mass, centre, inertia)."""
    m = sum(p[0] for p in parts)
    c = sum(p[0] * np.asarray(p[1], float) for p in parts) / m
    inertia = np.zeros((3, 3))
    for mi, ci, ii in parts:
        d = np.asarray(ci, float) - c
        inertia += ii + mi * (d @ d * np.eye(3) - np.outer(d, d))  # parallel axis theorem
    return m, c, inertia


# Links of one leg: (suffix, mass parts in the link frame, visual geometry). Frames: the link frame
# is the frame of the joint that moves it (URDF convention), at the joint axis.
def leg_links():
    sole_parts = [
        # sole plate (the contact box) and the lower flange of the F/T sensor
        (0.70, (0.0, 0.0, SOLE_THICKNESS / 2), box_inertia(0.70, SOLE_LENGTH, SOLE_WIDTH, SOLE_THICKNESS)),
        (0.25, (SENSOR_IN_SOLE[0], 0.0, 0.035), cyl_inertia(0.25, 0.04, 0.03)),
    ]
    return {
        "hip_yaw_link": combine([(0.7, (0.0, 0.0, 0.03), cyl_inertia(0.7, 0.04, 0.06))]),
        "hip_roll_link": combine([(0.9, (0.0, 0.0, 0.0), box_inertia(0.9, 0.08, 0.06, 0.08))]),
        "thigh": combine([(3.6, (0.0, 0.0, -0.15), cyl_inertia(3.6, 0.055, THIGH))]),
        "shank": combine([(2.2, (0.0, 0.0, -0.14), cyl_inertia(2.2, 0.045, SHANK))]),
        "ankle_pitch_link": combine([(0.4, (0.0, 0.0, 0.0), box_inertia(0.4, 0.05, 0.06, 0.05))]),
        # ankle roll link: bracket and upper flange of the sensor, between ankle and sensor
        "foot": combine([(0.5, (0.0, 0.0, -0.02), box_inertia(0.5, 0.06, 0.06, 0.04))]),
        "sole": combine(sole_parts),
    }


PELVIS = combine([(6.0, (0.0, 0.0, 0.0), box_inertia(6.0, 0.14, 0.24, 0.10))])
# Trunk (chest with arms and head lumped in), fixed to the pelvis 5 cm above its origin.
TORSO = combine(
    [
        (11.0, (0.0, 0.0, 0.20), box_inertia(11.0, 0.16, 0.30, 0.40)),
        (2.0, (0.0, 0.0, 0.50), box_inertia(2.0, 0.14, 0.14, 0.16)),
    ]
)
TORSO_IN_PELVIS = (0.0, 0.0, 0.05)

# Leg joints from the pelvis down: (name suffix, axis, origin in the parent link frame, child link).
ANKLE_TO_SENSOR = tuple(np.subtract(SENSOR_IN_SOLE, ANKLE_IN_SOLE))  # sensor origin, foot frame
SENSOR_TO_SOLE = tuple(-np.asarray(SENSOR_IN_SOLE))  # sole origin, sensor frame


def leg_joints(side):
    s = 1.0 if side == "l" else -1.0
    return [
        ("hip_yaw", (0, 0, 1), (0.0, s * HIP_Y, HIP_Z), "hip_yaw_link"),
        ("hip_roll", (1, 0, 0), (0.0, 0.0, 0.0), "hip_roll_link"),
        ("hip_pitch", (0, 1, 0), (0.0, 0.0, 0.0), "thigh"),
        ("knee", (0, 1, 0), (0.0, 0.0, -THIGH), "shank"),
        ("ankle_pitch", (0, 1, 0), (0.0, 0.0, -SHANK), "ankle_pitch_link"),
        ("ankle_roll", (1, 0, 0), (0.0, 0.0, 0.0), "foot"),
    ]


JOINT_LIMITS = {
    "hip_yaw": (-0.8, 0.8),
    "hip_roll": (-0.6, 0.6),
    "hip_pitch": (-1.6, 1.0),
    "knee": (0.0, 2.4),
    "ankle_pitch": (-1.0, 1.0),
    "ankle_roll": (-0.6, 0.6),
}
JOINTS = [f"{side}_{j[0]}" for side in ("l", "r") for j in leg_joints(side)]


def mass_below_sensor():
    """Mass of the link below the F/T sensor (the sole link) and its CoM in the sensor frame."""
    m, c, _ = leg_links()["sole"]
    return m, c - np.asarray(SENSOR_IN_SOLE)


def fmt(x):
    """Fixed, platform-independent decimal text of a float (shortest round-trip repr; always with a
    decimal point, so that TOML reads it as a float)."""
    if x == 0.0:
        return "0.0"
    return repr(float(x))


def vec(v):
    return " ".join(fmt(x) for x in v)


def inertia_attrs(inertia):
    return dict(
        ixx=fmt(inertia[0, 0]), iyy=fmt(inertia[1, 1]), izz=fmt(inertia[2, 2]),
        ixy=fmt(inertia[0, 1]), ixz=fmt(inertia[0, 2]), iyz=fmt(inertia[1, 2]),
    )


def write_xml(root, path):
    ET.indent(root, space="  ")
    text = ET.tostring(root, encoding="unicode")
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write('<?xml version="1.0"?>\n')
        f.write(f"<!-- Generated by tools/generate_examples.py: do not edit. -->\n{text}\n")


def write_urdf(path):
    robot = ET.Element("robot", name="copzmp_biped")

    def link(name, mci=None, visual=None):
        el = ET.SubElement(robot, "link", name=name)
        if mci is not None:
            m, c, inertia = mci
            inert = ET.SubElement(el, "inertial")
            ET.SubElement(inert, "origin", xyz=vec(c), rpy="0 0 0")
            ET.SubElement(inert, "mass", value=fmt(m))
            ET.SubElement(inert, "inertia", **inertia_attrs(inertia))
        if visual is not None:
            xyz, size = visual
            vis = ET.SubElement(el, "visual")
            ET.SubElement(vis, "origin", xyz=vec(xyz), rpy="0 0 0")
            geom = ET.SubElement(vis, "geometry")
            ET.SubElement(geom, "box", size=vec(size))
        return el

    def joint(name, kind, parent, child, xyz, axis=None, limit=None):
        el = ET.SubElement(robot, "joint", name=name, type=kind)
        ET.SubElement(el, "origin", xyz=vec(xyz), rpy="0 0 0")
        ET.SubElement(el, "parent", link=parent)
        ET.SubElement(el, "child", link=child)
        if axis is not None:
            ET.SubElement(el, "axis", xyz=vec(axis))
        if limit is not None:
            ET.SubElement(el, "limit", lower=fmt(limit[0]), upper=fmt(limit[1]), effort="300", velocity="10")

    link("pelvis", PELVIS, ((0, 0, 0), (0.14, 0.24, 0.10)))
    link("torso", TORSO, ((0, 0, 0.20), (0.16, 0.30, 0.40)))
    joint("torso_fixed", "fixed", "pelvis", "torso", TORSO_IN_PELVIS)
    links = leg_links()
    for side in ("l", "r"):
        parent = "pelvis"
        for jname, axis, origin, child in leg_joints(side):
            link(f"{side}_{child}", links[child])
            joint(f"{side}_{jname}", "revolute", parent, f"{side}_{child}", origin, axis, JOINT_LIMITS[jname])
            parent = f"{side}_{child}"
        link(f"{side}_ankle_ft")  # the sensor frame: massless
        joint(f"{side}_ankle_ft_fixed", "fixed", parent, f"{side}_ankle_ft", ANKLE_TO_SENSOR)
        link(f"{side}_sole", links["sole"], ((0, 0, SOLE_THICKNESS / 2), (SOLE_LENGTH, SOLE_WIDTH, SOLE_THICKNESS)))
        joint(f"{side}_sole_fixed", "fixed", f"{side}_ankle_ft", f"{side}_sole", SENSOR_TO_SOLE)
    write_xml(robot, path)


def write_mjcf(path):
    """The robot as MJCF, body for body the URDF above (fixed links become jointless bodies)."""
    root = ET.Element("mujoco", model="copzmp_biped")
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    default = ET.SubElement(root, "default")
    ET.SubElement(default, "joint", armature=fmt(ARMATURE), damping="0")
    ET.SubElement(default, "geom", contype="0", conaffinity="0", rgba="0.7 0.7 0.8 1")
    ET.SubElement(default, "position", kp=fmt(KP), kv=fmt(KV))
    world = ET.SubElement(root, "worldbody")

    def inertial(body, mci):
        m, c, inertia = mci
        ET.SubElement(
            body, "inertial", pos=vec(c), mass=fmt(m),
            fullinertia=vec([inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]]),
        )

    pelvis = ET.SubElement(world, "body", name="pelvis", pos="0 0 1")
    ET.SubElement(pelvis, "freejoint", name="base")
    inertial(pelvis, PELVIS)
    ET.SubElement(pelvis, "geom", type="box", size=vec((0.07, 0.12, 0.05)))
    torso = ET.SubElement(pelvis, "body", name="torso", pos=vec(TORSO_IN_PELVIS))
    inertial(torso, TORSO)
    ET.SubElement(torso, "geom", type="box", pos="0 0 0.2", size=vec((0.08, 0.15, 0.20)))
    links = leg_links()
    for side in ("l", "r"):
        parent = pelvis
        for jname, axis, origin, child in leg_joints(side):
            body = ET.SubElement(parent, "body", name=f"{side}_{child}", pos=vec(origin))
            ET.SubElement(body, "joint", name=f"{side}_{jname}", axis=vec(axis), range=vec(JOINT_LIMITS[jname]))
            inertial(body, links[child])
            if child in ("thigh", "shank"):
                ET.SubElement(body, "geom", type="capsule", fromto=vec((0, 0, -0.03, 0, 0, -0.27)), size="0.04")
            parent = body
        sole_pos = np.asarray(ANKLE_TO_SENSOR) + np.asarray(SENSOR_TO_SOLE)
        sole = ET.SubElement(parent, "body", name=f"{side}_sole", pos=vec(sole_pos))
        inertial(sole, links["sole"])
        ET.SubElement(
            sole, "geom", name=f"{side}_sole_box", type="box", contype="1", conaffinity="0",
            pos=vec((0, 0, SOLE_THICKNESS / 2)), size=vec((SOLE_LENGTH / 2, SOLE_WIDTH / 2, SOLE_THICKNESS / 2)),
            friction=f"{fmt(FRICTION)} 0.005 0.0001", rgba="0.3 0.3 0.3 1",
        )
        ET.SubElement(sole, "site", name=f"{side}_ankle_ft", pos=vec(SENSOR_IN_SOLE), size="0.01")
        ET.SubElement(sole, "site", name=f"{side}_sole", pos="0 0 0", size="0.005")
    act = ET.SubElement(root, "actuator")
    for j in JOINTS:
        gains = dict(kp=fmt(KP_ANKLE), kv=fmt(KV_ANKLE)) if "ankle" in j else {}
        ET.SubElement(act, "position", name=j, joint=j, **gains)
    sensor = ET.SubElement(root, "sensor")
    for side in ("l", "r"):
        ET.SubElement(sensor, "force", name=f"{side}_ft_force", site=f"{side}_ankle_ft")
        ET.SubElement(sensor, "torque", name=f"{side}_ft_torque", site=f"{side}_ankle_ft")
    write_xml(root, path)


# --------------------------------------------------------------------------------------------------
# Trials: terrain and foot placement.
# --------------------------------------------------------------------------------------------------

TIMESTEP = 0.0005  # s
LOG_EVERY = 10  # physics steps per logged sample: 200 Hz
BAG_JOINTS_EVERY = 4  # the MCAP bag (flat trial): joint states and base odometry at 500 Hz,
BAG_FT_EVERY = 2  # F/T wrenches at 1 kHz
SETTLE_STEPS = 2000  # 1 s with the initial posture before logging starts
HIP_HEIGHT = 0.61  # m, hip centres above the floor during the trial
LIFT = 0.04  # m, swing foot lift along its surface normal
SLOPE_DEG = 15.0
STAIR_HEIGHT = 0.08
# Phases of the logged motion (s): hold, shift CoM left, hold, lift right, hold up, lower, hold,
# shift back, hold.
T_SHIFT = (0.5, 2.5)
T_LIFT = (3.0, 3.6)
T_LOWER = (3.9, 4.5)
T_BACK = (5.0, 7.0)
T_END = 7.5
SOLE_X = 0.02  # sole centres 2 cm ahead of the pelvis origin, so the ankles sit under the hips


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


class Trial:
    def __init__(self, name, description, right_sole_pos, right_sole_rot, surfaces, geoms):
        self.name = name
        self.description = description
        self.left_sole = (np.array([SOLE_X, HIP_Y, 0.0]), np.eye(3))
        self.right_sole = (np.asarray(right_sole_pos, float), right_sole_rot)
        self.surfaces = surfaces  # (name, point, normal), contact surface of left then right
        self.geoms = geoms  # extra MJCF geoms of the terrain


def trials():
    floor = ("floor", (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    flat = Trial("flat", "weight shift onto the left foot, right foot lifted and put down; flat floor",
                 (SOLE_X, -HIP_Y, 0.0), np.eye(3), [floor, floor], [])
    tread_top = (SOLE_X, -HIP_Y, STAIR_HEIGHT)
    stair = Trial(
        "stair",
        f"weight shift onto the left foot (floor), right foot on a stair tread {STAIR_HEIGHT * 100:.0f} cm higher lifted and put down",
        tread_top, np.eye(3), [floor, ("tread", tread_top, (0.0, 0.0, 1.0))],
        [dict(name="tread", type="box", pos=vec((SOLE_X, -HIP_Y, STAIR_HEIGHT / 2)), size=vec((0.20, 0.10, STAIR_HEIGHT / 2)))],
    )
    a = -math.radians(SLOPE_DEG)  # rotation about y that lifts the toe
    r_plate = rot_y(a)
    n = r_plate[:, 2]
    p = np.array([SOLE_X, -HIP_Y, 0.05])
    half_t = 0.015
    slope = Trial(
        "slope",
        f"weight shift onto the left foot (floor), right foot on a plate inclined {SLOPE_DEG:.0f} deg (toe up) lifted and put down",
        p, r_plate, [floor, ("plate", tuple(p), tuple(n))],
        [dict(name="plate", type="box", pos=vec(p - half_t * n), size=vec((0.18, 0.10, half_t)),
              euler=f"0 {fmt(a)} 0")],
    )
    return [flat, stair, slope]


def write_scene(trial, path):
    root = ET.Element("mujoco", model=f"copzmp_biped_{trial.name}")
    ET.SubElement(root, "include", file="biped.xml")
    ET.SubElement(root, "option", timestep=fmt(TIMESTEP), integrator="Euler", cone="pyramidal",
                  solver="Newton", iterations="100", tolerance="1e-12")
    default = ET.SubElement(root, "default")
    # Stiff contacts: time constant 4 ms (>= 2 timesteps), critically damped.
    ET.SubElement(default, "geom", solref="0.004 1", solimp="0.99 0.999 0.0005")
    world = ET.SubElement(root, "worldbody")
    common = dict(contype="0", conaffinity="1", friction=f"{fmt(FRICTION)} 0.005 0.0001", rgba="0.8 0.8 0.7 1")
    ET.SubElement(world, "geom", name="floor", type="plane", size="2 2 0.1", **common)
    for g in trial.geoms:
        ET.SubElement(world, "geom", **g, **common)
    write_xml(root, path)


# --------------------------------------------------------------------------------------------------
# Analytic leg inverse kinematics and the weight-shift trajectory.
# --------------------------------------------------------------------------------------------------


def leg_ik(pelvis_pos, pelvis_rot, side, sole_pos, sole_rot):
    """Joint angles (yaw, roll, pitch, knee, ankle pitch, ankle roll) putting the sole frame at the
    world pose (sole_pos, sole_rot) with the pelvis at (pelvis_pos, pelvis_rot).

    The three hip axes intersect at the hip centre and the two ankle axes at the ankle centre, so the
    leg decouples: the knee from the hip-ankle distance, the ankle from the direction of the hip seen
    from the foot, the hip from the remaining rotation.
    """
    s = 1.0 if side == "l" else -1.0
    hip = pelvis_pos + pelvis_rot @ np.array([0.0, s * HIP_Y, HIP_Z])
    ankle = sole_pos + sole_rot @ np.asarray(ANKLE_IN_SOLE)
    r = sole_rot.T @ (hip - ankle)  # hip centre seen from the ankle, foot axes
    d = np.linalg.norm(r)
    cos_knee = (THIGH**2 + SHANK**2 - d**2) / (2 * THIGH * SHANK)
    if not -1.0 < cos_knee < 1.0:
        raise ValueError(f"leg {side}: target out of reach (hip-ankle distance {d:.4f} m)")
    knee = math.pi - math.acos(cos_knee)
    roll = math.atan2(r[1], r[2])
    alpha = math.asin(THIGH * math.sin(math.pi - knee) / d)
    pitch = -math.atan2(r[0], math.copysign(math.hypot(r[1], r[2]), r[2])) - alpha
    # pelvis_rot * Rz(y) Rx(r) Ry(p) * Ry(knee + ankle_pitch) Rx(ankle_roll) = sole_rot
    r_hip = pelvis_rot.T @ sole_rot @ rot_x(roll).T @ rot_y(knee + pitch).T
    yaw = math.atan2(-r_hip[0, 1], r_hip[1, 1])
    hroll = math.atan2(r_hip[2, 1], -r_hip[0, 1] * math.sin(yaw) + r_hip[1, 1] * math.cos(yaw))
    hpitch = math.atan2(-r_hip[2, 0], r_hip[2, 2])
    return [yaw, hroll, hpitch, knee, pitch, roll]


def smooth(t, t0, t1):
    """Minimum-jerk blend 0 -> 1 between t0 and t1 (zero velocity and acceleration at both ends)."""
    if t <= t0:
        return 0.0
    if t >= t1:
        return 1.0
    u = (t - t0) / (t1 - t0)
    return u**3 * (10 - 15 * u + 6 * u**2)


class Planner:
    """Reference joint angles at time t: IK of the pelvis and feet poses, the pelvis placed so that
    the whole-body CoM (MuJoCo's own, at the reference posture) follows the CoM target."""

    def __init__(self, model, trial):
        self.model = model
        self.data = mujoco.MjData(model)
        self.trial = trial
        lc = trial.left_sole[0][:2]
        rc = trial.right_sole[0][:2]
        self.com_mid = 0.5 * (lc + rc)
        self.com_left = lc.copy()
        self.offset = np.zeros(2)  # pelvis xy minus CoM xy, refined by fixed-point iteration
        self.qadr = [model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in JOINTS]
        self.pelvis_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "pelvis")

    def feet(self, t):
        lp, lr = self.trial.left_sole
        rp, rr = self.trial.right_sole
        h = LIFT * (smooth(t, *T_LIFT) - smooth(t, *T_LOWER))
        return (lp, lr), (rp + h * rr[:, 2], rr)

    def com_target(self, t):
        w = smooth(t, *T_SHIFT) - smooth(t, *T_BACK)
        return (1 - w) * self.com_mid + w * self.com_left

    def qpos(self, t, iterations=3):
        (lp, lr), (rp, rr) = self.feet(t)
        target = self.com_target(t)
        q = np.zeros(self.model.nq)
        for _ in range(iterations):
            pelvis_pos = np.array([*(target + self.offset), HIP_HEIGHT - HIP_Z])
            ql = leg_ik(pelvis_pos, np.eye(3), "l", lp, lr)
            qr = leg_ik(pelvis_pos, np.eye(3), "r", rp, rr)
            q[:] = 0.0
            q[0:3] = pelvis_pos
            q[3] = 1.0
            for a, v in zip(self.qadr, ql + qr):
                q[a] = v
            self.data.qpos[:] = q
            mujoco.mj_kinematics(self.model, self.data)
            mujoco.mj_comPos(self.model, self.data)
            com = self.data.subtree_com[self.pelvis_id][:2]
            self.offset += target - com
        return q


def check_ik(model, planner):
    """Forward kinematics of the IK solution must put both soles on their targets."""
    data = mujoco.MjData(model)
    worst = 0.0
    for t in np.linspace(0.0, T_END, 16):
        q = planner.qpos(float(t))
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        for side, (p, r) in zip(("l", "r"), planner.feet(float(t))):
            sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"{side}_sole")
            worst = max(worst, np.abs(data.site_xpos[sid] - p).max(),
                        np.abs(data.site_xmat[sid].reshape(3, 3) - r).max())
    if worst > 1e-9:
        raise AssertionError(f"IK/FK mismatch {worst:.3g}")
    return worst


# --------------------------------------------------------------------------------------------------
# Simulation and logging.
# --------------------------------------------------------------------------------------------------


def contact_wrenches(model, data, sole_geoms, f6):
    """True total contact wrench on each sole, world frame, moment about the world origin."""
    out = np.zeros((2, 6))
    for i in range(data.ncon):
        c = data.contact[i]
        for k, g in enumerate(sole_geoms):
            if g in (c.geom1, c.geom2):
                mujoco.mj_contactForce(model, data, i, f6)
                frame = c.frame.reshape(3, 3)
                f = frame.T @ f6[:3]  # force on geom2, world
                tau = frame.T @ f6[3:]
                if c.geom1 == g:
                    f, tau = -f, -tau
                out[k, :3] += f
                out[k, 3:] += np.cross(c.pos, f) + tau
    return out


def simulate(trial, scene_path):
    model = mujoco.MjModel.from_xml_path(scene_path)
    data = mujoco.MjData(model)
    planner = Planner(model, trial)
    ik_err = check_ik(model, planner)
    planner.offset[:] = 0.0
    sole_geoms = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"{s}_sole_box") for s in ("l", "r")]
    sens = {}
    for s in ("l", "r"):
        sens[s] = (model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, f"{s}_ft_force")],
                   model.sensor_adr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, f"{s}_ft_torque")])
    site = {s: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"{s}_ankle_ft") for s in ("l", "r")}
    act = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, j) for j in JOINTS]
    jq = [model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in JOINTS]
    jv = [model.jnt_dofadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in JOINTS]
    pelvis = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "pelvis")
    sole_body = {s: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"{s}_sole") for s in ("l", "r")}
    total_mass = float(model.body_subtreemass[pelvis])

    # Initial posture, 0.5 mm above the ground, at rest.
    q0 = planner.qpos(0.0, iterations=6)
    data.qpos[:] = q0
    data.qpos[2] += 0.0005
    data.qvel[:] = 0.0
    n_log = int(round(T_END / TIMESTEP)) // LOG_EVERY + 1
    n_steps = SETTLE_STEPS + (n_log - 1) * LOG_EVERY + 1
    f6 = np.zeros(6)
    rows = dict(motion=[], ft=[], truth=[], sensor_pose=[], foot_inertia=[], bag_joints=[], bag_ft=[])
    momentum = np.zeros((n_steps + 1, 6))  # linear momentum, angular momentum about world origin
    com_all = np.zeros((n_steps + 1, 3))
    log_steps = []
    max_pen = 0.0
    for k in range(n_steps + 1):
        t = (k - SETTLE_STEPS) * TIMESTEP
        q_ref = planner.qpos(max(t, 0.0), iterations=2)
        data.ctrl[act] = q_ref[jq]
        mujoco.mj_forward(model, data)
        mujoco.mj_subtreeVel(model, data)
        c = data.subtree_com[pelvis].copy()
        p_lin = total_mass * data.subtree_linvel[pelvis]
        momentum[k, :3] = p_lin
        momentum[k, 3:] = data.subtree_angmom[pelvis] + np.cross(c, p_lin)
        com_all[k] = c
        if k >= SETTLE_STEPS and k < n_steps and (k - SETTLE_STEPS) % BAG_FT_EVERY == 0:
            step = k - SETTLE_STEPS
            ft = [step]
            for s in ("l", "r"):
                fa, ta = sens[s]
                ft += list(-data.sensordata[fa:fa + 3]) + list(-data.sensordata[ta:ta + 3])
            rows["bag_ft"].append(ft)
            if step % BAG_JOINTS_EVERY == 0:
                rows["bag_joints"].append([step, *data.qpos[0:7], *data.qvel[0:6], *data.qpos[jq], *data.qvel[jv]])
        if k >= SETTLE_STEPS and (k - SETTLE_STEPS) % LOG_EVERY == 0 and k < n_steps:
            log_steps.append(k)
            rot = data.xmat[pelvis].reshape(3, 3)
            mot = [t, *data.qpos[0:7], *data.qvel[0:3], *(rot @ data.qvel[3:6]),
                   *data.qacc[0:3], *(rot @ data.qacc[3:6])]
            mot += list(data.qpos[jq]) + list(data.qvel[jv]) + list(data.qacc[jv])
            rows["motion"].append(mot)
            ft = [t]
            for s in ("l", "r"):
                fa, ta = sens[s]
                # MuJoCo: wrench of the parent (leg side) on the site body (foot side). Negated.
                ft += list(-data.sensordata[fa:fa + 3]) + list(-data.sensordata[ta:ta + 3])
            rows["ft"].append(ft)
            rows["truth"].append([t, *contact_wrenches(model, data, sole_geoms, f6).ravel()])
            # Diagnostic only (not logged): the inertial wrench of the part below each sensor,
            # m (a - g) and I dw/dt + w x I w, world axes, used to explain the F/T residuals.
            inert = []
            for s in ("l", "r"):
                b = sole_body[s]
                acc = np.zeros(6)
                mujoco.mj_objectAcceleration(model, data, mujoco.mjtObj.mjOBJ_BODY, b, acc, 0)
                vel = np.zeros(6)
                mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, b, vel, 0)
                r_i = data.ximat[b].reshape(3, 3)
                i_w = r_i @ np.diag(model.body_inertia[b]) @ r_i.T
                inert.append((model.body_mass[b] * acc[3:], i_w @ acc[:3] + np.cross(vel[:3], i_w @ vel[:3]),
                              data.xipos[b].copy()))
            rows["foot_inertia"].append(inert)
            rows["sensor_pose"].append([(data.site_xpos[site[s]].copy(), data.site_xmat[site[s]].reshape(3, 3).copy()) for s in ("l", "r")])
            if data.ncon:
                max_pen = max(max_pen, max(-data.contact[i].dist for i in range(data.ncon)))
        if k < n_steps:
            mujoco.mj_step(model, data)
    # Momentum rate by forward differences, consistent with MuJoCo's semi-implicit Euler step.
    rate = np.array([(momentum[k + 1] - momentum[k]) / TIMESTEP for k in log_steps])
    com = np.array([com_all[k] for k in log_steps])
    return dict(model=model, rows=rows, rate=rate, com=com, mass=total_mass, ik_err=ik_err, max_pen=max_pen)


# --------------------------------------------------------------------------------------------------
# Validation.
# --------------------------------------------------------------------------------------------------

GRAVITY = np.array([0.0, 0.0, -9.81])
MIN_NORMAL_FORCE = 5.0  # N, as copzmp::balance::DEFAULT_MIN_NORMAL_FORCE


def point_on_plane(force, moment_o, point, normal):
    """Point of the plane (point, normal) where the wrench's moment is normal to the plane
    (CoP / ZMP, eq. (13) of Sardain & Bessonnet): p = a + n x M_a / (F . n)."""
    n = np.asarray(normal, float)
    n = n / np.linalg.norm(n)
    a = np.asarray(point, float)
    m_a = moment_o - np.cross(a, force)
    fn = force @ n
    if fn < MIN_NORMAL_FORCE:
        return None
    return a + np.cross(n, m_a) / fn


def ft_ground_wrench(reading, sensor_pos, sensor_rot, m_below, c_below):
    """Ground wrench on the foot (world, moment about the origin) from an F/T reading: the reading
    plus the weight of what is below the sensor (quasi-static compensation)."""
    f_s = sensor_rot @ reading[:3]
    m_s = sensor_rot @ reading[3:]  # about the sensor origin
    c = sensor_pos + sensor_rot @ c_below
    weight = m_below * GRAVITY
    f = f_s - weight
    m_at_sensor = m_s - np.cross(c - sensor_pos, weight)
    return f, m_at_sensor + np.cross(sensor_pos, f)


LOADED = 50.0  # N: a foot carrying at least this is "loaded"; lighter is lift-off/touch-down
QUIET = 0.25  # s: a sample this far from every lift-off and touch-down (of either foot) is quiet
QUASI_STATIC = f">= {LOADED:.0f} N, quiet"


def quiet_samples(trial, truth_rows):
    """True where no foot lifts off or touches down (true normal force crossing 5 N) within QUIET s."""
    t = np.array([r[0] for r in truth_rows])
    w = np.array([r[1:] for r in truth_rows]).reshape(len(t), 2, 6)
    flags = np.stack([w[:, k, :3] @ np.asarray(trial.surfaces[k][2]) >= MIN_NORMAL_FORCE for k in range(2)], 1)
    changed = np.flatnonzero(np.any(flags[1:] != flags[:-1], axis=1))
    events = 0.5 * (t[changed] + t[changed + 1])
    if len(events) == 0:
        return np.ones(len(t), bool)
    return np.min(np.abs(t[:, None] - events[None, :]), axis=1) >= QUIET


def validate(trial, sim):
    """Residuals (m) of the CoP and ZMP comparisons, grouped for the tables of docs/examples.md.

    Per foot, by that foot's true normal force: CoP from the F/T sensor (quasi-static mass
    compensation, as copzmp does it) vs CoP of MuJoCo's contact forces, on the foot's surface
    plane; and the same with the foot's inertial wrench added, which must leave ~0.
    Whole robot, by support phase: the ZMP from MuJoCo's momentum vs the CoP of the total true
    contact wrench and vs the CoP of the total F/T ground wrench (feet with >= 5 N only), on the
    floor plane. (On the stair and slope trials this point on the floor plane is a pseudo point,
    but it is the same point for equal wrenches, which is what is checked.)
    """
    m_below, c_below = mass_below_sensor()
    rows = sim["rows"]
    per_foot = {}  # (quantity, bin) -> errors
    whole = {}

    def add(table, key, col, err):
        table.setdefault((key, col), []).append(err)
        table.setdefault((key, "all"), []).append(err)

    floor = trial.surfaces[0]
    quiet = quiet_samples(trial, rows["truth"])
    for i, t_row in enumerate(rows["truth"]):
        truth = np.array(t_row[1:]).reshape(2, 6)
        ft = np.array(rows["ft"][i][1:]).reshape(2, 6)
        total_ft_f = np.zeros(3)
        total_ft_m = np.zeros(3)
        in_contact = 0
        for k, side in enumerate(("left", "right")):
            sp, sr = rows["sensor_pose"][i][k]
            f, m = ft_ground_wrench(ft[k], sp, sr, m_below, c_below)
            _, point, normal = trial.surfaces[k]
            fn_truth = truth[k, :3] @ np.asarray(normal)
            in_contact += fn_truth >= MIN_NORMAL_FORCE
            if f @ np.asarray(normal) >= MIN_NORMAL_FORCE:  # a foot in contact, as copzmp decides
                total_ft_f += f
                total_ft_m += m
            cop_truth = point_on_plane(truth[k, :3], truth[k, 3:], point, normal)
            cop_ft = point_on_plane(f, m, point, normal)
            if cop_truth is None or cop_ft is None:
                continue
            col = f">= {LOADED:.0f} N" if fn_truth >= LOADED else f"{MIN_NORMAL_FORCE:.0f}-{LOADED:.0f} N"
            add(per_foot, f"CoP F/T vs truth, {side}", col, np.linalg.norm(cop_ft - cop_truth))
            if fn_truth >= LOADED and quiet[i]:
                per_foot.setdefault((f"CoP F/T vs truth, {side}", QUASI_STATIC), []).append(np.linalg.norm(cop_ft - cop_truth))
            # The same with the foot's inertial wrench added (MuJoCo's accelerations): what is left
            # of the residual once the quasi-static compensation is made exact.
            f_i, tau_i, c_i = rows["foot_inertia"][i][k]
            weight = m_below * GRAVITY
            f_d = f + f_i + weight  # m (a - g) replaces -m g
            m_d = m + np.cross(c_i, f_i + weight) + tau_i
            cop_d = point_on_plane(f_d, m_d, point, normal)
            if cop_d is not None:
                add(per_foot, f"CoP F/T + foot inertia vs truth, {side}", col, np.linalg.norm(cop_d - cop_truth))
        # ZMP from MuJoCo's momentum: contact wrench = dP/dt - m g, dL_O/dt - c x m g
        rate = sim["rate"][i]
        c = sim["com"][i]
        f_gi = rate[:3] - sim["mass"] * GRAVITY
        m_gi = rate[3:] - np.cross(c, sim["mass"] * GRAVITY)
        zmp = point_on_plane(f_gi, m_gi, floor[1], floor[2])
        cop_tot = point_on_plane(truth[:, :3].sum(0), truth[:, 3:].sum(0), floor[1], floor[2])
        cop_tot_ft = point_on_plane(total_ft_f, total_ft_m, floor[1], floor[2])
        col = {2: "double support", 1: "single support"}.get(int(in_contact), "no contact")
        if zmp is not None and cop_tot is not None:
            add(whole, "ZMP (momentum) vs CoP truth", col, np.linalg.norm(zmp - cop_tot))
        if zmp is not None and cop_tot_ft is not None:
            add(whole, "ZMP (momentum) vs CoP F/T", col, np.linalg.norm(zmp - cop_tot_ft))
            if quiet[i]:
                whole.setdefault(("ZMP (momentum) vs CoP F/T", "quiet"), []).append(np.linalg.norm(zmp - cop_tot_ft))
    return per_foot, whole


def print_table(title, stats, cols, out):
    keys = []
    for k, _ in stats:
        if k not in keys:
            keys.append(k)
    out.append(f"\n{title}: max (RMS) [samples] of the distance, mm\n")
    out.append("| quantity | " + " | ".join(cols) + " |")
    out.append("| --- |" + " --- |" * len(cols))
    for k in keys:
        cells = []
        for col in cols:
            e = stats.get((k, col))
            cells.append("-" if not e else f"{max(e) * 1e3:.3g} ({math.sqrt(np.mean(np.square(e))) * 1e3:.3g}) [{len(e)}]")
        out.append(f"| {k} | " + " | ".join(cells) + " |")


# --------------------------------------------------------------------------------------------------
# Output files.
# --------------------------------------------------------------------------------------------------


def write_csv(path, header, rows):
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{x:.7g}" for x in r) + "\n")


# --------------------------------------------------------------------------------------------------
# The flat trial as a ROS 2 bag (MCAP, CDR), as rosbag2 would record it from the robot.
# --------------------------------------------------------------------------------------------------

# Message definitions (ros2msg text, as rosbag2 stores them: the type, then each dependency after a
# line of "=" and "MSG: pkg/Type"), field for field from ROS 2 common_interfaces.
_SEP = "=" * 80 + "\n"
_TIME = "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
_HEADER = "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"
_VECTOR3 = "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"
_POINT = "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n"
_QUATERNION = "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
MSGDEFS = {
    "sensor_msgs/msg/JointState": "std_msgs/Header header\nstring[] name\nfloat64[] position\n"
    "float64[] velocity\nfloat64[] effort\n" + _SEP + _HEADER + _SEP + _TIME,
    "nav_msgs/msg/Odometry": "std_msgs/Header header\nstring child_frame_id\n"
    "geometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n"
    + _SEP + _HEADER + _SEP + _TIME
    + _SEP + "MSG: geometry_msgs/PoseWithCovariance\ngeometry_msgs/Pose pose\nfloat64[36] covariance\n"
    + _SEP + "MSG: geometry_msgs/Pose\ngeometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"
    + _SEP + _POINT + _SEP + _QUATERNION
    + _SEP + "MSG: geometry_msgs/TwistWithCovariance\ngeometry_msgs/Twist twist\nfloat64[36] covariance\n"
    + _SEP + "MSG: geometry_msgs/Twist\ngeometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n"
    + _SEP + _VECTOR3,
    "geometry_msgs/msg/WrenchStamped": "std_msgs/Header header\ngeometry_msgs/Wrench wrench\n"
    + _SEP + _HEADER + _SEP + _TIME
    + _SEP + "MSG: geometry_msgs/Wrench\ngeometry_msgs/Vector3 force\ngeometry_msgs/Vector3 torque\n"
    + _SEP + _VECTOR3,
}
BAG_START_NS = 1_765_000_000_000_000_000  # header stamps are wall-clock (epoch) times, as on a robot
STEP_NS = int(round(TIMESTEP * 1e9))
COVARIANCE = [0.0] * 36


def r7(x):
    """The value the CSV files hold (7 significant digits), so the bag and the CSV trial carry the
    same numbers at their common instants."""
    return float(f"{x:.7g}")


def write_bag(path, sim):
    """``flat/run.mcap``: ``/joint_states`` (sensor_msgs/JointState, positions and velocities) and
    ``/odom`` (nav_msgs/Odometry of the pelvis, twist in the pelvis frame as REP 105 says) at 500 Hz,
    ``/left_ankle_ft`` and ``/right_ankle_ft`` (geometry_msgs/WrenchStamped in the sensor frames) at
    1 kHz. Messages are written in log-time order; log time = stamp + a transport delay, longer for
    the F/T messages and varying (0.2-1.4 ms), so some F/T messages are logged after a later one
    (copzmp sorts by header stamp)."""
    from mcap_ros2.writer import Writer  # pinned in .ci/run and tools/check_examples.sh

    events = []
    for row in sim["rows"]["bag_joints"]:
        step, q = row[0], row[1:]
        stamp = BAG_START_NS + step * STEP_NS
        qb, vb, qj, vj = q[0:7], q[7:13], q[13:13 + len(JOINTS)], q[13 + len(JOINTS):]
        w, x, y, z = (r7(c) for c in qb[3:7])
        rmat = np.zeros(9)
        mujoco.mju_quat2Mat(rmat, np.array([w, x, y, z]))
        rmat = rmat.reshape(3, 3)
        lin = rmat.T @ np.array([r7(c) for c in vb[0:3]])  # world -> pelvis frame
        ang = [r7(c) for c in vb[3:6]]  # MuJoCo: already in the pelvis frame
        header = {"stamp": {"sec": stamp // 10**9, "nanosec": stamp % 10**9}, "frame_id": ""}
        events.append((stamp + 300_000, 0, "/joint_states", {
            "header": header, "name": JOINTS, "position": [r7(c) for c in qj],
            "velocity": [r7(c) for c in vj], "effort": []}))
        events.append((stamp + 400_000, 1, "/odom", {
            "header": dict(header, frame_id="world"), "child_frame_id": "pelvis",
            "pose": {"pose": {"position": {"x": r7(qb[0]), "y": r7(qb[1]), "z": r7(qb[2])},
                              "orientation": {"x": x, "y": y, "z": z, "w": w}},
                     "covariance": COVARIANCE},
            "twist": {"twist": {"linear": dict(zip("xyz", (float(c) for c in lin))),
                                "angular": dict(zip("xyz", ang))},
                      "covariance": COVARIANCE}}))
    for i, row in enumerate(sim["rows"]["bag_ft"]):
        step, f = row[0], row[1:]
        stamp = BAG_START_NS + step * STEP_NS
        delay = 200_000 + 600_000 * (i % 3)  # ns: 0.2, 0.8, 1.4 ms, so arrivals overtake stamps
        for k, (topic, frame) in enumerate((("/left_ankle_ft", "l_ankle_ft"), ("/right_ankle_ft", "r_ankle_ft"))):
            w6 = [r7(c) for c in f[6 * k:6 * k + 6]]
            events.append((stamp + delay, 2 + k, topic, {
                "header": {"stamp": {"sec": stamp // 10**9, "nanosec": stamp % 10**9}, "frame_id": frame},
                "wrench": {"force": dict(zip("xyz", w6[0:3])), "torque": dict(zip("xyz", w6[3:6]))}}))
    events.sort(key=lambda e: (e[0], e[1]))
    with open(path, "wb") as f:
        writer = Writer(f)
        schemas = {t: writer.register_msgdef(t, d) for t, d in MSGDEFS.items()}
        types = {"/joint_states": "sensor_msgs/msg/JointState", "/odom": "nav_msgs/msg/Odometry",
                 "/left_ankle_ft": "geometry_msgs/msg/WrenchStamped",
                 "/right_ankle_ft": "geometry_msgs/msg/WrenchStamped"}
        for seq, (log_time, _, topic, msg) in enumerate(events):
            writer.write_message(topic, schemas[types[topic]], msg, log_time=log_time,
                                 publish_time=log_time, sequence=seq)
        writer.finish()


def write_trial_toml(trial, path, bag=False):
    """``<trial>.toml``; with ``bag``, ``<trial>_mcap.toml``: the same trial read from its ROS 2 bag
    (motion from /joint_states and /odom, F/T from /left_ankle_ft and /right_ankle_ft, the
    sensor links named by the messages' frame_id)."""
    m_below, c_below = mass_below_sensor()
    hx, hy = SOLE_LENGTH / 2, SOLE_WIDTH / 2
    fp = f"[[{fmt(-hx)}, {fmt(-hy)}], [{fmt(hx)}, {fmt(-hy)}], [{fmt(hx)}, {fmt(hy)}], [{fmt(-hx)}, {fmt(hy)}]]"
    lines = [
        "# Generated by tools/generate_examples.py (MuJoCo simulation): do not edit.",
        "[trial]",
        f'name = "{trial.name}_mcap"' if bag else f'name = "{trial.name}"',
        (f'description = "{trial.description}; from the ROS 2 bag (joint states 500 Hz, F/T 1 kHz)"' if bag
         else f'description = "{trial.description}"'),
        "gravity = [0.0, 0.0, -9.81]",
        f"min_normal_force = {fmt(MIN_NORMAL_FORCE)}",
        "",
        "[model]",
        'urdf = "biped/biped.urdf"',
        "floating_base = true",
        "",
        "[motion]",
    ]
    if bag:
        lines += [f'file = "{trial.name}/run.mcap"', 'joint_states = "/joint_states"', 'base_pose = "/odom"', ""]
    else:
        lines += [f'file = "{trial.name}/motion.csv"', ""]
    seen = set()
    for name, point, normal in trial.surfaces:
        if name in seen:
            continue
        seen.add(name)
        lines += ["[[surface]]", f'name = "{name}"', f"point = [{', '.join(fmt(x) for x in point)}]",
                  f"normal = [{', '.join(fmt(x) for x in normal)}]", ""]
    for k, (cname, side) in enumerate((("left", "l"), ("right", "r"))):
        lines += [
            "[[contact]]",
            f'name = "{cname}"',
            f'link = "{side}_sole"',
            f'surface = "{trial.surfaces[k][0]}"',
            f"footprint = {fp}",
            f"friction = {fmt(FRICTION)}",
            "",
            "[contact.sensor]",
            'kind = "ft"',
            *([f'file = "{trial.name}/run.mcap"', f'topic = "/{cname}_ankle_ft"'] if bag else
              [f'file = "{trial.name}/ft.csv"', f'link = "{side}_ankle_ft"']),
            f"mass_below = {fmt(m_below)}",
            f"com_below = [{', '.join(fmt(x) for x in c_below)}]",
            "bias = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
            "",
        ]
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write("\n".join(lines))


def urdf_mass(path):
    return sum(float(m.get("value")) for m in ET.parse(path).getroot().iter("mass"))


def check_urdf_in_mujoco(urdf_path, model, planner):
    """MuJoCo's own URDF importer on biped.urdf against the MJCF we simulate: same mass and CoM of
    each leg (the importer fuses the fixed-base root into the world, so legs only) at several
    postures of the trial. Returns the largest CoM difference, m."""
    u_model = mujoco.MjModel.from_xml_path(urdf_path)
    u_data, m_data = mujoco.MjData(u_model), mujoco.MjData(model)
    worst = 0.0
    for t in np.linspace(0.0, T_END, 7):
        q = planner.qpos(float(t))
        m_data.qpos[:] = q
        m_data.qpos[0:7] = [0, 0, 0, 1, 0, 0, 0]  # pelvis at the world origin, as in the import
        for j in JOINTS:
            u_data.qpos[u_model.joint(j).qposadr[0]] = q[model.joint(j).qposadr[0]]
        for m_, d_ in ((model, m_data), (u_model, u_data)):
            mujoco.mj_kinematics(m_, d_)
            mujoco.mj_comPos(m_, d_)
        for side in ("l", "r"):
            b = f"{side}_hip_yaw_link"
            dm = abs(model.body_subtreemass[model.body(b).id] - u_model.body_subtreemass[u_model.body(b).id])
            dc = np.abs(m_data.subtree_com[model.body(b).id] - u_data.subtree_com[u_model.body(b).id]).max()
            if dm > 1e-9:
                raise AssertionError(f"{b}: URDF and MJCF masses differ by {dm} kg")
            worst = max(worst, dc)
    if worst > 1e-9:
        raise AssertionError(f"URDF (MuJoCo import) and MJCF leg CoMs differ by {worst} m")
    return worst


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--out", default=os.path.join(here, "..", "examples"), help="output folder (default: examples/)")
    ap.add_argument("--only", choices=["flat", "stair", "slope"], help="one trial only (for development)")
    args = ap.parse_args(argv)
    start = walltime.time()
    out = os.path.abspath(args.out)
    os.makedirs(os.path.join(out, "biped"), exist_ok=True)
    write_urdf(os.path.join(out, "biped", "biped.urdf"))
    write_mjcf(os.path.join(out, "biped", "biped.xml"))
    m_below, c_below = mass_below_sensor()
    report = [f"MuJoCo {mujoco.__version__}, numpy {np.__version__}",
              f"mass below each sensor {m_below:.4f} kg, CoM in the sensor frame {np.round(c_below, 6).tolist()} m"]
    header_motion = ["time", "base.x", "base.y", "base.z", "base.qw", "base.qx", "base.qy", "base.qz",
                     "base.vx", "base.vy", "base.vz", "base.wx", "base.wy", "base.wz",
                     "base.ax", "base.ay", "base.az", "base.dwx", "base.dwy", "base.dwz"]
    header_motion += JOINTS + [f"{j}.v" for j in JOINTS] + [f"{j}.a" for j in JOINTS]
    header_ft = ["time"] + [f"{s}.{c}" for s in ("left", "right") for c in ("fx", "fy", "fz", "tx", "ty", "tz")]
    header_truth = ["time"] + [f"{s}.{c}" for s in ("left", "right") for c in ("fx", "fy", "fz", "mx", "my", "mz")]
    for trial in trials():
        if args.only and trial.name != args.only:
            continue
        scene = os.path.join(out, "biped", f"scene_{trial.name}.xml")
        write_scene(trial, scene)
        sim = simulate(trial, scene)
        mj_mass = float(sim["model"].body_mass.sum())
        u_mass = urdf_mass(os.path.join(out, "biped", "biped.urdf"))
        if abs(mj_mass - u_mass) > 1e-9:
            raise AssertionError(f"URDF mass {u_mass} != MJCF mass {mj_mass}")
        urdf_com_err = check_urdf_in_mujoco(os.path.join(out, "biped", "biped.urdf"), sim["model"],
                                            Planner(sim["model"], trial))
        folder = os.path.join(out, trial.name)
        os.makedirs(folder, exist_ok=True)
        write_csv(os.path.join(folder, "motion.csv"), header_motion, sim["rows"]["motion"])
        write_csv(os.path.join(folder, "ft.csv"), header_ft, sim["rows"]["ft"])
        write_csv(os.path.join(folder, "contacts_truth.csv"), header_truth, sim["rows"]["truth"])
        write_trial_toml(trial, os.path.join(out, f"{trial.name}.toml"))
        if trial.name == "flat":
            write_bag(os.path.join(folder, "run.mcap"), sim)
            write_trial_toml(trial, os.path.join(out, f"{trial.name}_mcap.toml"), bag=True)
        per_foot, whole = validate(trial, sim)
        report.append(f"\n{trial.name}: total mass {mj_mass:.4f} kg (URDF = MJCF; MuJoCo's URDF import vs MJCF, leg CoMs "
                      f"{urdf_com_err:.1e} m), IK/FK residual {sim['ik_err']:.1e} m, "
                      f"max contact penetration {sim['max_pen'] * 1e3:.3f} mm, {len(sim['rows']['motion'])} samples")
        print_table(f"{trial.name}, per foot", per_foot,
                    [QUASI_STATIC, f">= {LOADED:.0f} N", f"{MIN_NORMAL_FORCE:.0f}-{LOADED:.0f} N", "all"], report)
        print_table(f"{trial.name}, whole robot", whole, ["quiet", "double support", "single support", "all"], report)
    report.append(f"\ngenerated in {walltime.time() - start:.1f} s")
    print("\n".join(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
