#!/usr/bin/env python3
"""C3D file -> per-plate CoP, copzmp against ezc3d, side by side in one run.

For each c3d.org sample of ../shared/data/c3d (COPZMP_SHARED_DATA overrides the folder), each
round times, interleaved so that both see the same machine load:

- ezc3d: `ezc3d.c3d(path, extract_forceplat_data=True)` in this Python process (reads the file,
  computes force, moment, CoP and Tz of every plate at the analog rate);
- copzmp: the release binary `copzmp c3d FILE -o OUT.csv` as a subprocess, i.e. end to end with
  process start-up, reading, the per-plate series, the combined CoP and writing the CSV.

Both are measured in CPU time (user + system: `time.process_time()` for ezc3d, the child's
`getrusage` for copzmp, so copzmp's figure includes starting the process), which stays meaningful
on a shared, loaded machine, and in wall time. It prints the median of each over the rounds and
the speed-ups, plus the in-process wall-time stages of copzmp from the `c3d_timing` example
(read, plates, csv). Build first:

    cargo build --release -p copzmp-cli -p copzmp-bench --example c3d_timing
    python3 tools/bench_c3d.py [--rounds 15] [--compat]
"""
import argparse
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = pathlib.Path(os.environ.get("COPZMP_SHARED_DATA", ROOT / ".." / "shared" / "data")) / "c3d"
FILES = [
    "sample01/Eb015pi.c3d",
    "sample10/TYPE-2.C3D",
    "sample10/TYPE-4.C3D",
    "sample10/TYPE-4a.c3d",
    "sample10/TYPE-3.c3d",
]

# Files of ../shared/data/c3d-compat that ezc3d reads with plate data (issue #13).
COMPAT_FILES = [
    "sample_02/pc_int.c3d",
    "sample_15/FP1.C3D",
    "sample_17/128analogchannels.c3d",
    "sample_24/MotionMonitorC3D.c3d",
    "sample_27/kyowadengyo.c3d",
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=15)
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "copzmp"))
    ap.add_argument("--timing", default=str(ROOT / "target" / "release" / "examples" / "c3d_timing"))
    ap.add_argument("--compat", action="store_true",
                    help="also the files of ../shared/data/c3d-compat that ezc3d reads with plates")
    args = ap.parse_args()
    import ezc3d  # pip install ezc3d

    for exe in (args.bin, args.timing):
        if not os.path.exists(exe):
            sys.exit(f"{exe} not found: cargo build --release -p copzmp-cli -p copzmp-bench --example c3d_timing")
    if not DATA.is_dir():
        sys.exit(f"{DATA} not found")
    print(f"# {args.rounds} rounds, medians in ms; load average {os.getloadavg()[0]:.1f} at start")
    print(
        "| file | analog samples x plates | ezc3d CPU | copzmp c3d CPU | speed-up (CPU) "
        "| ezc3d wall | copzmp c3d wall | speed-up (wall) | copzmp in-process read / plates / csv |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    speedups = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.csv")
        files = [(rel, DATA / rel) for rel in FILES]
        if args.compat:
            files += [("c3d-compat/" + r, DATA.parent / "c3d-compat" / r) for r in COMPAT_FILES]
        for rel, path in files:
            path = str(path)
            t_e, t_c, cpu_e, cpu_c = [], [], [], []
            for _ in range(args.rounds):
                p0 = time.process_time()
                t0 = time.perf_counter()
                c = ezc3d.c3d(path, extract_forceplat_data=True)
                t1 = time.perf_counter()
                p1 = time.process_time()
                r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                subprocess.run([args.bin, "c3d", path, "-o", out], check=True, stderr=subprocess.DEVNULL)
                t2 = time.perf_counter()
                r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                t_e.append(t1 - t0)
                t_c.append(t2 - t1)
                cpu_e.append(p1 - p0)
                cpu_c.append((r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime))
            plates = c["data"]["platform"]
            n = plates[0]["force"].shape[1]
            stages = dict(
                line.split()
                for line in subprocess.run(
                    [args.timing, path, str(max(args.rounds, 20))], check=True, capture_output=True, text=True
                ).stdout.splitlines()
            )
            me, mc = statistics.median(t_e) * 1e3, statistics.median(t_c) * 1e3
            ce, cc = statistics.median(cpu_e) * 1e3, statistics.median(cpu_c) * 1e3
            speedups.append(ce / cc)
            print(
                f"| {rel} | {n} x {len(plates)} | {ce:.1f} | {cc:.1f} | {ce / cc:.1f}x "
                f"| {me:.1f} | {mc:.1f} | {me / mc:.1f}x "
                f"| {float(stages['read']):.2f} / {float(stages['plates']):.2f} / {float(stages['csv']):.2f} |"
            )
    print(f"# smallest CPU-time speed-up {min(speedups):.1f}x; load average {os.getloadavg()[0]:.1f} at end")


if __name__ == "__main__":
    main()
