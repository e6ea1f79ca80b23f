#!/usr/bin/python3
"""A short two-way coupled run on a small bed (workflows/coupled_bed.yaml at
theta = 0.2: free surface 4.5 cm, 10 s, averaged from 3 s) must balance, in
every slice from the top of the fixed bottom (z >= 6 mm) to the surface,
    fluid shear + grain shear = integral_z^h (rho_f (1 - phi) + rho_p phi) g sin(a) dz'
within 3 % (PHYSICS section 5), with the grain shear's contact part spread by
the volume shares of the spheres (`contact_spreading: volume`, the partition
consistent with volume-weighted loads; the branch spreading is off by up to
16 % within a grain of the bed surface). The momentum ledger must balance
to 1e-11 at every coupling step. Perturbations that fail: full buoyancy in
place of the bed-normal one, dropping the kinetic stress, the fluid's driving
weight off by 4 %.

usage: check_coupled_balance.py BEDLOAD WORKFLOW"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

SETTINGS = ["end_time=10", "average_start=3", "fluid.free_surface=0.045", "fluid.n_cells=150", "slices.z_top=0.045",
            "stress.z_top=0.045", "stress.contact_spreading=volume", "fluid.fluid_time_step=1.0e-3"]


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "run"
        arguments = [bedload, "run", workflow, "--threads", "2", "--out", str(out)]
        for setting in SETTINGS:
            arguments += ["--set", setting]
        subprocess.run(arguments, check=True, capture_output=True)
        summary = json.loads((out / "summary.json").read_text())
        with h5py.File(out / "profiles.h5", "r") as f:
            resolved = json.loads(f["/meta/workflow"][()])
            z, phi = f["/profiles/z"][:], f["/profiles/phi_fluid"][:]
            fluid_shear, grain_shear = f["/profiles/fluid_shear_stress"][:], f["/profiles/tau_p"][:]
    params = resolved["components"]["fluid"]["params"]
    rho_f = params["fluid_density"]
    rho_p = resolved["components"]["bed"]["params"]["density"]
    drive = params["gravity"] * np.sin(np.arctan(params["slope"]))
    h = z[1] - z[0]
    weight = (rho_f * (1 - phi) + rho_p * phi) * drive * h
    above = np.cumsum(weight[::-1])[::-1] - 0.5 * weight
    checked = z >= 6e-3
    ratio = (fluid_shear + grain_shear)[checked] / above[checked]
    print(f"(fluid + grain shear) / weight above, {checked.sum()} slices: {ratio.min():.4f} .. {ratio.max():.4f}")
    print(f"ledger: largest relative imbalance {summary['largest_momentum_imbalance']:.3g}")
    problems = []
    if np.any(np.abs(ratio - 1.0) > 0.03):
        worst = np.argmax(np.abs(ratio - 1.0))
        problems.append(f"momentum balance off by {100 * (ratio[worst] - 1):.1f} % at z = {z[checked][worst]:.4f} m")
    if not summary["largest_momentum_imbalance"] < 1e-11:
        problems.append("the drag momentum ledger does not balance")
    if problems:
        raise SystemExit("\n".join(problems))


main()
