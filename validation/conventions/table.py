#!/usr/bin/python3
"""The convention study's table: one row per finished run of validation/conventions/run.sh.

    /usr/bin/python3 validation/conventions/table.py RUNS_DIR > validation/conventions/results.csv

Columns: run, theta, seed, variant (what was switched), qs_star, qs_star_stderr (the
series' block-averaging error), nominal_bed_top_over_d_l (z of the nominal top; the
measured top is z = 0), free_surface (m), bulk_phi (the profile's mean over -7 < z / d_l < -2).
"""
import csv
import json
import sys
from pathlib import Path

import h5py
import numpy as np


def main():
    runs = Path(sys.argv[1])
    writer = csv.writer(sys.stdout, lineterminator="\n")
    writer.writerow(["run", "theta", "seed", "variant", "qs_star", "qs_star_stderr", "nominal_bed_top_over_d_l",
                     "free_surface", "bulk_phi"])
    for summary_file in sorted(runs.glob("*/summary.json")):
        summary = json.loads(summary_file.read_text())
        if summary.get("status") != "completed":
            continue
        name = summary_file.parent.name
        theta, seed, variant = name.split("_", 2)
        d_l = summary["d_large"]
        with h5py.File(summary_file.parent / "profiles.h5", "r") as profiles:
            z, phi = profiles["/profiles/z"][:], profiles["/profiles/phi"][:]
        deep = (z > -7 * d_l) & (z < -2 * d_l)
        writer.writerow([name, theta.removeprefix("theta"), seed.removeprefix("s"), variant,
                         f"{summary['qs_star']:.5f}", f"{summary['qs_star_stderr']:.5f}",
                         f"{summary['nominal_bed_top'] / d_l:.4f}", f"{summary['free_surface']:.6f}",
                         f"{phi[deep].mean():.4f}"])


main()
