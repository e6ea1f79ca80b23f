#!/usr/bin/python3
"""The grains' reorder in memory (dem.reorder_interval) changes no result: a
coupled bidisperse bed (workflows/quickstart.yaml shortened, with the eddies
of yade_fluctuation on, so that every per-grain array of the fluid forces is
in use), spun up for 0.05 s (the fluid flowing), then branched for 0.01 s
with a reorder at every rebuild of the neighbour list (a thin skin: 60-odd
rebuilds) against the same branch without any. Matched by id, the grains'
positions agree to 1e-12 m, their velocities to 1e-8 of the largest and the
fluid's velocity profile to 1e-10 of its largest (measured: 3.1e-15 m,
4e-10 and 4e-13; only the order of the sums differs). A per-grain array left
out of the reorder breaks this by orders of magnitude: without the fluid
forces' seen velocity the grains' velocities differ by 3e-4 m/s, without
their held momentum the fluid's by 7e-5 m/s.

usage: check_reorder.py BEDLOAD WORKFLOW_DIR"""
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

SCENE = ["--set", "spinup_time=0.05", "--set", "average_time=0.1", "--set", "snapshot_interval=0.02",
         "--set", "sample_steps=50", "--set", "domain_length=9", "--set", "velocity_fluctuation=yade_fluctuation"]
SPINUP = 0.05
BRANCH = ["--set", "dem.skin_ratio=0.0005", "--set", "dem.skin_lookahead_steps=0", "--until", str(SPINUP + 0.01)]


def run(bedload, workflow, out, *arguments):
    command = [bedload, "run", str(workflow), *SCENE, *map(str, arguments), "--threads", "2", "--out", str(out)]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}:\n{result.stderr[-2000:]}")


def state(run_dir):
    """The grains' ids, their positions and velocities by id, and the fluid's velocity profile."""
    with h5py.File(run_dir / "checkpoint.h5", "r") as h5:
        particles = h5["nodes/bed/ports/particles"]
        ids = particles["id"][()]
        by_id = np.argsort(ids)
        motion = {name: particles[name][()][by_id] for name in ("position", "velocity")}
        return ids, motion, h5["nodes/fluid/ports/fluid/velocity"][()]


def main():
    bedload, workflow = sys.argv[1], Path(sys.argv[2]) / "quickstart.yaml"
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        run(bedload, workflow, root / "spun_up", "--set", "dem.reorder_interval=0", "--until", str(SPINUP))
        for name, interval in (("kept", 0), ("reordered", 1)):
            run(bedload, workflow, root / name, "--branch-from", root / "spun_up", *BRANCH,
                "--set", f"dem.reorder_interval={interval}")
        kept_ids, kept, kept_fluid = state(root / "kept")
        reordered_ids, reordered, reordered_fluid = state(root / "reordered")
    moved = int(np.count_nonzero(kept_ids != reordered_ids))
    position_gap = float(np.abs(kept["position"] - reordered["position"]).max())
    velocity_gap = float(np.abs(kept["velocity"] - reordered["velocity"]).max())
    largest_speed = float(np.abs(kept["velocity"]).max())
    fluid_gap = float(np.abs(kept_fluid - reordered_fluid).max())
    largest_fluid = float(np.abs(kept_fluid).max())
    print(f"{moved} of {len(kept_ids)} grains at another index; position gap {position_gap:.3g} m, "
          f"velocity gap {velocity_gap:.3g} m/s (largest {largest_speed:.3g}); fluid velocity gap {fluid_gap:.3g} "
          f"m/s (largest {largest_fluid:.3g})")
    if moved < len(kept_ids) // 2:
        sys.exit("FAIL: the reordered run kept most grains at their index: no reorder happened")
    if position_gap > 1e-12 or velocity_gap > 1e-8 * largest_speed or fluid_gap > 1e-10 * largest_fluid:
        sys.exit("FAIL: the reorder changed the motion beyond the rounding of a different order of sums")
    print("PASS")


if __name__ == "__main__":
    main()
