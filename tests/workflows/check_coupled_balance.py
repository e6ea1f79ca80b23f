#!/usr/bin/python3
"""Two short two-way coupled runs on a small bed (workflows/coupled_bed.yaml at
theta = 0.2: free surface 4.5 cm, 10 s, averaged from 3 s; beds of seeds 1 to 4
run at once, one thread each), whose mean profiles must balance, in
every slice above the fixed bottom (z >= 2 d_b, the bottom's spheres of diameter d_b
having centres within [0, d_b)) to the surface,
    fluid shear + grain shear = integral_z^h (rho_f (1 - phi) + rho_p phi) g sin(a) dz'
within 3 % (PHYSICS section 5), and through the bed (where the grains above weigh
more than 5 % of the whole)
    P^p(z) = integral_z^h (rho_p - rho_f) phi g cos(a) dz',
    tau^p(z) = integral_z^h (rho_p phi g sin(a) + n<f_x>) dz'
within 4 % and 9 %, and the step of P^p from one slice to the next equal to the
buoyant weight between their centres to 1 % of the bed-bottom pressure (the
kinetic plus contact stress is continuous across slice edges). The contact part is spread by
the volume shares of the spheres (`contact_spreading: volume`, the partition
consistent with volume-weighted loads). The paper's branch spreading fails all
four checks here (measured: total shear -7.9 %, P^p -13.7 %, tau^p +12 %,
slice step 1.9 %, within a grain of the bed surface). The checks take the
mean of four realisations: near threshold one bed's 7 s average is a lottery
(the run is chaotic: any rounding change gives another realisation, and some
beds hardly move). Over nine single realisations (seeds 1-4, 1 and 2 threads,
two builds that differ at the rounding level) the total shear departed by up
to 3.4 % and P^p by up to 4.7 %, so a single run passed the tolerances by
luck; the means of seeds 1 and 2 of the two builds depart by 2.0 and 1.0 %
(total shear), 1.0 and 0.8 % (P^p), 2.1 and 4.2 % (tau^p, biased high: not
understood yet). A change of the neighbour list's order alone (2026-12-22)
gave a mean of seeds 1 and 2 off by 3.4 % in total shear at one slice near
the bed top, and seeds 3-4 and 5-6 within 0.5 %: two realisations were not
enough, hence four. On the bottom of fixed 6 mm spheres (the grains' own size, since the rough-bottom
change) the realisation departs by 8.1 %: 2.9 % at z = 12 mm rising to 8.1 % near
the bed top, where the load above is 5-10 % of the whole (P^p within 2.9 %);
hence 9 %. The load with full buoyancy in place of the bed-normal one departs by
31 % from the same profiles.
The momentum ledger must balance
to 1e-11 at every coupling step. Perturbations that fail: full buoyancy in
place of the bed-normal one, dropping the kinetic stress, the fluid's driving
weight off by 4 % (on the mean of the two realisations: total shear +3.8 %).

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


def above_of(per_slice):
    """Integral from each slice centre to the top of a per-slice load (half of its own slice)."""
    return np.cumsum(per_slice[::-1])[::-1] - 0.5 * per_slice


PROFILES = ("phi_fluid", "fluid_shear_stress", "tau_p", "pressure_p", "drag_x", "phi")
SEEDS = (1, 2, 3, 4)  # realisations run at once, one thread each; the checks use their mean profiles


def run_realisations(bedload, workflow, folder):
    """Runs SEEDS at once; the resolved workflow, z, the profiles averaged over
    the realisations and the largest ledger imbalance of any."""
    runs = []
    for seed in SEEDS:
        out = Path(folder) / f"seed{seed}"
        arguments = [bedload, "run", workflow, "--threads", "1", "--out", str(out), "--set", f"seed={seed}"]
        for setting in SETTINGS:
            arguments += ["--set", setting]
        runs.append((out, subprocess.Popen(arguments, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)))
    profiles, imbalance = [], 0.0
    for out, process in runs:
        _, errors = process.communicate()
        if process.returncode != 0:
            raise SystemExit(f"{out.name}: bedload run failed (exit {process.returncode}):\n{errors[-2000:]}")
        imbalance = max(imbalance, json.loads((out / "summary.json").read_text())["largest_momentum_imbalance"])
        with h5py.File(out / "profiles.h5", "r") as f:
            resolved = json.loads(f["/meta/workflow"][()])
            z = f["/profiles/z"][:]
            profiles.append({name: f["/profiles/" + name][:] for name in PROFILES})
    mean = {name: np.mean([run[name] for run in profiles], axis=0) for name in PROFILES}
    return resolved, z, mean, imbalance


def main():
    bedload, workflow = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as folder:
        resolved, z, mean, imbalance = run_realisations(bedload, workflow, folder)
    phi, fluid_shear, grain_shear = mean["phi_fluid"], mean["fluid_shear_stress"], mean["tau_p"]
    pressure, drag, grains = mean["pressure_p"], mean["drag_x"], mean["phi"]
    params = resolved["components"]["fluid"]["params"]
    rho_f = params["fluid_density"]
    rho_p = resolved["components"]["bed"]["params"]["density"]
    drive = params["gravity"] * np.sin(np.arctan(params["slope"]))
    h = z[1] - z[0]
    weight = (rho_f * (1 - phi) + rho_p * phi) * drive * h
    above = above_of(weight)
    bed = resolved["components"]["bed"]["params"]
    resting = bed["d_small"] if bed["n_small_layers"] > 0 else bed["d_large"]
    checked = z >= 2.0 * (bed["bottom_diameter"] or resting)
    ratio = (fluid_shear + grain_shear)[checked] / above[checked]
    print(f"(fluid + grain shear) / weight above, {checked.sum()} slices: {ratio.min():.4f} .. {ratio.max():.4f}")
    slope = np.arctan(params["slope"])
    buoyant_weight = (rho_p - rho_f) * grains * params["gravity"] * np.cos(slope) * h
    driving = (rho_p * grains * params["gravity"] * np.sin(slope) + drag) * h
    in_bed = checked & (above_of(buoyant_weight) > 0.05 * buoyant_weight.sum())
    pressure_ratio = pressure[in_bed] / above_of(buoyant_weight)[in_bed]
    tau_ratio = grain_shear[in_bed] / above_of(driving)[in_bed]
    print(f"P^p / buoyant weight above, {in_bed.sum()} slices: {pressure_ratio.min():.4f} .. {pressure_ratio.max():.4f}")
    print(f"tau^p / (weight + drag) above: {tau_ratio.min():.4f} .. {tau_ratio.max():.4f}")
    # Continuity across slice edges: the step of P^p between neighbouring slices is the
    # buoyant weight between their centres, to 1 % of the pressure at the bottom of the bed.
    steps = pressure[:-1] - pressure[1:]
    expected = 0.5 * (buoyant_weight[:-1] + buoyant_weight[1:])
    edges = in_bed[:-1] & in_bed[1:]
    jump = np.max(np.abs(steps - expected)[edges]) / pressure[in_bed].max()
    print(f"largest departure of a slice-to-slice step of P^p from the weight between: {100 * jump:.3f} % of P_bottom")
    print(f"ledger: largest relative imbalance {imbalance:.3g}")
    problems = []
    if np.any(np.abs(ratio - 1.0) > 0.03):
        worst = np.argmax(np.abs(ratio - 1.0))
        problems.append(f"momentum balance off by {100 * (ratio[worst] - 1):.1f} % at z = {z[checked][worst]:.4f} m")
    for name, values, tolerance in (("P^p", pressure_ratio, 0.04), ("tau^p", tau_ratio, 0.09)):
        if np.any(np.abs(values - 1.0) > tolerance):
            problems.append(f"{name} departs from the integrated load by {100 * np.max(np.abs(values - 1.0)):.1f} %")
    if jump > 0.01:
        problems.append(f"P^p jumps across a slice edge by {100 * jump:.2f} % of P_bottom beyond the weight")
    if not imbalance < 1e-11:
        problems.append("the drag momentum ledger does not balance")
    if problems:
        raise SystemExit("\n".join(problems))


main()
