#!/usr/bin/env python3
"""Reference numbers of MuJoCo itself for the MJCF reader (crates/copzmp/tests/mjcf_mujoco.rs).

For each model (our biped, dm_control's humanoid and CMU humanoid) and each floor (flat, tilted
12 degrees), MuJoCo simulates the robot falling onto the floor under random smooth controls and
records, at 20 instants with a floor contact:
  - the motion in MuJoCo's own vectors (time, qpos*, qvel*, qacc*: data.qpos/qvel/qacc of one
    mj_forward), as a motion CSV that copzmp reads;
  - the gravito-inertial wrench, from Newton's law with the contact forces MuJoCo reports:
    R_gi = -sum f, M_gi(O) = -sum (p x f + torque) (robot-floor contacts only; self-contacts are
    internal). The script first checks that these forces do satisfy the Newton-Euler equations of
    the free joint (M qacc + bias = J^T f on the root dofs, mj_rne), to 1e-8;
  - the floor plane and the CoP of those contact forces on it (eq. 13 of Sardain & Bessonnet):
    the model ZMP must equal it.
(features: tests/data/mjcf/features/features.xml, our own model with every construct the reader
supports: ball, slide and multi-joint bodies, ref, frame, childclass, include, euler with
eulerseq, xyaxes, zaxis, axisangle, fromto, an OBJ mesh, geom groups)
and, at the first sample of the flat floor: the total mass, the mass, world CoM and world inertia
(about the CoM) of every group of MuJoCo bodies that copzmp merges into one body (a body with
joints and its jointless descendants), and the subtree mass and CoM of every body with joints.

Usage:  python3 tools/mujoco_mjcf_reference.py   (needs mujoco==4.0.1 and dm-control==1.0.52, as .ci/run)
Output: crates/copzmp/tests/data/mjcf/<model>_<floor>.csv and <model>.json
"""
import json
import os
import sys

import mujoco
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUT = os.path.join(ROOT, "crates", "copzmp", "tests", "data", "mjcf")
SAMPLES = 20
TILT_DEG = 12.0


def dm_suite():
    import dm_control

    return os.path.join(os.path.dirname(dm_control.__file__), "suite")


def models():
    return [
        ("features", os.path.join(OUT, "features", "features.xml"), "floor"),
        ("biped", os.path.join(ROOT, "examples", "biped", "scene_flat.xml"), "floor"),
        ("humanoid", os.path.join(dm_suite(), "humanoid.xml"), "floor"),
        ("humanoid_CMU", os.path.join(dm_suite(), "humanoid_CMU.xml"), "floor"),
    ]


def compile_scene(path, floor, tilt_deg):
    spec = mujoco.MjSpec.from_file(path)
    g = spec.geom(floor)
    a = np.radians(tilt_deg) / 2
    g.quat = [np.cos(a), np.sin(a), 0.0, 0.0]  # about the world x axis
    m = spec.compile()
    # The constraint solver optimises qacc; the reported forces satisfy Newton's law with it only
    # at convergence: solve to rounding (MuJoCo's default tolerance 1e-8 leaves ~1e-6 N).
    m.opt.solver = mujoco.mjtSolver.mjSOL_NEWTON
    m.opt.tolerance = 1e-15
    m.opt.iterations = 200
    return m


def root_body(m):
    free = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    assert len(free) == 1, "one free joint expected"
    return m.jnt_bodyid[free[0]], m.jnt_dofadr[free[0]]


def contact_wrench(m, d, floor_id):
    """Sum of the floor's contact forces on the robot, and their moment about the world origin."""
    f6 = np.zeros(6)
    force, moment = np.zeros(3), np.zeros(3)
    for i in range(d.ncon):
        c = d.contact[i]
        if floor_id not in (c.geom1, c.geom2):
            continue
        mujoco.mj_contactForce(m, d, i, f6)
        frame = c.frame.reshape(3, 3)  # rows: normal, tangent 1, tangent 2 (world)
        f = frame.T @ f6[:3]
        t = frame.T @ f6[3:]
        sign = 1.0 if c.geom1 == floor_id else -1.0  # the force acts on geom2
        force += sign * f
        moment += sign * (np.cross(c.pos, f) + t)
    return force, moment


def newton_residual(m, d, force, moment, root, dof):
    """Root rows of M qacc + bias - J^T f_contact (the free joint's Newton-Euler equations)."""
    res = np.zeros(m.nv)
    mujoco.mj_rne(m, d, 1, res)
    qfrc = res[dof : dof + 6] - d.qfrc_passive[dof : dof + 6]
    # Free-joint generalized force of a world wrench (force, moment about the origin): force in
    # world axes; moment about the body origin xpos, in body axes.
    rot = d.xmat[root].reshape(3, 3)
    m_at_body = moment - np.cross(d.xpos[root], force)
    gen = np.concatenate([force, rot.T @ m_at_body])
    return np.abs(qfrc - gen).max(), np.abs(gen).max()


def groups(m):
    """For every body: the body with joints (or the root) that copzmp merges it into."""
    owner = {}
    robot = root_body(m)[0]
    for b in range(1, m.nbody):
        if m.body_rootid[b] != robot:
            continue  # static bodies of the worldbody: terrain
        a = b
        while m.body_jntnum[a] == 0 and m.body_parentid[a] != 0:
            a = m.body_parentid[a]
        owner[b] = a
    return owner


def model_reference(m, d):
    owner = groups(m)
    out = {"total_mass": float(m.body_subtreemass[root_body(m)[0]]), "groups": [], "subtrees": []}
    moving = sorted(set(owner.values()))
    for g in moving:
        members = [b for b in owner if owner[b] == g]
        mass = sum(m.body_mass[b] for b in members)
        com = sum(m.body_mass[b] * d.xipos[b] for b in members) / mass if mass > 0 else d.xpos[g]
        inertia = np.zeros((3, 3))
        for b in members:
            r = d.ximat[b].reshape(3, 3)
            inertia += r @ np.diag(m.body_inertia[b]) @ r.T
            x = d.xipos[b] - com
            inertia += m.body_mass[b] * (x @ x * np.eye(3) - np.outer(x, x))
        out["groups"].append(
            {
                "frame": mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, g),
                "mass": float(mass),
                "com": com.tolist(),
                "inertia": inertia.flatten().tolist(),
                "xpos": d.xpos[g].tolist(),
                "xquat": d.xquat[g].tolist(),
            }
        )
        out["subtrees"].append(
            {
                "frame": mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, g),
                "mass": float(m.body_subtreemass[g]),
                "com": d.subtree_com[g].tolist(),
            }
        )
    out["joints"] = [
        {
            "name": mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j),
            "type": int(m.jnt_type[j]),
            "qposadr": int(m.jnt_qposadr[j]),
            "dofadr": int(m.jnt_dofadr[j]),
        }
        for j in range(m.njnt)
    ]
    return out


def simulate(name, m, floor, tilt, seed, model_json):
    d = mujoco.MjData(m)
    rng = np.random.default_rng(seed)
    root, dof = root_body(m)
    assert np.all(m.dof_damping[dof : dof + 6] == 0) and np.all(m.dof_armature[dof : dof + 6] == 0)
    floor_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, floor)
    normal = d.geom_xmat[floor_id].reshape(3, 3)[:, 2] if False else None
    mujoco.mj_forward(m, d)
    normal = d.geom_xmat[floor_id].reshape(3, 3)[:, 2].copy()
    origin = d.geom_xpos[floor_id].copy()
    ctrl = np.zeros(m.nu)
    rows, samples = [], []
    step = 0
    stride = max(1, int(round(0.01 / m.opt.timestep)))
    while len(samples) < SAMPLES and step < 200000:
        ctrl = 0.95 * ctrl + 0.05 * rng.uniform(-1, 1, m.nu) * 0.5
        d.ctrl[:] = ctrl
        mujoco.mj_forward(m, d)
        if step % stride == 0 and step * m.opt.timestep > 0.05:
            force, moment = contact_wrench(m, d, floor_id)
            if force @ normal > 0.2 * sum(m.body_mass) * 9.81:
                res, scale = newton_residual(m, d, force, moment, root, dof)
                assert res < 1e-8 * max(1.0, scale), f"{name}: Newton residual {res}"
                if model_json.get("groups") is None:
                    model_json.update(model_reference(m, d))
                # CoP on the floor plane (eq. 13): o + n x M_o / (R . n), moment about o.
                m_o = moment - np.cross(origin, force)
                cop = origin + np.cross(normal, m_o) / (force @ normal)
                samples.append(
                    {
                        "time": float(d.time),
                        "gi_force": (-force).tolist(),
                        "gi_moment_origin": (-moment).tolist(),
                        "cop": cop.tolist(),
                        "newton_residual": float(res),
                    }
                )
                rows.append(np.concatenate([[d.time], d.qpos, d.qvel, d.qacc]))
        mujoco.mj_step(m, d)
        step += 1
    assert len(samples) == SAMPLES, f"{name}: only {len(samples)} samples with contact"
    header = ["time"] + [f"qpos{i}" for i in range(m.nq)] + [f"qvel{i}" for i in range(m.nv)] + [
        f"qacc{i}" for i in range(m.nv)
    ]
    return header, rows, {"plane": origin.tolist() + normal.tolist(), "gravity": m.opt.gravity.tolist(), "samples": samples}


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, path, floor in models():
        model_json = {
            "source": os.path.relpath(path, ROOT) if path.startswith(ROOT) else "dm_control/suite/" + os.path.basename(path),
            "mujoco": mujoco.__version__,
            "groups": None,
        }
        for floor_name, tilt in (("flat", 0.0), ("tilted", TILT_DEG)):
            m = compile_scene(path, floor, tilt)
            header, rows, ref = simulate(name, m, floor, tilt, 7, model_json)
            model_json[floor_name] = ref
            with open(os.path.join(OUT, f"{name}_{floor_name}.csv"), "w") as f:
                f.write(",".join(header) + "\n")
                for r in rows:
                    f.write(",".join(repr(float(x)) for x in r) + "\n")
        model_json["nq"], model_json["nv"] = int(m.nq), int(m.nv)
        with open(os.path.join(OUT, f"{name}.json"), "w") as f:
            json.dump(model_json, f, indent=1)
        print(name, "ok", file=sys.stderr)


if __name__ == "__main__":
    main()
