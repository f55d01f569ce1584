#!/usr/bin/env python3
"""Loads copzmp's OpenSim files with the OpenSim Python package and records what OpenSim read.

For each c3d.org sample below (from ../shared/data/c3d, or COPZMP_SHARED_DATA), runs
`copzmp c3d FILE --mot OUT.mot --opensim-axes --trc OUT.trc`, reads the .mot with
`opensim.TimeSeriesTable` and `opensim.Storage` (the classes OpenSim's ExternalLoads use) and the
.trc with `opensim.TimeSeriesTableVec3` (TRCFileAdapter), and writes
crates/copzmp/tests/data/opensim/<stem>.opensim.csv: the table shapes and labels OpenSim saw, and
every STEP-th row of values as OpenSim parsed them. The Rust test crates/copzmp/tests/opensim.rs
compares them with the library's own values and needs no Python.

Usage: python3 tools/opensim_check.py          (pip install opensim numpy; builds nothing:
       COPZMP_CLI=target/debug/copzmp by default)
"""
import os
import pathlib
import subprocess
import sys
import tempfile

import opensim as osim

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = pathlib.Path(os.environ.get("COPZMP_SHARED_DATA", ROOT / ".." / "shared" / "data")) / "c3d"
CLI = os.environ.get("COPZMP_CLI", str(ROOT / "target" / "debug" / "copzmp"))
OUT = ROOT / "crates" / "copzmp" / "tests" / "data" / "opensim"
SAMPLES = ["sample10/TYPE-4a.c3d", "sample01/Eb015pi.c3d"]
STEP = 97


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for rel in SAMPLES:
        src = DATA / rel
        stem = src.stem
        with tempfile.TemporaryDirectory() as tmp:
            mot = pathlib.Path(tmp) / f"{stem}_grf.mot"
            trc = pathlib.Path(tmp) / f"{stem}.trc"
            subprocess.run([CLI, "c3d", str(src), "--mot", str(mot), "--opensim-axes", "--trc", str(trc)],
                           check=True)
            table = osim.TimeSeriesTable(str(mot))
            storage = osim.Storage(str(mot))
            markers = osim.TimeSeriesTableVec3(str(trc))
            labels = list(table.getColumnLabels())
            mlabels = list(markers.getColumnLabels())
            lines = [
                f"# OpenSim {osim.__version__} reading `copzmp c3d {rel} --mot --opensim-axes --trc`",
                "# made by: python3 tools/opensim_check.py",
                f"mot_rows,{table.getNumRows()}",
                f"mot_columns,{table.getNumColumns()}",
                f"storage_rows,{storage.getSize()}",
                f"storage_columns,{storage.getColumnLabels().getSize()}",
                "mot_labels," + ";".join(labels),
                f"trc_rows,{markers.getNumRows()}",
                f"trc_markers,{markers.getNumColumns()}",
                f"trc_units,{markers.getTableMetaDataAsString('Units')}",
                "trc_labels," + ";".join(mlabels),
            ]
            times = table.getIndependentColumn()
            for k in range(0, table.getNumRows(), STEP):
                row = table.getRowAtIndex(k)
                vals = [repr(float(row[i])) for i in range(table.getNumColumns())]
                lines.append(f"mot,{k},{float(times[k])!r}," + ",".join(vals))
            mtimes = markers.getIndependentColumn()
            for k in range(0, markers.getNumRows(), 45):
                row = markers.getRowAtIndex(k)
                vals = []
                for i in range(markers.getNumColumns()):
                    v = row[i]
                    vals += [repr(float(v[0])), repr(float(v[1])), repr(float(v[2]))]
                lines.append(f"trc,{k},{float(mtimes[k])!r}," + ",".join(vals))
            (OUT / f"{stem}.opensim.csv").write_text("\n".join(lines) + "\n")
            print(f"{stem}: OpenSim read {table.getNumRows()} x {table.getNumColumns()} loads, "
                  f"{markers.getNumRows()} x {markers.getNumColumns()} markers")


if __name__ == "__main__":
    sys.exit(main())
