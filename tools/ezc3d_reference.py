#!/usr/bin/env python3
"""Reference extracts of the c3d.org force-plate samples, computed by ezc3d.

Writes, for each sample file in ../shared/data/c3d (relative to the repository root), two CSV
files into crates/copzmp/tests/data/c3d_reference/:

- <stem>.plates.csv: every `STEP`-th analog sample, every plate, as ezc3d's
  `c3d(path, extract_forceplat_data=True)["data"]["platform"][p]` gives them (file units:
  N, N·mm, mm): force, moment (about the plate surface centre, lab axes), center_of_pressure
  and Tz (the free moment vector, lab axes).
- <stem>.analogs.csv: the scaled analog values `data["analogs"]` of the first 40 of those samples.

A header comment records the ezc3d version, the file's sha256 and this command. The Rust test
`crates/copzmp/tests/c3d.rs` reads these files and needs no Python.

Usage: python3 tools/ezc3d_reference.py   (pip install ezc3d numpy)
       COPZMP_SHARED_DATA=/path/to/shared/data python3 tools/ezc3d_reference.py
"""
import hashlib
import os
import pathlib
import sys

import ezc3d
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
# ../shared/data next to the repository; COPZMP_SHARED_DATA overrides it (git worktrees).
DATA = pathlib.Path(os.environ.get("COPZMP_SHARED_DATA", ROOT / ".." / "shared" / "data")) / "c3d"
OUT = ROOT / "crates" / "copzmp" / "tests" / "data" / "c3d_reference"
FILES = [
    "sample01/Eb015pi.c3d",
    "sample10/TYPE-2.C3D",
    "sample10/TYPE-4.C3D",
    "sample10/TYPE-4a.c3d",
    "sample10/TYPE-3.c3d",
]
TARGET_ROWS = 240  # samples kept per file (evenly spaced)
# The compatibility corpus ../shared/data/c3d-compat (issue #13): every file is tried; what
# ezc3d reads (or its refusal) goes to tests/data/c3d_compat_reference/ezc3d.csv, and the plates
# of the files it reads to <folder>_<stem>.plates.csv.
COMPAT = DATA.parent / "c3d-compat"
COMPAT_OUT = ROOT / "crates" / "copzmp" / "tests" / "data" / "c3d_compat_reference"
COMPAT_ROWS = 60


def version():
    try:
        from importlib.metadata import version as v

        return v("ezc3d")
    except Exception:  # pragma: no cover
        return "unknown"


def write_plates(path, c, rel, sha, out, target):
    plates = c["data"]["platform"]
    n = plates[0]["force"].shape[1] if plates else 0
    step = max(1, n // target)
    with open(out, "w") as f:
        f.write(f"# ezc3d {version()} reference for {rel} (sha256 {sha})\n"
                f"# made by tools/ezc3d_reference.py: every {step}th analog sample of {n}; "
                "units N, N*mm, mm as in the file\n")
        f.write("sample,plate,fx,fy,fz,mx,my,mz,copx,copy,copz,tzx,tzy,tzz\n")
        for k in range(0, n, step):
            for p, pl in enumerate(plates):
                vals = np.concatenate(
                    [pl["force"][:, k], pl["moment"][:, k], pl["center_of_pressure"][:, k], pl["Tz"][:, k]]
                )
                f.write(f"{k},{p}," + ",".join(repr(float(v)) for v in vals) + "\n")


def compat():
    if not COMPAT.is_dir():
        print(f"{COMPAT} not found: compatibility references not written")
        return
    COMPAT_OUT.mkdir(parents=True, exist_ok=True)
    rows = []
    for path in sorted(p for p in COMPAT.rglob("*") if p.suffix.lower() == ".c3d"):
        rel = path.relative_to(COMPAT).as_posix()
        sha = hashlib.sha256(path.read_bytes()).hexdigest()
        try:
            c = ezc3d.c3d(str(path), extract_forceplat_data=True)
        except Exception as e:  # ezc3d refuses the file
            rows.append(f"{rel},refused,,,,,\"{str(e).splitlines()[0][:100]}\"")
            continue
        pts = c["data"]["points"]
        an = c["data"]["analogs"]
        plates = c["data"]["platform"]
        rows.append(f"{rel},read,{pts.shape[2]},{an.shape[1]},{an.shape[2]},{len(plates)},")
        # The six sample_02 files are one trial: one reference (the Rust test checks the six agree).
        same_trial = rel.startswith("sample_02/") and rel != "sample_02/pc_int.c3d"
        # ezc3d takes POINT:USED = 12 points where the header and the data section say 11: its
        # frames are shifted, no reference (crates/copzmp/tests/c3d_compat.rs says why).
        shifted = rel == "sample_27/kyowadengyo.c3d"
        if plates and plates[0]["force"].shape[1] > 0 and not same_trial and not shifted:
            out = COMPAT_OUT / (rel.replace("/", "_").rsplit(".", 1)[0] + ".plates.csv")
            write_plates(path, c, rel, sha, out, COMPAT_ROWS)
    with open(COMPAT_OUT / "ezc3d.csv", "w") as f:
        f.write(f"# ezc3d {version()} on ../shared/data/c3d-compat, made by tools/ezc3d_reference.py\n")
        f.write("file,outcome,frames,analog_channels,analog_samples,plates,reason\n")
        f.write("\n".join(rows) + "\n")
    print(f"{len(rows)} compatibility files")


def main():
    compat()
    if not DATA.is_dir():
        sys.exit(f"{DATA} not found")
    OUT.mkdir(parents=True, exist_ok=True)
    for rel in FILES:
        path = DATA / rel
        sha = hashlib.sha256(path.read_bytes()).hexdigest()
        c = ezc3d.c3d(str(path), extract_forceplat_data=True)
        plates = c["data"]["platform"]
        n = plates[0]["force"].shape[1]
        step = max(1, n // TARGET_ROWS)
        rows = range(0, n, step)
        stem = path.stem
        head = (
            f"# ezc3d {version()} reference for {rel} (sha256 {sha})\n"
            f"# made by tools/ezc3d_reference.py: every {step}th analog sample of {n}; "
            "units N, N*mm, mm as in the file\n"
        )
        with open(OUT / f"{stem}.plates.csv", "w") as f:
            f.write(head)
            f.write("sample,plate,fx,fy,fz,mx,my,mz,copx,copy,copz,tzx,tzy,tzz\n")
            for k in rows:
                for p, pl in enumerate(plates):
                    vals = np.concatenate(
                        [pl["force"][:, k], pl["moment"][:, k], pl["center_of_pressure"][:, k], pl["Tz"][:, k]]
                    )
                    f.write(f"{k},{p}," + ",".join(repr(float(v)) for v in vals) + "\n")
        analogs = c["data"]["analogs"][0]
        with open(OUT / f"{stem}.analogs.csv", "w") as f:
            f.write(head)
            f.write("sample," + ",".join(f"ch{i + 1}" for i in range(analogs.shape[0])) + "\n")
            for k in list(rows)[:40]:
                f.write(f"{k}," + ",".join(repr(float(v)) for v in analogs[:, k]) + "\n")
        print(f"{rel}: {len(rows)} samples x {len(plates)} plates")


if __name__ == "__main__":
    main()
