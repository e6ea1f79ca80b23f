#!/usr/bin/python3
"""Branching (`bedload run --branch-from`) on a coupled bidisperse bed
(workflows/quickstart.yaml shortened with --set): a new run folder that starts
from a checkpoint's state at the end of the spin-up.

- at the checkpoint's own time step the branch must give the uninterrupted
  run's outputs and final state bit for bit (compare_runs.py --no-snapshots):
  the whole state moves across, and time goes on from the checkpoint's;
- at half the time step it runs on the new step from the checkpoint's time:
  dt halved, twice the steps after the branch, the series' times increasing
  and reaching the uninterrupted run's last row;
- with half the Verlet skin (dem.skin_ratio), half the fluid's step
  (fluid.fluid_time_step) and four times the contact stiffness
  (contacts.stiffness_ratio) it runs, on that fluid step and at half the DEM
  step (t_c goes as k_n^-1/2, and the step follows t_c), and rebuilds its
  neighbour list more often than the branch at the checkpoint's skin;
- refused (exit 2, a message, nothing run): a changed physical parameter, the
  checkpoint's own folder, a checkpoint taken after the averages started.

usage: check_branch.py BEDLOAD WORKFLOW_DIR"""
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

from check_restart import HERE, SHORT, refused, run

SPINUP = 0.05  # check_restart's SHORT spin-up: the branch point


def summary(run_dir):
    return json.loads((run_dir / "summary.json").read_text())


def same_step_branch(bedload, workflow, root, whole, spun_up):
    branch = root / "branch_same_step"
    log = run(bedload, workflow, "--branch-from", spun_up, "--out", branch)
    if "branched from" not in log:
        sys.exit(f"FAIL: the branch did not say where it started:\n{log[-1500:]}")
    result = subprocess.run([sys.executable, str(HERE / "compare_runs.py"), str(whole), str(branch), "--no-snapshots"],
                            capture_output=True, text=True)
    print(f"branch at the same step: {result.stdout.strip().splitlines()[-1]}")
    if result.returncode != 0:
        sys.exit(f"FAIL: the branch at the checkpoint's step is not the uninterrupted run:\n{result.stdout}")


def series_times(run_dir):
    with h5py.File(run_dir / "profiles.h5", "r") as h5:
        return np.array(h5["series/t"][()])


def half_step_branch(bedload, workflow, root, whole, spun_up):
    branch = root / "branch_half_step"
    fraction = json.loads((whole / "resolved_workflow.json").read_text())["components"]["dem"]["params"][
        "time_step_fraction"]
    run(bedload, workflow, "--branch-from", spun_up, "--out", branch, "--set", f"dem.time_step_fraction={fraction / 2}")
    full, half = summary(whole), summary(branch)
    if half["status"] != "completed" or abs(half["dt"] / full["dt"] - 0.5) > 1e-12:
        sys.exit(f"FAIL: the half-step branch has dt {half['dt']} (status {half['status']}), not {full['dt'] / 2}")
    if abs(half["branched_at_time"] - summary(spun_up)["simulated_time"]) > 1e-12:
        sys.exit(f"FAIL: branched at t = {half['branched_at_time']}, the checkpoint is at "
                 f"{summary(spun_up)['simulated_time']}")
    stepped_full = full["steps"] - summary(spun_up)["steps"]
    stepped_half = half["steps"] - round(half["branched_at_time"] / half["dt"])
    if abs(stepped_half - 2 * stepped_full) > 2:
        sys.exit(f"FAIL: the half-step branch ran {stepped_half} steps after the branch, not about 2 x {stepped_full}")
    times = series_times(branch)
    if np.any(np.diff(times) <= 0) or abs(times[-1] - series_times(whole)[-1]) > 1e-3:
        sys.exit(f"FAIL: the branch's series times repeat or stop early: {times}")
    print(f"branch at half the step: dt {half['dt']:.4g} s, {stepped_half} steps after t = "
          f"{half['branched_at_time']:.4g} s (the whole run: {stepped_full} of {full['dt']:.4g} s)")


def half_skin_branch(bedload, workflow, root, spun_up):
    same, branch = root / "branch_same_step", root / "branch_half_skin"
    components = json.loads((spun_up / "resolved_workflow.json").read_text())["components"]
    ratio, fluid_step = components["dem"]["params"]["skin_ratio"], components["fluid"]["params"]["fluid_time_step"]
    stiffness = components["contacts"]["params"]["stiffness_ratio"]
    run(bedload, workflow, "--branch-from", spun_up, "--out", branch, "--set", f"dem.skin_ratio={ratio / 2}",
        "--set", f"fluid.fluid_time_step={fluid_step / 2}", "--set", f"contacts.stiffness_ratio={4 * stiffness}")
    if abs(summary(branch)["dt"] / summary(same)["dt"] - 0.5) > 1e-9:
        sys.exit(f"FAIL: the branch at four times the stiffness steps {summary(branch)['dt']} s, not half of "
                 f"{summary(same)['dt']} s")
    branch_step = json.loads((branch / "resolved_workflow.json").read_text())["components"]["fluid"]["params"]
    if branch_step["fluid_time_step"] != fluid_step / 2:
        sys.exit(f"FAIL: the branch's fluid step is {branch_step['fluid_time_step']}, not {fluid_step / 2}")
    start = summary(spun_up)["neighbour_rebuilds"]
    rebuilds_same, rebuilds_half = (summary(folder)["neighbour_rebuilds"] - start for folder in (same, branch))
    if summary(branch)["status"] != "completed" or not rebuilds_half > rebuilds_same:
        sys.exit(f"FAIL: the half-skin branch ({summary(branch)['status']}) rebuilt {rebuilds_half} times after the "
                 f"branch, the same-skin branch {rebuilds_same}")
    print(f"branch at half the skin, the fluid step {fluid_step / 2:g} s and four times the stiffness: dt "
          f"{summary(branch)['dt']:.4g} s, {rebuilds_half} rebuilds after the branch (same skin: {rebuilds_same})")


def refusals(bedload, workflow, root, whole, spun_up):
    refused(bedload, workflow, ["a branch may change only", "/components/contacts/params/friction"],
            "--branch-from", spun_up, "--out", root / "other_friction", "--set", "contacts.friction=0.5")
    refused(bedload, workflow, ["a branch starts a new run folder"], "--branch-from", spun_up, "--out", spun_up)
    refused(bedload, workflow, ["after its run's averages started"], "--branch-from", whole, "--out", root / "late",
            "--until", 1.0)


def main():
    bedload, workflow = sys.argv[1], Path(sys.argv[2]) / "quickstart.yaml"
    root = Path(tempfile.mkdtemp(prefix="bedload_branch_"))
    try:
        whole = root / "whole"
        run(bedload, workflow, "--out", whole)
        spun_up = root / "spun_up"
        run(bedload, workflow, "--out", spun_up, "--until", SPINUP)
        same_step_branch(bedload, workflow, root, whole, spun_up)
        half_step_branch(bedload, workflow, root, whole, spun_up)
        half_skin_branch(bedload, workflow, root, spun_up)
        refusals(bedload, workflow, root, whole, spun_up)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print("branch checks passed")


if __name__ == "__main__":
    main()
