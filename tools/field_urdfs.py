#!/usr/bin/env python3
"""URDFs from the field (issue 19): Pinocchio's side of the example-robot-data figure.

    pip install pin example-robot-data
    python3 tools/field_urdfs.py

Writes into crates/copzmp/tests/data/pinocchio/:
  field_<robot>.csv        Pinocchio's ZMP (and centroidal quantities, joint torques) along the
                           trajectory of tools/pinocchio_reference.py, for the robots copzmp
                           refused before issue 19: human, romeo, anymal, go1, icub (free-flyer
                           base; mimic joints move on their own, as Pinocchio's default parser
                           treats them). Same columns as the other cases (no frames).
  field_provenance.json    versions, the sha256 of each source URDF, and for every .urdf file of
                           the wheel whether Pinocchio loads it (with its message if not).
The URDFs themselves are not copied: crates/copzmp/tests/field_urdfs.rs reads them from the
installed wheel (and says it skipped when the wheel is not installed).
"""
import json
import platform
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pinocchio_reference as ref  # noqa: E402

FIELD = {
    "human": "human_description/robots/human.urdf",
    "romeo": "romeo_description/urdf/romeo.urdf",
    "anymal": "anymal_b_simple_description/robots/anymal.urdf",
    "go1": "go1_description/urdf/go1.urdf",
    "icub": "icub_description/robots/icub.urdf",
}


def main():
    src_dir = ref.robots_dir()
    prov = {
        "command": "python3 tools/field_urdfs.py",
        "python": platform.python_version(),
        "pin": pin.__version__,
        "example-robot-data": ref.pkg_version("example-robot-data"),
        "numpy": np.__version__,
        "pinocchio_loads": {},
        "sources": {},
        "cases": [],
    }
    for urdf in sorted(src_dir.rglob("*.urdf")):
        rel = str(urdf.relative_to(src_dir))
        try:
            pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
            prov["pinocchio_loads"][rel] = "ok"
        except Exception as e:  # noqa: BLE001 - the message is the record
            prov["pinocchio_loads"][rel] = str(e).strip().splitlines()[0][:200] or type(e).__name__
    for robot, rel in FIELD.items():
        src = src_dir / rel
        prov["sources"][robot] = {"example-robot-data path": "robots/" + rel, "sha256": ref.sha256(src)}
        prov["cases"].append(ref.make_case(f"field_{robot}", src, [], False))
    loaded = sum(v == "ok" for v in prov["pinocchio_loads"].values())
    prov["pinocchio_loaded"] = f"{loaded} of {len(prov['pinocchio_loads'])}"
    (ref.DATA / "pinocchio" / "field_provenance.json").write_text(json.dumps(prov, indent=2) + "\n")
    print(prov["pinocchio_loaded"], "URDFs load in Pinocchio")


if __name__ == "__main__":
    main()
