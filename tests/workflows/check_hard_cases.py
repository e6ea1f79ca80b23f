#!/usr/bin/python3
"""Hard cases of the bidisperse scene (workflows/bidisperse_bedload.yaml), run
long enough to flow: each must complete without a failure stop, keep every
particle (the count of each class and each radius exactly as placed, so the
volume exactly), keep the largest overlap of any step below 1 % of the
smaller diameter of the pair that overlaps (what the rigid-grain limit is
about: two 6 mm grains overlapping by 0.06 mm are at 1 % of their own size,
though at 2 % of a 3 mm grain's), and (above threshold) transport grains: the
Q_s* series over the last 0.1 s reaches the case's flowing value. The runs
end in the transient, where Q_s* still rises several-fold within the
averaging window (size_ratio_4: about 0.07 at 1.3 s, 0.26-0.28 at 1.5 s), so
its mean over the window falls on either side of a threshold with the
rounding (0.076 with the grains' own Verlet margins, 0.082 with one skin of
0.5 d_s); a case below threshold stays near 1e-3.

usage: check_hard_cases.py BEDLOAD WORKFLOW_DIR CASE   (CASE: one of CASES below)"""
import json
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import h5py
import numpy as np

CASES = {  # name -> (settings, smallest late Q_s* of a flowing case, or None near threshold)
    # The fluid starts at rest and needs 1 to 2 s to carry the grains (Q_s* still grows at the end).
    # Grains landing at ~0.5 m/s overlap by v / omega: at the shipped k_n / (P_max d) = 1e4 the
    # largest overlap reached 1.02 % of the pair's smaller diameter (at 0.2 t_c, skin 0.5); the
    # rigid-grain limit is k_n / (P_max d) >= 1e4, and 6e4 keeps every overlap below 1 % (2.4
    # times more steps).
    "size_ratio_4": (["d_small=1.5e-3", "domain_length=18", "spinup_time=1.0", "average_time=0.5",
                      "contacts.stiffness_ratio=6e4"], 0.1),
    "theta_1_deep_bed": (["theta=1.0", "domain_length=9", "spinup_time=2.0", "average_time=1.0"], 0.1),
    "n_large_layers_0.5": (["n_large_layers=0.5", "domain_length=9", "spinup_time=1.0", "average_time=1.0"], 0.1),
    "theta_0.1": (["theta=0.1", "domain_length=9", "spinup_time=1.0", "average_time=1.0"], None),
}
MAX_OVERLAP_OF_PAIR_DIAMETER = 0.01


def placed_counts(log):
    """Grains per class as the bed placed them (run.log)."""
    match = re.search(r"bed: (\d+) small and (\d+) large grains over (\d+) fixed", log)
    if not match:
        sys.exit("FAIL: run.log does not say how many grains the bed placed")
    small, large, fixed = map(int, match.groups())
    return {"small": small, "large": large, "fixed": fixed}


def final_particles(run_dir):
    with h5py.File(run_dir / "checkpoint.h5", "r") as h5:
        p = h5["nodes/bed/ports/particles"]
        return {key: np.array(p[key][()]) for key in ("radius", "class_index", "id", "fixed", "position")}


def main():
    bedload, workflows, case = sys.argv[1], Path(sys.argv[2]), sys.argv[3]
    settings, smallest_qs_star = CASES[case]
    root = Path(tempfile.mkdtemp(prefix=f"bedload_hard_{case}_"))
    try:
        out = root / case
        command = [bedload, "run", str(workflows / "bidisperse_bedload.yaml"), "--threads", "2", "--out", str(out),
                   "--set", "snapshot_interval=10", "--set", "sample_steps=200"] + [a for s in settings for a in ("--set", s)]
        start = time.time()
        result = subprocess.run(command, capture_output=True, text=True)
        wall = time.time() - start
        if result.returncode != 0:
            sys.exit(f"FAIL: {case}: exit {result.returncode}:\n{result.stderr[-2000:]}")
        summary = json.loads((out / "summary.json").read_text())
        placed = placed_counts((out / "run.log").read_text())
        final = final_particles(out)
        d_small, d_large = summary["d_small"], summary["d_large"]
        problems = []
        ids = np.sort(final["id"])
        if not np.array_equal(ids, np.arange(len(ids))):
            problems.append("particle ids are not 0..N-1 once each")
        mobile = final["fixed"] == 0
        small = mobile & (final["radius"] == 0.5 * d_small)
        large = mobile & (final["radius"] == 0.5 * d_large)
        counts = {"small": int(small.sum()), "large": int(large.sum()), "fixed": int((~mobile).sum())}
        if counts != placed or int(mobile.sum()) != counts["small"] + counts["large"]:
            problems.append(f"particles per class {counts} (radius exactly d/2) != placed {placed}")
        volume = np.pi / 6 * (counts["small"] * d_small**3 + counts["large"] * d_large**3)
        overlap = summary["largest_overlap"] / d_small
        if summary["max_overlap_ratio"] >= MAX_OVERLAP_OF_PAIR_DIAMETER:
            problems.append(f"largest overlap {summary['max_overlap_ratio']:.4f} of the pair's smaller diameter >= "
                            f"{MAX_OVERLAP_OF_PAIR_DIAMETER}")
        qs_star = summary.get("qs_star", float("nan"))
        with h5py.File(out / "profiles.h5", "r") as h5:
            t, series = h5["series/t"][()], h5["series/qs_star"][()]
        late_qs_star = float(series[t >= t[-1] - 0.1].mean())
        if not np.isfinite(qs_star) or qs_star < 0:
            problems.append(f"Q_s* = {qs_star}")
        if smallest_qs_star is not None and not late_qs_star >= smallest_qs_star:
            problems.append(f"Q_s* over the last 0.1 s = {late_qs_star:.4g} (a flowing case reaches {smallest_qs_star})")
        print("Q_s*(t): " + ", ".join(f"{a:.2f} s: {b:.3g}" for a, b in zip(t[:: max(1, len(t) // 8)], series[:: max(1, len(t) // 8)])))
        z = final["position"][mobile, 2]
        print(f"{case}: {summary['n_particles']} mobile spheres, {summary['steps']} steps in {wall:.0f} s "
              f"({summary['particle_steps_per_second']:.3g} particle-steps/s); status {summary['status']}; "
              f"per class {counts} = placed; mobile volume {volume:.6g} m^3 kept; largest overlap {overlap:.4f} d_small "
              f"({summary['max_overlap_ratio']:.4f} of the pair's smaller d); Q_s* = {qs_star:.4g} "
              f"(last 0.1 s: {late_qs_star:.3g}) "
              f"+- {summary.get('qs_star_stderr', float('nan')):.2g}; theta_reynolds {summary.get('theta_reynolds', 0):.3g}; "
              f"grains between z = {z.min():.4g} and {z.max():.4g} m (h_w = {summary['h_w']:.4g} m)")
        if problems:
            sys.exit(f"FAIL: {case}: " + "; ".join(problems))
    finally:
        shutil.rmtree(root, ignore_errors=True)
    print(f"hard case {case} passed")


if __name__ == "__main__":
    main()
