#!/usr/bin/python3
"""Slow check (ctest -L slow): the dry_incline workflow, 20 layers of 3 mm
spheres on a 24 degree rough incline, run to 10 s and averaged from 6 s
(the flow accelerates for about 5 s).
 - steady: the kinetic energy of 8-10 s is within 5 % of that of 6-8 s. The
   energy of a steady flow fluctuates by about 2.5 % in 1 s windows,
   correlated over seconds: five runs (seeds 1 and 2, three neighbour-list
   settings, whose rounding differs) gave -0.3 to +4.2 % between these
   windows, while the flow still accelerating gives +5.6 to +9.8 % between
   3-5 s and 5-7 s in the same runs;
 - tau_p / P_p = tan(24 deg) within 3 % in every slice of the flowing depth
   (2 d above the rough bottom to 3 d below the free surface);
 - the velocity profile is Bagnold's, v = A (H^1.5 - (H - z)^1.5): relative
   rms residual below 4 % of the surface speed.

usage: check_dry_incline.py BEDLOAD WORKFLOW [RUN_FOLDER]"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

D = 3.0e-3


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    if len(sys.argv) > 3:
        check(bedload, workflow, Path(sys.argv[3]))
        return
    with tempfile.TemporaryDirectory() as folder:
        check(bedload, workflow, Path(folder))


def check(bedload, workflow, folder):
    out = folder / "dry_incline"
    if not (out / "summary.json").exists():
        subprocess.run([bedload, "run", workflow, "--set", "layers=20", "--set", "end_time=10", "--set",
                        "average_start=6", "--threads", "2", "--out", str(out)], check=True)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "completed", summary
    with h5py.File(out / "profiles.h5", "r") as f:
        slope = json.loads(f["/meta/workflow"][()])["components"]["dem"]["params"]["slope"]
        z, phi, vx, mu = (f["/profiles/" + name][:] for name in ["z", "phi", "vx", "mu_p"])
        t, energy = f["/series/t"][:], f["/series/kinetic_energy"][:]
    problems = []
    first = energy[(t >= 6.0) & (t < 8.0)].mean()
    second = energy[t >= 8.0].mean()
    print(f"kinetic energy: {first:.5g} J (6-8 s), {second:.5g} J (8-10 s)")
    if abs(second - first) > 0.05 * first:
        problems.append(f"not steady: kinetic energy {first:.4g} J then {second:.4g} J")
    bulk = np.median(phi[phi > 0.3])
    surface = z[np.where(phi > 0.5 * bulk)[0].max()]
    base = D  # top of the rough bottom
    flowing = (z > base + 2 * D) & (z < surface - 3 * D)
    ratio = mu[flowing] / slope
    print(f"tau/P over tan(a) in {flowing.sum()} slices: {ratio.min():.4f} .. {ratio.max():.4f}")
    if np.any(np.abs(ratio - 1.0) > 0.03):
        problems.append(f"tau/P departs from tan(a) by more than 3 %: {ratio}")
    depth = surface - base
    inside = (z > base) & (z < surface - D)
    height = z[inside] - base
    shape = depth**1.5 - (depth - height)**1.5
    amplitude = shape @ vx[inside] / (shape @ shape)
    residual = np.sqrt(np.mean((vx[inside] - amplitude * shape)**2)) / vx[inside].max()
    print(f"Bagnold fit: rms residual {100 * residual:.2f} % of the surface speed {vx[inside].max():.4f} m/s")
    if residual > 0.04:
        problems.append(f"velocity profile is not Bagnold-like: residual {100 * residual:.1f} %")
    if problems:
        raise SystemExit("\n".join(problems))


main()
